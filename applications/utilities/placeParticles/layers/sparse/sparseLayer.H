/*---------------------------------------------------------------------------*\
Class
    Foam::particleLayers::sparse

Description
    A random subset of the hollow sites above the last packed layer: the
    sites the next fcc layer would take, chosen (and their radii drawn) from
    the seed.

        top
        {
            type        sparse;
            radius      uniform (1.5e-6 2e-6);  // or one radius [m]
            count       3;          // or fraction 0.25; of the hollow sites
            seed        5;          // required: which sites
            fixed       no;         // optional, default no
        }

SourceFiles
    sparseLayer.C

\*---------------------------------------------------------------------------*/

#ifndef particleLayers_sparse_H
#define particleLayers_sparse_H

#include "particleLayer.H"
#include "radiusDistribution.H"

namespace Foam
{
namespace particleLayers
{

class sparse
:
    public particleLayer
{
    radiusDistribution radius_;
    bool fixed_;
    //- Whether 'count' (else 'fraction') is given, and its value
    bool countGiven_;
    label count_;
    scalar fraction_;
    label seed_;

    //- The number of the sites to fill
    label count(label nSites) const;

public:

    //- Runtime type information
    TypeName("sparse");

    sparse(const word& name, const dictionary& dict, const placementBox& box);

    void place
    (
        DynamicList<placedParticle>& particles,
        siteLattice& lattice
    ) const override;
};

} // End namespace particleLayers
} // End namespace Foam

#endif
