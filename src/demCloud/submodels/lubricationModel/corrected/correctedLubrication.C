#include "correctedLubrication.H"
#include "demCloudDictionary.H"
#include "addToRunTimeSelectionTable.H"

#include "dem/scene.h"
#include "dem/sceneDefaults.h"

namespace Foam
{
namespace lubricationModels
{
    defineTypeNameAndDebug(corrected, 0);
    addToRunTimeSelectionTable(lubricationModel, corrected, dictionary);
}
}


Foam::lubricationModels::corrected::corrected
(
    const dictionary& cloudProperties,
    const demCloudModelInputs& inputs
)
:
    lawModel(cloudProperties, typeName)
{
    using namespace demCloudDictionary;
    const dictionary& coeffs = coeffDict();
    allowOnly
    (
        coeffs,
        {
            "normalCutoff", "tangentialCutoff", "pairTangentialCutoff",
            "normalGapOffset", "pocketDeficit", "pocketRange", "innerCutoff",
            "integration"
        }
    );

    fines::colloid::LubricationParameters& p = law_.parameters;
    p.viscosity = inputs.viscosity;
    // Positive: the normal part divides by the separation, held at h_min
    p.innerCutoff = positive
    (
        coeffs, "innerCutoff", "inner cut-off h_min [m]",
        fines::dem::defaults::lubricationInnerCutoff(inputs.smallestRadius)
    );
    // The JSON scene's reader of the corrected law's keys, on correctedCoeffs
    fines::dem::readCorrectedLubrication
    (
        dictionaryLookup(coeffs), inputs.cellSize, law_
    );
    law_.implicit =
        fines::dem::readLubricationIntegration(dictionaryLookup(coeffs));
}

