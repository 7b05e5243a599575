/*---------------------------------------------------------------------------*\
Class
    Foam::contactModels::none

Description
    No contact law: the law is absent from the DEM engine and costs nothing.

SourceFiles
    noContact.C

\*---------------------------------------------------------------------------*/

#ifndef contactModels_none_H
#define contactModels_none_H

#include "contactModel.H"

namespace Foam
{
namespace contactModels
{

class none
:
    public contactModel
{
public:

    //- Runtime type information
    TypeName("none");

    none(const dictionary& cloudProperties, const demCloudModelInputs& inputs);

    void configure(fines::dem::ForceLaws& laws) const override;
};

} // End namespace contactModels
} // End namespace Foam

#endif
