/*---------------------------------------------------------------------------*\
Class
    Foam::particleLayers::explicitPositions

Description
    Particles at given positions (type explicit).

        single
        {
            type        explicit;
            radius      1e-6;       // or uniform (rMin rMax) with a seed [m]
            fixed       no;
            positions   ((8e-6 4e-6 10.5e-6));  // [m]
        }

SourceFiles
    explicitLayer.C

\*---------------------------------------------------------------------------*/

#ifndef particleLayers_explicitPositions_H
#define particleLayers_explicitPositions_H

#include "particleLayer.H"
#include "radiusDistribution.H"

namespace Foam
{
namespace particleLayers
{

class explicitPositions
:
    public particleLayer
{
    radiusDistribution radius_;
    bool fixed_;
    List<vector> positions_;
    label seed_;

public:

    //- Runtime type information
    TypeName("explicit");

    explicitPositions
    (
        const word& name,
        const dictionary& dict,
        const placementBox& box
    );

    void place
    (
        DynamicList<placedParticle>& particles,
        siteLattice& lattice
    ) const override;
};

} // End namespace particleLayers
} // End namespace Foam

#endif
