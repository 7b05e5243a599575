// What the golden tests take from a DEM system beyond its particle arrays.
#pragma once

#include "dem/demSystem.h"

#include <vector>

namespace fines::golden
{

//- Every particle's position counting the periodic images crossed [m]: a
//  centre on a periodic face compares equal whichever side round-off puts it
inline std::vector<Eigen::Vector3d> unwrappedPositions(const dem::DemSystem& system)
{
    std::vector<Eigen::Vector3d> x;
    for (std::size_t i = 0; i < system.particles().size(); ++i)
    {
        x.push_back(system.unwrappedPosition(i));
    }
    return x;
}

} // namespace fines::golden
