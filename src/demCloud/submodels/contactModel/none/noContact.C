#include "noContact.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace contactModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(contactModel, none, dictionary);
}
}


Foam::contactModels::none::none
(
    const dictionary& cloudProperties,
    const demCloudModelInputs&
)
:
    contactModel(cloudProperties, typeName, false)
{}


void Foam::contactModels::none::configure(fines::dem::ForceLaws& laws) const
{
    laws.contact.reset();
}
