#include "colloidModel.H"

namespace Foam
{
    defineDemSubmodelFamily(colloidModel);
}
