#include "hookeCoulomb.H"
#include "demCloudDictionary.H"
#include "addToRunTimeSelectionTable.H"

#include "dem/sceneDefaults.h"

namespace Foam
{
namespace contactModels
{
    defineTypeNameAndDebug(hookeCoulomb, 0);
    addToRunTimeSelectionTable(contactModel, hookeCoulomb, dictionary);
}
}


Foam::contactModels::hookeCoulomb::hookeCoulomb
(
    const dictionary& cloudProperties,
    const demCloudModelInputs&
)
{
    using namespace demCloudDictionary;
    const dictionary& material = cloudProperties.subDict("material");

    law_.normalStiffness =
        positive(material, "normalStiffness", "normal stiffness k_n [N/m]");
    law_.tangentialStiffness = nonNegative
    (
        material, "tangentialStiffness", "tangential stiffness k_t [N/m]",
        fines::dem::defaults::tangentialStiffness(law_.normalStiffness)
    );
    law_.friction = nonNegative
    (
        material, "friction", "Coulomb friction coefficient [-]", 0
    );
    law_.restitution =
        material.getOrDefault<scalar>("restitution", 1, keyType::LITERAL);
    if (!(law_.restitution > 0 && law_.restitution <= 1))
    {
        FatalIOErrorInFunction(material)
            << "entry 'restitution' in " << material.name()
            << ": expected a number in (0, 1], got " << law_.restitution
            << exit(FatalIOError);
    }
}


void Foam::contactModels::hookeCoulomb::configure
(
    fines::dem::ForceLaws& laws
) const
{
    laws.contact = law_;
}
