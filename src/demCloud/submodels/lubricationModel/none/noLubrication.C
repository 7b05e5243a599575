#include "noLubrication.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace lubricationModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(lubricationModel, none, dictionary);
}
}


Foam::lubricationModels::none::none
(
    const dictionary& cloudProperties,
    const demCloudModelInputs&
)
:
    lubricationModel(cloudProperties, typeName, false)
{}


void Foam::lubricationModels::none::configure(fines::dem::ForceLaws& laws) const
{
    laws.lubrication.reset();
}
