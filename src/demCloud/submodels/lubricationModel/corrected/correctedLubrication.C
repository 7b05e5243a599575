#include "correctedLubrication.H"
#include "demCloudDictionary.H"
#include "addToRunTimeSelectionTable.H"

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
        {"normalCutoff", "tangentialCutoff", "normalGapOffset", "innerCutoff"}
    );

    fines::colloid::LubricationParameters& p = law_.parameters;
    p.viscosity = inputs.viscosity;
    // Positive: the normal part divides by the separation, held at h_min
    p.innerCutoff = positive
    (
        coeffs, "innerCutoff", "inner cut-off h_min [m]",
        fines::dem::defaults::lubricationInnerCutoff(inputs.smallestRadius)
    );
    law_.setCorrected
    (
        nonNegative
        (
            coeffs, "normalCutoff", "normal cut-off [cells]",
            fines::dem::defaults::lubricationNormalCutoffCells
        ),
        nonNegative
        (
            coeffs, "tangentialCutoff", "tangential cut-off [cells]",
            fines::dem::defaults::lubricationTangentialCutoffCells
        ),
        inputs.cellSize,
        nonNegative
        (
            coeffs, "normalGapOffset",
            "widening of the resolved gap per sphere surface [cells]", 0.0
        )
    );
    if (law_.normalGapOffsetCells > 0 && !(law_.normalCutoffCells > 0))
    {
        FatalIOErrorInFunction(coeffs)
            << "entry 'normalGapOffset' in " << coeffs.name()
            << ": the widened-gap form acts below normalCutoff, its range;"
            << " normalCutoff is 0 (the normal part off)" << exit(FatalIOError);
    }
}

