#include "lubricationModel.H"

namespace Foam
{
    defineDemSubmodelFamily(lubricationModel);
}
