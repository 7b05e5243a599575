/*---------------------------------------------------------------------------*\
Class
    Foam::contactModels::hookeCoulomb

Description
    Hooke normal spring, eq (13), with a Cundall-Strack tangential spring
    capped by Coulomb friction and dashpots from a restitution coefficient
    (fines::dem::ContactLaw). Coefficients in 'hookeCoulombCoeffs' of
    constant/demCloudProperties (the JSON scene's material keys):

        normalStiffness      0.5;    // k_n [N/m], required
        tangentialStiffness  0.14;   // k_t [N/m], default 2/7 k_n
        friction             0.3;    // [-], default 0
        restitution          0.9;    // in (0, 1], default 1

SourceFiles
    hookeCoulomb.C

\*---------------------------------------------------------------------------*/

#ifndef contactModels_hookeCoulomb_H
#define contactModels_hookeCoulomb_H

#include "contactModel.H"

namespace Foam
{
namespace contactModels
{

class hookeCoulomb
:
    public contactModel
{
    fines::dem::ContactLaw law_;

public:

    //- Runtime type information
    TypeName("hookeCoulomb");

    hookeCoulomb
    (
        const dictionary& cloudProperties,
        const demCloudModelInputs& inputs
    );

    void configure(fines::dem::ForceLaws& laws) const override;
};

} // End namespace contactModels
} // End namespace Foam

#endif
