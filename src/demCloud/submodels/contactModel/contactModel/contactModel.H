/*---------------------------------------------------------------------------*\
Class
    Foam::contactModel

Description
    Run-time selectable contact model of the DEM cloud, chosen by the entry
    'contactModel' of constant/demCloudProperties (demSubmodel: coefficients
    from <typeName>Coeffs).

SourceFiles
    contactModel.C

\*---------------------------------------------------------------------------*/

#ifndef contactModel_H
#define contactModel_H

#include "demSubmodel.H"

namespace Foam
{

class contactModel
:
    public demSubmodel<contactModel>
{
public:

    //- Runtime type information: the family's entry of demCloudProperties
    TypeName("contactModel");

    declareDemSubmodelTable(contactModel);

    using demSubmodel<contactModel>::demSubmodel;
};

} // End namespace Foam

#endif
