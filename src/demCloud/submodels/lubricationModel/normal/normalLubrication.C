#include "normalLubrication.H"
#include "demCloudDictionary.H"
#include "addToRunTimeSelectionTable.H"

#include "dem/scene.h"
#include "dem/sceneDefaults.h"

namespace Foam
{
namespace lubricationModels
{
    defineTypeNameAndDebug(normal, 0);
    addToRunTimeSelectionTable(lubricationModel, normal, dictionary);
}
}


Foam::lubricationModels::normal::normal
(
    const dictionary& cloudProperties,
    const demCloudModelInputs& inputs
)
:
    lawModel(cloudProperties, typeName)
{
    using namespace demCloudDictionary;
    const dictionary& coeffs = coeffDict();
    allowOnly(coeffs, {"innerCutoff", "outerRange", "integration"});

    fines::colloid::LubricationParameters& p = law_.parameters;
    p.viscosity = inputs.viscosity;
    // Positive: eq (23) divides by the separation, held at h_min
    p.innerCutoff = positive
    (
        coeffs, "innerCutoff", "inner cut-off h_min [m]",
        fines::dem::defaults::lubricationInnerCutoff(inputs.smallestRadius)
    );
    p.outerRange = positive(coeffs, "outerRange", "outer range h_N [m]");
    if (!(p.outerRange > p.innerCutoff))
    {
        FatalIOErrorInFunction(coeffs)
            << "entry 'outerRange' in " << coeffs.name()
            << " must exceed innerCutoff (" << p.innerCutoff << " m), got "
            << p.outerRange << exit(FatalIOError);
    }
    law_.implicit =
        fines::dem::readLubricationIntegration(dictionaryLookup(coeffs));
}

