/*---------------------------------------------------------------------------*\
Class
    Foam::lubricationModel

Description
    Run-time selectable lubrication model of the DEM cloud, chosen by the entry
    'lubricationModel' of constant/demCloudProperties (demSubmodel: coefficients
    from <typeName>Coeffs).

SourceFiles
    lubricationModel.C

\*---------------------------------------------------------------------------*/

#ifndef lubricationModel_H
#define lubricationModel_H

#include "demSubmodel.H"

namespace Foam
{

class lubricationModel
:
    public demSubmodel<lubricationModel>
{
public:

    //- Runtime type information: the family's entry of demCloudProperties
    TypeName("lubricationModel");

    declareDemSubmodelTable(lubricationModel);

    using demSubmodel<lubricationModel>::demSubmodel;
};

} // End namespace Foam

#endif
