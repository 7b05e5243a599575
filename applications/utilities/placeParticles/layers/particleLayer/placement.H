/*---------------------------------------------------------------------------*\
Description
    What the layers of placeParticles share: the box they fill (the mesh's
    bounds and which axes are periodic), the particles placed so far, and the
    site lattice of the last packed layers, on which the layers above rest.

SourceFiles
    placement.C

\*---------------------------------------------------------------------------*/

#ifndef placement_H
#define placement_H

#include "boundBox.H"
#include "boolList.H"
#include "DynamicList.H"
#include "word.H"
#include "dictionary.H"

namespace Foam
{

class polyMesh;

//- One placed sphere
struct placedParticle
{
    scalar radius;
    vector position;
    bool fixed;
    //- Name of the layer that placed it, for messages
    word layer;
};

//- The box the particles fill: cyclic patches make an axis periodic,
//  anything else bounds it (walls)
struct placementBox
{
    boundBox bounds;
    vector length;
    boolList periodic;

    explicit placementBox(const polyMesh& mesh);

    //- The longest side [m]: no radius or gap can be larger
    scalar longestSide() const;
};

//- The site lattice of the last packed layers, for the layers above
struct siteLattice
{
    bool valid = false;
    label axis = -1;
    //- In-plane axes and their site counts and spacings [m]
    label b = -1, c = -1;
    label nb = 0, nc = 0;
    scalar sb = 0, sc = 0;
    //- Smallest centre distance 2 rMax + gap [m]
    scalar distance = 0;
    //- Centre height of the last layer along axis [m] and its in-plane
    //  offset parity (odd layers sit half a spacing over)
    scalar height = 0;
    label parity = 0;

    //- Height between a layer and one resting in its hollows; 0 when the
    //  in-plane spacing is too wide for the layer to rest on the one below
    scalar hollowHeight() const;

    //- Sites of one layer at the given height and parity
    List<vector> layerSites
    (
        const boundBox& bounds,
        scalar height,
        label parity
    ) const;
};

} // End namespace Foam

#endif
