#include "dlvo.H"
#include "demCloudDictionary.H"
#include "addToRunTimeSelectionTable.H"

#include "dem/sceneDefaults.h"

#include "colloid/constants.h"
#include "colloid/electricDoubleLayer.h"

namespace Foam
{
namespace colloidModels
{
    defineTypeNameAndDebug(dlvo, 0);
    addToRunTimeSelectionTable(colloidModel, dlvo, dictionary);
}
}


Foam::colloidModels::dlvo::dlvo
(
    const dictionary& cloudProperties,
    const demCloudModelInputs& inputs
)
{
    using namespace demCloudDictionary;
    const dictionary& coeffs = cloudProperties.subDict("dlvoCoeffs");
    allowOnly
    (
        coeffs,
        {"hamaker", "debyeLength", "salinity", "valence",
         "relativePermittivity", "edlModel", "particlePotential",
         "wallPotential", "cutoff", "range"}
    );

    fines::colloid::DlvoParameters& p = law_.parameters;
    p.hamaker = positive(coeffs, "hamaker", "Hamaker constant A132 [J]");

    const bool hasDebye = coeffs.found("debyeLength", keyType::LITERAL);
    const bool hasSalinity = coeffs.found("salinity", keyType::LITERAL);
    if (hasDebye == hasSalinity)
    {
        FatalIOErrorInFunction(coeffs)
            << "give exactly one of 'debyeLength' [m] and 'salinity'"
            << " [mol/m^3] in " << coeffs.name() << exit(FatalIOError);
    }
    if (hasDebye)
    {
        p.inverseDebyeLength =
            1.0/positive(coeffs, "debyeLength", "Debye length [m]");
    }
    else
    {
        p.inverseDebyeLength = fines::colloid::inverseDebyeLengthSymmetricSalt
        (
            positive(coeffs, "salinity", "salt concentration [mol/m^3]"),
            positive(coeffs, "valence", "valence of the symmetric salt [-]", 1)
        );
    }
    p.permittivity =
        fines::colloid::constants::vacuumPermittivity
       *positive
        (
            coeffs, "relativePermittivity", "relative permittivity [-]",
            fines::colloid::constants::waterRelativePermittivity
        );

    const word edl(coeffs.getOrDefault<word>("edlModel", "zhang"));
    const auto model = fines::colloid::edlModelFromName(edl);
    if (!model)
    {
        FatalIOErrorInFunction(coeffs)
            << "entry 'edlModel' in " << coeffs.name() << ": unknown model '"
            << edl << "'; valid models: (zhang hhf)" << exit(FatalIOError);
    }
    p.edlModel = *model;

    law_.particlePotential =
        number(coeffs, "particlePotential", "particle surface potential [V]");
    law_.wallPotential = coeffs.getOrDefault<scalar>
    (
        "wallPotential", law_.particlePotential, keyType::LITERAL
    );
    p.cutoff = nonNegative
    (
        coeffs, "cutoff", "DLVO cut-off separation [m]",
        fines::dem::defaults::dlvoCutoff(inputs.smallestRadius)
    );
    law_.range = positive
    (
        coeffs, "range", "separation beyond which DLVO is neglected [m]",
        fines::dem::defaults::dlvoRange(inputs.smallestRadius)
    );
}


void Foam::colloidModels::dlvo::configure(fines::dem::ForceLaws& laws) const
{
    laws.dlvo = law_;
}
