#include "dlvo.H"
#include "demCloudDictionary.H"
#include "addToRunTimeSelectionTable.H"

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
:
    colloidModel(cloudProperties, typeName),
    // The JSON scene's reader of forces.dlvo, on dlvoCoeffs
    law_
    (
        fines::dem::readDlvoLaw
        (
            demCloudDictionary::dictionaryLookup(coeffDict()),
            inputs.smallestRadius
        )
    )
{}


void Foam::colloidModels::dlvo::configure(fines::dem::ForceLaws& laws) const
{
    laws.dlvo = law_;
}
