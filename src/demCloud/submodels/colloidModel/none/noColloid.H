/*---------------------------------------------------------------------------*\
Class
    Foam::colloidModels::none

Description
    No DLVO force: the law is absent from the DEM engine and costs nothing.

SourceFiles
    noColloid.C

\*---------------------------------------------------------------------------*/

#ifndef colloidModels_none_H
#define colloidModels_none_H

#include "colloidModel.H"

namespace Foam
{
namespace colloidModels
{

class none
:
    public colloidModel
{
public:

    //- Runtime type information
    TypeName("none");

    none(const dictionary& cloudProperties, const demCloudModelInputs& inputs);

    void configure(fines::dem::ForceLaws& laws) const override;
};

} // End namespace colloidModels
} // End namespace Foam

#endif
