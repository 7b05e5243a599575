#pragma once
// What a run will hold in memory, against what the machine has: valid but
// huge inputs (a lattice spacing of 1e-12 m, a billion particles) are refused
// at start-up with the estimate, instead of ending in the kernel's
// out-of-memory kill halfway through the allocation.

#include <string>

namespace fines::dem
{

//- The machine's memory [bytes]: MemTotal of /proc/meminfo, else the
//  physical pages of sysconf; read once
double machineMemoryBytes();

//- Estimated bytes of lbmReference's D3Q15 lattice of `cells` cells: the 15
//  populations held three times (the lattice, the snapshot of the last good
//  state, the buffer of a checkpoint), the density and velocity fields of the
//  Mach check and the VTK output, and a solid mark
double latticeMemoryBytes(double cells);

//- Estimated bytes of the DEM for `particles` particles and a neighbour grid
//  of `neighbourCells` cells: the particle arrays (state, forces, wall
//  histories) twice (the system and its last good state), the neighbour
//  list's arrays, and a dozen listed pairs per particle
double demMemoryBytes(double particles, double neighbourCells);

//- Throws std::invalid_argument "<what> needs an estimated ... GiB of memory,
//  more than this machine's ... GiB" where `bytes` exceeds `available`
//  (default: machineMemoryBytes()) or is not a finite number
void checkMemory(double bytes, const std::string& what, double available = machineMemoryBytes());

} // namespace fines::dem
