#include "noColloid.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace colloidModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(colloidModel, none, dictionary);
}
}


Foam::colloidModels::none::none
(
    const dictionary& cloudProperties,
    const demCloudModelInputs&
)
:
    colloidModel(cloudProperties, typeName, false)
{}


void Foam::colloidModels::none::configure(fines::dem::ForceLaws& laws) const
{
    laws.dlvo.reset();
}
