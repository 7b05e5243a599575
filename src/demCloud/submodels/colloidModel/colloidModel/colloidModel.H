/*---------------------------------------------------------------------------*\
Class
    Foam::colloidModel

Description
    Run-time selectable colloid (DLVO) model of the DEM cloud, chosen by the entry
    'colloidModel' of constant/demCloudProperties. A model reads its coefficients
    and switches its force law of the DEM engine on (configured) or off
    ('none': the law is absent and costs nothing in the DEM's pair loop).

SourceFiles
    colloidModel.C

\*---------------------------------------------------------------------------*/

#ifndef colloidModel_H
#define colloidModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "demCloudModelInputs.H"

#include "dem/forceLaws.h"

namespace Foam
{

class colloidModel
{
public:

    //- Runtime type information
    TypeName("colloidModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        colloidModel,
        dictionary,
        (
            const dictionary& cloudProperties,
            const demCloudModelInputs& inputs
        ),
        (cloudProperties, inputs)
    );

    colloidModel() = default;

    virtual ~colloidModel() = default;

    //- The model named by the entry 'colloidModel' of cloudProperties; the error
    //  for an unknown name lists the valid ones
    static autoPtr<colloidModel> New
    (
        const dictionary& cloudProperties,
        const demCloudModelInputs& inputs
    );

    //- Set (or clear) this model's law in the DEM force laws
    virtual void configure(fines::dem::ForceLaws& laws) const = 0;
};

} // End namespace Foam

#endif
