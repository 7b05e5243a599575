/*---------------------------------------------------------------------------*\
Class
    Foam::demSubmodel

Description
    The base of the cloud's run-time selectable submodel families
    (contactModel, colloidModel, lubricationModel): the family's entry of
    constant/demCloudProperties names the model,

        contactModel    hookeCoulomb;
        hookeCoulombCoeffs { normalStiffness 0.5; ... }

    and the model reads its coefficients from <typeName>Coeffs, handed to it
    by this base (as OpenFOAM's PairModel does), so that adding a model is a
    folder and a line in Make/files. A model sets its force law of the DEM
    engine (configured) or clears it ('none': the law is absent and costs
    nothing in the DEM's pair loop).

    A family is a thin class: Family derives from demSubmodel<Family>, with
    TypeName("<the family's entry>") and declareDemSubmodelTable(Family) in
    its header and defineDemSubmodelFamily(Family) in its source.

\*---------------------------------------------------------------------------*/

#ifndef demSubmodel_H
#define demSubmodel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "wordList.H"
#include "error.H"
#include "runTimeSelectionTables.H"
#include "demCloudModelInputs.H"

#include "dem/forceLaws.h"

//- The run-time selection table of a submodel family
#define declareDemSubmodelTable(Family)                                        \
    declareRunTimeSelectionTable                                               \
    (                                                                          \
        autoPtr,                                                               \
        Family,                                                                \
        dictionary,                                                            \
        (                                                                      \
            const dictionary& cloudProperties,                                 \
            const demCloudModelInputs& inputs                                  \
        ),                                                                     \
        (cloudProperties, inputs)                                              \
    )

//- The type name and the table of a submodel family, in its source file
#define defineDemSubmodelFamily(Family)                                        \
    defineTypeNameAndDebug(Family, 0);                                         \
    defineRunTimeSelectionTable(Family, dictionary)

namespace Foam
{

template<class Family>
class demSubmodel
{
    //- The model's coefficients, <typeName>Coeffs of demCloudProperties
    //  (empty for a model without any)
    const dictionary coeffDict_;

public:

    //- A model of type modelType; with hasCoeffs its coefficients are
    //  required, as the dictionary <modelType>Coeffs of cloudProperties
    demSubmodel
    (
        const dictionary& cloudProperties,
        const word& modelType,
        const bool hasCoeffs = true
    )
    :
        coeffDict_
        (
            hasCoeffs
          ? cloudProperties.subDict(modelType + "Coeffs")
          : dictionary::null
        )
    {}

    virtual ~demSubmodel() = default;

    //- The model named by the family's entry of cloudProperties; the error
    //  for an unknown name lists the valid ones
    static autoPtr<Family> New
    (
        const dictionary& cloudProperties,
        const demCloudModelInputs& inputs
    )
    {
        const word modelType(cloudProperties.get<word>(Family::typeName));
        auto cstrIter = Family::dictionaryConstructorTablePtr_->cfind(modelType);
        if (!cstrIter.found())
        {
            FatalIOErrorInLookup
            (
                cloudProperties,
                Family::typeName,
                modelType,
                *Family::dictionaryConstructorTablePtr_
            ) << exit(FatalIOError);
        }
        return autoPtr<Family>(cstrIter()(cloudProperties, inputs));
    }

    //- The names <model>Coeffs of every model of the family ('none' has no
    //  coefficients): the entries of cloudProperties that may hold a model's
    //  coefficients
    static wordList coeffsNames()
    {
        wordList names;
        for (const word& name : Family::dictionaryConstructorTablePtr_->sortedToc())
        {
            if (name != "none")
            {
                names.append(name + "Coeffs");
            }
        }
        return names;
    }

    //- The model's coefficients
    const dictionary& coeffDict() const
    {
        return coeffDict_;
    }

    //- Set (or clear) this model's law in the DEM force laws
    virtual void configure(fines::dem::ForceLaws& laws) const = 0;
};

} // End namespace Foam

#endif
