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
:
    contactModel(cloudProperties, typeName)
{
    using namespace demCloudDictionary;
    const dictionary& coeffs = coeffDict();
    allowOnly
    (
        coeffs,
        {"normalStiffness", "tangentialStiffness", "friction", "restitution"}
    );

    law_.normalStiffness =
        positive(coeffs, "normalStiffness", "normal stiffness k_n [N/m]");
    law_.tangentialStiffness = nonNegative
    (
        coeffs, "tangentialStiffness", "tangential stiffness k_t [N/m]",
        fines::dem::defaults::tangentialStiffness(law_.normalStiffness)
    );
    law_.friction = nonNegative
    (
        coeffs, "friction", "Coulomb friction coefficient [-]", 0
    );
    law_.restitution =
        number(coeffs, "restitution", "coefficient of restitution [-]", 1);
    if (!(law_.restitution > 0 && law_.restitution <= 1))
    {
        FatalIOErrorInFunction(coeffs)
            << "entry 'restitution' in " << coeffs.name()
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
