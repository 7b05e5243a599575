#include "lubricationModel.H"
#include "error.H"

namespace Foam
{
    defineTypeNameAndDebug(lubricationModel, 0);
    defineRunTimeSelectionTable(lubricationModel, dictionary);
}


Foam::autoPtr<Foam::lubricationModel> Foam::lubricationModel::New
(
    const dictionary& cloudProperties,
    const demCloudModelInputs& inputs
)
{
    const word modelType(cloudProperties.get<word>("lubricationModel"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            cloudProperties,
            "lubricationModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<lubricationModel>(cstrIter()(cloudProperties, inputs));
}
