#include "contactModel.H"

namespace Foam
{
    defineDemSubmodelFamily(contactModel);
}
