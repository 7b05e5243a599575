// lbmDem's checkpoint.bin: a block "fines::lbmDem::checkpoint" (the codec
// of dem/binaryState.h: tag, version, byte-order mark, size of a double),
// then the run's bookkeeping (CheckpointHeader, field by field), the
// lattice's block (FluidLattice::writeState; absent without fluid) and the
// DEM's (DemSystem::writeState). Version 1.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>

namespace fines::dem
{
class DemSystem;
}

namespace fines::lbm
{
class FluidLattice;
}

namespace fines::lbmDem
{

//- Bad input found after the scene was read (a checkpoint that does not fit,
//  a scene whose numbers the run cannot take): exit status 1
struct InputError : std::invalid_argument
{
    using std::invalid_argument::invalid_argument;
};

struct CheckpointHeader
{
    //- Steps done (coupled steps, or DEM steps without fluid) and the time [s]
    std::int64_t step = 0;
    double time = 0.0;
    //- The step [s]; a restart needs the same, for the same output times
    double dt = 0.0;
    bool hasFluid = false;
    std::int64_t cells = 0;
    std::uint64_t particles = 0;
    //- Output counters, so that the summary counts the whole run
    std::int32_t vtkFiles = 0;
    std::int32_t lastSubSteps = 0;
    double machSeen = 0.0;
    //- Bytes of particles.csv that belong to this state: the header and the
    //  rows of the regular output times up to step (a row written only
    //  because a shorter run ended there is not among them)
    std::uint64_t seriesBytes = 0;
};

//- Written beside it and renamed, so that a run killed while writing leaves
//  the previous checkpoint whole. Throws std::runtime_error when writing fails.
void writeCheckpointFile(const std::filesystem::path& path, const CheckpointHeader& h,
                         const lbm::FluidLattice* lattice, const dem::DemSystem& system);

//- Reads checkpoint.bin into the lattice (with fluid) and the system, and
//  checks that it belongs to this scene (expected: its dt, hasFluid, cells
//  and particles). Throws InputError naming the file.
CheckpointHeader readCheckpoint(const std::filesystem::path& path, const CheckpointHeader& expected,
                                lbm::FluidLattice* lattice, dem::DemSystem& system);

//- particles.csv cut back to what belongs to the checkpoint, to be continued.
//  Throws InputError when it is missing or shorter.
void cutSeries(const std::filesystem::path& path, std::uint64_t bytes);

} // namespace fines::lbmDem
