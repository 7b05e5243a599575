// Verlet neighbour list built in O(N) from linked cells, with periodic images.
//
// A pair is listed with the periodic image of its second particle that brings
// it within range: (i, j, image) stands for particle j shifted by
// image * box length. Positions are wrapped into the box only when the list is
// rebuilt, so the images stay valid in between; a skin lets the list live
// until some particle has moved half of it. Every unordered pair appears once,
// a particle and its own image included when the box is that small; pairs of
// two fixed particles are left out.
#pragma once

#include "dem/box.h"
#include "dem/particles.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace fines::dem
{

struct NeighbourPair
{
    int i;
    int j;
    //- Periodic image of j: -1, 0 or +1 per axis
    std::array<std::int8_t, 3> image;
    //- Whether the image is not j itself (most pairs: no shift to add)
    bool shifted = false;
    //- Tangential spring displacement of the contact [m] (contact history)
    Vector3 tangentialDisplacement = Vector3::Zero();
    //- Contact dashpot of the pair [kg/s], filled in by the DEM after each
    //  build (it depends on the two masses only)
    double dashpot = 0.0;
};

class NeighbourList
{
  public:
    //- Pairs are listed when their surfaces are closer than range + skin [m]
    NeighbourList(double range, double skin);

    //- Wrap the positions into the box (counting images) and list the pairs
    //  again; contact histories carry over to the same physical pairs.
    void rebuild(Particles& particles, const Box& box);

    //- The most linked cells the list makes for `particles` particles:
    //  cells at least as large as the reach are all the search needs; more
    //  than a few per particle only cost memory (tiny particles in a large box
    //  would ask for billions)
    static long long maxCells(std::size_t particles)
    {
        return std::max(64LL, 8LL * static_cast<long long>(particles));
    }

    const std::vector<NeighbourPair>& pairs() const { return pairs_; }
    std::vector<NeighbourPair>& pairs() { return pairs_; }

    //- Positions at the last build [m]
    const std::vector<Vector3>& positionsAtBuild() const { return positionAtBuild_; }

    long builds() const { return builds_; }

    //- Put back a list as it was (for a restart, DemSystem::readState): the
    //  pairs with their histories, the positions at the build and the build
    //  count
    void restore(std::vector<NeighbourPair> pairs, std::vector<Vector3> positionsAtBuild,
                 long builds)
    {
        pairs_ = std::move(pairs);
        positionAtBuild_ = std::move(positionsAtBuild);
        builds_ = builds;
    }
    double range() const { return range_; }
    double skin() const { return skin_; }

    //- Shift [m] of periodic image of a pair
    static Vector3 shift(const NeighbourPair& pair, const Vector3& length)
    {
        return Vector3(pair.image[0] * length.x(), pair.image[1] * length.y(),
                       pair.image[2] * length.z());
    }

  private:
    double range_;
    double skin_;
    std::vector<NeighbourPair> pairs_;
    std::vector<Vector3> positionAtBuild_;
    long builds_ = 0;
};

} // namespace fines::dem
