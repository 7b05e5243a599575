// The binary state codec as the lattice Boltzmann reference names it: the
// project's one codec (dem/binaryState.h), which the lattice's populations,
// lbmDem's checkpoint and the DEM's state share.
#pragma once

#include "dem/binaryState.h"

namespace fines::lbm
{

namespace binary = fines::binary;

} // namespace fines::lbm
