#include "contactModel.H"
#include "error.H"

namespace Foam
{
    defineTypeNameAndDebug(contactModel, 0);
    defineRunTimeSelectionTable(contactModel, dictionary);
}


Foam::autoPtr<Foam::contactModel> Foam::contactModel::New
(
    const dictionary& cloudProperties,
    const demCloudModelInputs& inputs
)
{
    const word modelType(cloudProperties.get<word>("contactModel"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            cloudProperties,
            "contactModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<contactModel>(cstrIter()(cloudProperties, inputs));
}
