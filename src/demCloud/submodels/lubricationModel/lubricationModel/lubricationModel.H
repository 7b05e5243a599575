/*---------------------------------------------------------------------------*\
Class
    Foam::lubricationModel

Description
    Run-time selectable lubrication model of the DEM cloud, chosen by the entry
    'lubricationModel' of constant/demCloudProperties. A model reads its coefficients
    and switches its force law of the DEM engine on (configured) or off
    ('none': the law is absent and costs nothing in the DEM's pair loop).

SourceFiles
    lubricationModel.C

\*---------------------------------------------------------------------------*/

#ifndef lubricationModel_H
#define lubricationModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "demCloudModelInputs.H"

#include "dem/forceLaws.h"

namespace Foam
{

class lubricationModel
{
public:

    //- Runtime type information
    TypeName("lubricationModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        lubricationModel,
        dictionary,
        (
            const dictionary& cloudProperties,
            const demCloudModelInputs& inputs
        ),
        (cloudProperties, inputs)
    );

    lubricationModel() = default;

    virtual ~lubricationModel() = default;

    //- The model named by the entry 'lubricationModel' of cloudProperties; the error
    //  for an unknown name lists the valid ones
    static autoPtr<lubricationModel> New
    (
        const dictionary& cloudProperties,
        const demCloudModelInputs& inputs
    );

    //- Set (or clear) this model's law in the DEM force laws
    virtual void configure(fines::dem::ForceLaws& laws) const = 0;
};

} // End namespace Foam

#endif
