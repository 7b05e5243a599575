/*---------------------------------------------------------------------------*\
Class
    Foam::contactModel

Description
    Run-time selectable contact model of the DEM cloud, chosen by the entry
    'contactModel' of constant/demCloudProperties. A model reads its coefficients
    and switches its force law of the DEM engine on (configured) or off
    ('none': the law is absent and costs nothing in the DEM's pair loop).

SourceFiles
    contactModel.C

\*---------------------------------------------------------------------------*/

#ifndef contactModel_H
#define contactModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "demCloudModelInputs.H"

#include "dem/forceLaws.h"

namespace Foam
{

class contactModel
{
public:

    //- Runtime type information
    TypeName("contactModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        contactModel,
        dictionary,
        (
            const dictionary& cloudProperties,
            const demCloudModelInputs& inputs
        ),
        (cloudProperties, inputs)
    );

    contactModel() = default;

    virtual ~contactModel() = default;

    //- The model named by the entry 'contactModel' of cloudProperties; the error
    //  for an unknown name lists the valid ones
    static autoPtr<contactModel> New
    (
        const dictionary& cloudProperties,
        const demCloudModelInputs& inputs
    );

    //- Set (or clear) this model's law in the DEM force laws
    virtual void configure(fines::dem::ForceLaws& laws) const = 0;
};

} // End namespace Foam

#endif
