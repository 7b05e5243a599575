#include "lbmDemCheckpoint.h"

#include "dem/binaryState.h"
#include "dem/demSystem.h"
#include "lbm/fluidLattice.h"

#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace fines::lbmDem
{

namespace
{

const char* const checkpointTag = "fines::lbmDem::checkpoint";
constexpr std::uint32_t checkpointVersion = 1;

void putCheckpoint(std::ostream& out, const CheckpointHeader& h, const lbm::FluidLattice* lattice,
                   const dem::DemSystem& system)
{
    binary::putTag(out, checkpointTag, checkpointVersion);
    binary::put(out, h.step);
    binary::put(out, h.time);
    binary::put(out, h.dt);
    binary::put(out, std::uint8_t(h.hasFluid));
    binary::put(out, h.cells);
    binary::put(out, h.particles);
    binary::put(out, h.vtkFiles);
    binary::put(out, h.lastSubSteps);
    binary::put(out, h.machSeen);
    binary::put(out, h.seriesBytes);
    if (lattice) lattice->writeState(out);
    system.writeState(out);
}

CheckpointHeader getHeader(std::istream& in)
{
    CheckpointHeader h;
    binary::getTag(in, checkpointTag, checkpointVersion);
    h.step = binary::get<std::int64_t>(in, "the step count");
    h.time = binary::get<double>(in, "the time");
    h.dt = binary::get<double>(in, "the time step");
    h.hasFluid = binary::get<std::uint8_t>(in, "whether there is a fluid") != 0;
    h.cells = binary::get<std::int64_t>(in, "the cell count");
    h.particles = binary::get<std::uint64_t>(in, "the particle count");
    h.vtkFiles = binary::get<std::int32_t>(in, "the VTK file count");
    h.lastSubSteps = binary::get<std::int32_t>(in, "the DEM sub-steps");
    h.machSeen = binary::get<double>(in, "the largest Mach number");
    h.seriesBytes = binary::get<std::uint64_t>(in, "the length of particles.csv");
    return h;
}

//- Empty when the checkpoint h fits the scene's expected header; else how
//  it differs
std::string mismatch(const CheckpointHeader& h, const CheckpointHeader& expected)
{
    std::ostringstream m;
    if (h.hasFluid != expected.hasFluid)
    {
        m << "it was written by a run " << (h.hasFluid ? "with" : "without")
          << " a fluid section, the scene now has " << (expected.hasFluid ? "one" : "none");
    }
    else if (h.cells != expected.cells)
    {
        m << "it was written for " << h.cells << " lattice cells, the scene has " << expected.cells;
    }
    else if (h.particles != expected.particles)
    {
        m << "it holds " << h.particles << " particles, the scene has " << expected.particles;
    }
    else if (h.dt != expected.dt)
    {
        m.precision(12);
        m << "it was written with a step of " << h.dt << " s, the scene now gives " << expected.dt
          << " s (" << (h.hasFluid ? "fluid.tau, spacing or viscosity" : "time.step")
          << " changed)";
    }
    return m.str();
}

} // namespace

void writeCheckpointFile(const fs::path& path, const CheckpointHeader& h,
                         const lbm::FluidLattice* lattice, const dem::DemSystem& system)
{
    const fs::path part = path.string() + ".part";
    {
        std::ofstream out(part, std::ios::binary | std::ios::trunc);
        putCheckpoint(out, h, lattice, system);
        out.close();
        if (!out) throw std::runtime_error("cannot write the checkpoint '" + part.string() + "'");
    }
    fs::rename(part, path);
}

CheckpointHeader readCheckpoint(const fs::path& path, const CheckpointHeader& expected,
                                lbm::FluidLattice* lattice, dem::DemSystem& system)
{
    const std::string name = path.string();
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        throw InputError(name
                         + ": no checkpoint to restart from (lbmDem writes it at "
                           "output.checkpointInterval, at the end of a run and when "
                           "a run fails)");
    }
    CheckpointHeader h;
    try
    {
        h = getHeader(in);
        const std::string differs = mismatch(h, expected);
        if (!differs.empty())
        {
            throw InputError(name + ": the checkpoint does not belong to this scene: " + differs);
        }
        if (lattice) lattice->readState(in);
        system.readState(in, name);
    }
    catch (const std::runtime_error& e)
    {
        const std::string what = e.what();
        throw InputError(what.rfind(name, 0) == 0 ? what : name + ": " + what);
    }
    return h;
}

void cutSeries(const fs::path& path, std::uint64_t bytes)
{
    std::error_code error;
    const auto size = fs::file_size(path, error);
    if (error || size < bytes)
    {
        throw InputError(
            path.string() + ": the particle time series of the checkpoint (" + std::to_string(bytes)
            + " bytes) is "
            + (error ? std::string("missing") : "cut short (" + std::to_string(size) + " bytes)")
            + "; restart needs the series the checkpoint was written with");
    }
    fs::resize_file(path, bytes);
}

} // namespace fines::lbmDem
