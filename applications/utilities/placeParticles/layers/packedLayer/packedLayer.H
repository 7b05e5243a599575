/*---------------------------------------------------------------------------*\
Class
    Foam::particleLayers::packedLayer

Description
    Packed layers on a square site lattice that tiles the periodic in-plane
    axes: as many sites as fit at a centre distance of 2 rMax + gap, spread
    evenly over the period. The layers stack along the wall-normal 'axis';
    how far apart and how shifted is the kind's (fcc, square). The first
    layer rests on the packed layers before it (the same lattice), or rMax +
    gap above the wall, unless firstLayerCentre is given.

        radius            2e-6; or uniform (rMin rMax);  [m]
        seed              1;    required with uniform radii
        layers            2;    number of layers
        axis              z;    wall-normal axis the layers stack along
        fixed             yes;  all its layers fixed (the bounding layer)
        gap               0;    optional: surface gap between neighbours
                                and to the wall [m], default 0
        firstLayerCentre  2e-6; optional [m]: the first layer's centre
                                along axis

SourceFiles
    packedLayer.C

\*---------------------------------------------------------------------------*/

#ifndef particleLayers_packedLayer_H
#define particleLayers_packedLayer_H

#include "particleLayer.H"
#include "radiusDistribution.H"

namespace Foam
{
namespace particleLayers
{

class packedLayer
:
    public particleLayer
{
    //- Read 'axis': x, y or z
    label readAxis() const;

    //- The lattice that tiles the in-plane axes of a wall-normal axis
    siteLattice tiling(label axis) const;

    //- Positive number of sites of spacing >= distance that tile the
    //  period along axis
    label sitesAlong(label axis, scalar distance) const;

    //- The first layer's centre height and parity, on lattice (the layers
    //  below) when that is valid and firstLayerCentre is not given
    void firstLayer
    (
        const siteLattice& lattice,
        scalar& height,
        label& parity
    ) const;

protected:

    radiusDistribution radius_;
    label nLayers_;
    bool fixed_;
    scalar gap_;
    //- Whether firstLayerCentre is given, and its value [m]
    bool firstCentreGiven_;
    scalar firstCentre_;
    label seed_;
    //- The layer's lattice; height and parity of its first layer unset
    siteLattice lattice_;

    //- Centre distance along axis from one layer to the next [m]
    virtual scalar rise() const = 0;

    //- Parity change from one layer to the next: 1 to sit in the
    //  hollows of the one below, 0 to sit straight above it
    virtual label parityStep() const = 0;

public:

    packedLayer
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
