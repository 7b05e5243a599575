#include "colloidModel.H"
#include "error.H"

namespace Foam
{
    defineTypeNameAndDebug(colloidModel, 0);
    defineRunTimeSelectionTable(colloidModel, dictionary);
}


Foam::autoPtr<Foam::colloidModel> Foam::colloidModel::New
(
    const dictionary& cloudProperties,
    const demCloudModelInputs& inputs
)
{
    const word modelType(cloudProperties.get<word>("colloidModel"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            cloudProperties,
            "colloidModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<colloidModel>(cstrIter()(cloudProperties, inputs));
}
