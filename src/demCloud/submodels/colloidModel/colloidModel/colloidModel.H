/*---------------------------------------------------------------------------*\
Class
    Foam::colloidModel

Description
    Run-time selectable colloid (DLVO) model of the DEM cloud, chosen by the entry
    'colloidModel' of constant/demCloudProperties (demSubmodel: coefficients
    from <typeName>Coeffs).

SourceFiles
    colloidModel.C

\*---------------------------------------------------------------------------*/

#ifndef colloidModel_H
#define colloidModel_H

#include "demSubmodel.H"

namespace Foam
{

class colloidModel
:
    public demSubmodel<colloidModel>
{
public:

    //- Runtime type information: the family's entry of demCloudProperties
    TypeName("colloidModel");

    declareDemSubmodelTable(colloidModel);

    using demSubmodel<colloidModel>::demSubmodel;
};

} // End namespace Foam

#endif
