/*---------------------------------------------------------------------------*\
Class
    Foam::lubricationModels::none

Description
    No lubrication force: the law is absent from the DEM engine and costs nothing.

SourceFiles
    noLubrication.C

\*---------------------------------------------------------------------------*/

#ifndef lubricationModels_none_H
#define lubricationModels_none_H

#include "lubricationModel.H"

namespace Foam
{
namespace lubricationModels
{

class none
:
    public lubricationModel
{
public:

    //- Runtime type information
    TypeName("none");

    none(const dictionary& cloudProperties, const demCloudModelInputs& inputs);

    void configure(fines::dem::ForceLaws& laws) const override;
};

} // End namespace lubricationModels
} // End namespace Foam

#endif
