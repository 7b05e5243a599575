/*---------------------------------------------------------------------------*\
Class
    Foam::colloidModels::dlvo

Description
    DLVO attraction and repulsion between particles and with the walls
    (src/colloid: van der Waals eqs (1)-(4), double layer eq (8) or (7a)),
    from the dictionary 'dlvoCoeffs' of constant/demCloudProperties, read by
    the JSON scene's reader of forces.dlvo (fines::dem::readDlvoLaw): keys,
    units and defaults as in src/dem/sceneFormat.md; the cut-off must be
    below the range:

        hamaker              2.02e-21;  // A132 [J], required
        debyeLength          6.05e-10;  // [m], or instead
        // salinity 1.88; valence 1;    // [mol/m^3], [-] (eq (7b))
        relativePermittivity 78.5;      // default 78.5
        edlModel             zhang;     // zhang (eq 8) or hhf (eq 7a)
        particlePotential    -0.03;     // [V], required
        wallPotential        -0.03;     // [V], default particlePotential
        cutoff               2e-8;      // [m], default 1% smallest radius
        range                2e-6;      // [m], default smallest radius

SourceFiles
    dlvo.C

\*---------------------------------------------------------------------------*/

#ifndef colloidModels_dlvo_H
#define colloidModels_dlvo_H

#include "colloidModel.H"

namespace Foam
{
namespace colloidModels
{

class dlvo
:
    public colloidModel
{
    fines::dem::DlvoLaw law_;

public:

    //- Runtime type information
    TypeName("dlvo");

    dlvo
    (
        const dictionary& cloudProperties,
        const demCloudModelInputs& inputs
    );

    void configure(fines::dem::ForceLaws& laws) const override;
};

} // End namespace colloidModels
} // End namespace Foam

#endif
