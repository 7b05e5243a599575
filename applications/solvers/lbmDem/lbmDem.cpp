// lbmDem: run a coupled LBM-DEM scene: the DEM scene of src/dem/sceneFormat.md
// with its "fluid" section, a D3Q15 lattice over the whole box, coupled by the
// Noble-Torczynski immersed boundary (lbmReference, CoupledSystem). A scene
// without a fluid section runs the DEM alone (as demRun does: no lattice is
// made, the same outputs), so that a dry scene costs no lattice.
//
// Writes, in the scene's output folder: particles.csv (the project's particle
// time series, fh = the fluid's force) at output.interval, fluid_<step>.vti at
// fluid.vtkInterval, checkpoint.bin (the whole state, for -restart) at
// output.checkpointInterval and at the end, summary.json at the end, and, if
// the run fails (a non-finite fluid or particle state, a lattice Mach number
// above fluid.maxMach, a particle through a wall, the DEM's energy and overlap
// checks), lastGoodState.csv with the last particle state that passed the
// checks and checkpoint.bin of that state, to restart from.
//
// lbmDem scene.json -restart (or "restart": true in the scene) continues from
// checkpoint.bin: particles.csv is cut back to the rows written up to the
// checkpoint and continued, so that on one thread it ends identical, byte for
// byte, to that of an uninterrupted run.
// Exit status: 0 done, 1 bad input (a bad or missing checkpoint included),
// 2 the run failed.
#include "dem/particleTimeSeries.h"
#include "dem/progress.h"
#include "dem/scene.h"
#include "lbm/binaryState.h"
#include "lbm/coupledSystem.h"
#include "lbm/fluidLattice.h"
#include "lbm/fluidSettings.h"
#include "lbm/immersedBoundary.h"
#include "lbm/units.h"
#include "lbm/vtkWriter.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace fs = std::filesystem;
using namespace fines;
using dem::SceneError;
using dem::SceneSection;
using lbm::FluidSettings;

namespace
{

std::string format(double x)
{
    std::ostringstream s;
    s << x;
    return s.str();
}

//- Bad input found after the scene was read (a checkpoint that does not fit)
struct InputError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

struct Arguments
{
    std::string scene;
    bool restart = false;
};

//- Empty when the arguments are not a run (help, or a usage error)
std::optional<Arguments> parseArguments(int argc, char* argv[], int* status)
{
    Arguments a;
    bool help = false, bad = false;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        if (arg == "-help" || arg == "--help") help = true;
        else if (arg == "-restart") a.restart = true;
        else if (!arg.empty() && arg[0] != '-' && a.scene.empty()) a.scene = arg;
        else bad = true;
    }
    if (!help && !bad && !a.scene.empty()) return a;
    std::cout << "Usage: lbmDem <scene.json> [-restart]\n"
                 "Runs a coupled lattice Boltzmann - DEM scene (the DEM alone without a\n"
                 "fluid section); the scene format, every key with its unit, the fluid\n"
                 "section included, is documented in src/dem/sceneFormat.md.\n"
                 "  -restart  continue from <output>/checkpoint.bin (also \"restart\": true\n"
                 "            in the scene)\n";
    *status = help && !bad ? 0 : 1;
    return std::nullopt;
}

//- Where a failed fluid check failed: the first non-finite cell, or else
//  the fastest, by index and centre [m]
std::string whereInFluid(const lbm::FluidLattice& lattice, const lbm::LatticeUnits& units,
                         const Eigen::Vector3d& origin)
{
    const lbm::Domain& d = lattice.domain();
    const lbm::MacroscopicFields f = lattice.fields();
    std::int64_t at = 0;
    double fastest = -1.0;
    for (std::int64_t n = 0; n < d.cells(); ++n)
    {
        const auto& u = f.u[std::size_t(n)];
        const double speed = std::sqrt(u[0]*u[0] + u[1]*u[1] + u[2]*u[2]);
        if (!std::isfinite(speed) || !std::isfinite(f.rho[std::size_t(n)]))
        {
            at = n;
            break;
        }
        if (speed > fastest)
        {
            fastest = speed;
            at = n;
        }
    }
    const int ix = int(at % d.nx), iy = int((at/d.nx) % d.ny), iz = int(at/(std::int64_t(d.nx)*d.ny));
    std::ostringstream s;
    s << "cell (" << ix << ", " << iy << ", " << iz << ") at ("
      << origin[0] + (ix + 0.5)*units.dx << ", " << origin[1] + (iy + 0.5)*units.dx << ", "
      << origin[2] + (iz + 0.5)*units.dx << ") m";
    return s.str();
}

//- Empty when the fluid is healthy; otherwise what failed, where and when
std::string checkFluid(const lbm::FluidLattice& lattice, const lbm::LatticeUnits& units,
                       const Eigen::Vector3d& origin, double maxMach, double time,
                       std::int64_t step, double* machSeen)
{
    const double mass = lattice.totalMass();
    const double umax = lattice.maxSpeed();
    std::ostringstream msg;
    if (!std::isfinite(mass) || !std::isfinite(umax))
    {
        msg << "the fluid state is not finite (total mass " << mass << ", max speed " << umax
            << " dx/dt; first in " << whereInFluid(lattice, units, origin) << ") at t = " << time
            << " s (step " << step << ")";
        return msg.str();
    }
    const double ma = units.machNumber(units.velocityToSI(umax));
    *machSeen = std::max(*machSeen, ma);
    if (ma > maxMach)
    {
        msg << "the lattice Mach number of the fastest cell, " << ma << " (u = "
            << units.velocityToSI(umax) << " m/s in " << whereInFluid(lattice, units, origin)
            << "), exceeds fluid.maxMach = " << maxMach << " at t = " << time << " s (step "
            << step << "): lower the driving force, or lower tau or the spacing";
        return msg.str();
    }
    return {};
}

// ---- Checkpoint --------------------------------------------------------------
//
// checkpoint.bin: a block "fines::lbmDem::checkpoint" (lbm/binaryState.h:
// tag, version, byte-order mark, size of a double), then this run's
// bookkeeping (CheckpointHeader, field by field), the lattice's block
// (FluidLattice::writeState; absent without fluid) and the DEM's
// (DemSystem::writeState). Version 1.

const char* const checkpointTag = "fines::lbmDem::checkpoint";
constexpr std::uint32_t checkpointVersion = 1;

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

void putCheckpoint(std::ostream& out, const CheckpointHeader& h,
                   const lbm::FluidLattice* lattice, const dem::DemSystem& system)
{
    namespace b = lbm::binary;
    b::putTag(out, checkpointTag, checkpointVersion);
    b::put(out, h.step);
    b::put(out, h.time);
    b::put(out, h.dt);
    b::put(out, std::uint8_t(h.hasFluid));
    b::put(out, h.cells);
    b::put(out, h.particles);
    b::put(out, h.vtkFiles);
    b::put(out, h.lastSubSteps);
    b::put(out, h.machSeen);
    b::put(out, h.seriesBytes);
    if (lattice) lattice->writeState(out);
    system.writeState(out);
}

//- Written beside it and renamed, so that a run killed while writing leaves
//  the previous checkpoint whole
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

//- Reads checkpoint.bin into the lattice (with fluid) and the system, and
//  checks that it belongs to this scene. Throws InputError naming the file.
CheckpointHeader readCheckpoint(const fs::path& path, const CheckpointHeader& expected,
                                lbm::FluidLattice* lattice, dem::DemSystem& system)
{
    const std::string name = path.string();
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        throw InputError(name + ": no checkpoint to restart from (lbmDem writes it at "
                                "output.checkpointInterval, at the end of a run and when "
                                "a run fails)");
    }
    namespace b = lbm::binary;
    CheckpointHeader h;
    try
    {
        b::getTag(in, checkpointTag, checkpointVersion);
        h.step = b::get<std::int64_t>(in, "the step count");
        h.time = b::get<double>(in, "the time");
        h.dt = b::get<double>(in, "the time step");
        h.hasFluid = b::get<std::uint8_t>(in, "whether there is a fluid") != 0;
        h.cells = b::get<std::int64_t>(in, "the cell count");
        h.particles = b::get<std::uint64_t>(in, "the particle count");
        h.vtkFiles = b::get<std::int32_t>(in, "the VTK file count");
        h.lastSubSteps = b::get<std::int32_t>(in, "the DEM sub-steps");
        h.machSeen = b::get<double>(in, "the largest Mach number");
        h.seriesBytes = b::get<std::uint64_t>(in, "the length of particles.csv");
        std::ostringstream mismatch;
        if (h.hasFluid != expected.hasFluid)
        {
            mismatch << "it was written by a run " << (h.hasFluid ? "with" : "without")
                     << " a fluid section, the scene now has " << (expected.hasFluid ? "one" : "none");
        }
        else if (h.cells != expected.cells)
        {
            mismatch << "it was written for " << h.cells << " lattice cells, the scene has "
                     << expected.cells;
        }
        else if (h.particles != expected.particles)
        {
            mismatch << "it holds " << h.particles << " particles, the scene has "
                     << expected.particles;
        }
        else if (h.dt != expected.dt)
        {
            mismatch.precision(12);
            mismatch << "it was written with a step of " << h.dt << " s, the scene now gives "
                     << expected.dt << " s (" << (h.hasFluid ? "fluid.tau, spacing or viscosity"
                                                             : "time.step")
                     << " changed)";
        }
        if (!mismatch.str().empty())
        {
            throw InputError(name + ": the checkpoint does not belong to this scene: "
                             + mismatch.str());
        }
        if (lattice) lattice->readState(in);
        system.readState(in, name);
    }
    catch (const InputError&)
    {
        throw;
    }
    catch (const std::runtime_error& e)
    {
        const std::string what = e.what();
        throw InputError(what.rfind(name, 0) == 0 ? what : name + ": " + what);
    }
    return h;
}

//- particles.csv cut back to what belongs to the checkpoint, to be continued
void cutSeries(const fs::path& path, std::uint64_t bytes)
{
    std::error_code error;
    const auto size = fs::file_size(path, error);
    if (error || size < bytes)
    {
        throw InputError(path.string() + ": the particle time series of the checkpoint ("
                         + std::to_string(bytes) + " bytes) is "
                         + (error ? std::string("missing") : "cut short ("
                                                                 + std::to_string(size)
                                                                 + " bytes)")
                         + "; restart needs the series the checkpoint was written with");
    }
    fs::resize_file(path, bytes);
}

} // namespace

int main(int argc, char* argv[])
{
    int usageStatus = 0;
    const std::optional<Arguments> args = parseArguments(argc, argv, &usageStatus);
    if (!args) return usageStatus;

    std::optional<dem::Scene> scene;
    std::optional<FluidSettings> settings;
    std::optional<dem::DemSystem> system;
    int subSteps = 0;
    bool restart = args->restart;
    double checkpointInterval = 0.0;
    try
    {
        scene = dem::readScene(args->scene);
        const SceneSection root(scene->file, "", scene->document);
        restart = restart || root.boolean("restart", false);
        if (const auto out = root.optionalSection("output"))
        {
            checkpointInterval =
                out->nonNegative("checkpointInterval", "checkpoint interval [s]", 0.0);
        }
        if (lbm::hasFluid(*scene))
        {
            settings = lbm::readFluid(*scene);
            // The step is the lattice's; eq (14) applies to the DEM sub-step
            // (checked below), not to the coupled step
            scene->run.timeStep = 0.0;
        }
        system = dem::buildSystem(*scene);
        if (settings && settings->demSubSteps > 0)
        {
            const double dt = settings->units.dt;
            const double bound = system->timeStepBound(scene->run.lambda);
            subSteps = settings->demSubSteps;
            if (dt/subSteps > bound && !scene->run.allowStepAboveBound)
            {
                root.section("fluid").fail(
                    "demSubSteps", "the DEM sub-step dt/n = " + format(dt/subSteps)
                                       + " s exceeds " + system->stepBoundText(scene->run.lambda)
                                       + "; raise demSubSteps, leave it out (then from that "
                                         "bound) or set time.allowStepAboveBound to true");
            }
        }
    }
    catch (const SceneError& e)
    {
        std::cerr << "lbmDem: " << e.what() << '\n';
        return 1;
    }
    catch (const std::invalid_argument& e)
    {
        std::cerr << "lbmDem: " << args->scene << ": fluid: " << e.what() << '\n';
        return 1;
    }

    const dem::RunControl& run = scene->run;
    const bool fluid = settings.has_value();
    const fs::path output = fs::path(args->scene).parent_path() / run.outputDirectory;
    fs::create_directories(output);
    const fs::path seriesPath = output / "particles.csv";
    const fs::path checkpointPath = output / "checkpoint.bin";

    // The fluid and its coupling, with a fluid section only
    std::unique_ptr<lbm::FluidLattice> lattice;
    std::unique_ptr<lbm::ImmersedBoundary> ib;
    std::unique_ptr<lbm::CoupledSystem> coupled;
    if (fluid)
    {
        const lbm::LatticeUnits& units = settings->units;
        lattice = std::make_unique<lbm::FluidLattice>(settings->domain, units.tau);
        const Eigen::Vector3d& d = settings->driveValue;
        if (settings->drive == FluidSettings::Drive::bodyForce)
        {
            lattice->setAcceleration({units.accelerationToLattice(d[0]),
                                      units.accelerationToLattice(d[1]),
                                      units.accelerationToLattice(d[2])});
        }
        else if (settings->drive == FluidSettings::Drive::pressureGradient)
        {
            lattice->setForceDensity({units.pressureGradientToForceDensity(d[0]),
                                      units.pressureGradientToForceDensity(d[1]),
                                      units.pressureGradientToForceDensity(d[2])});
        }
        lattice->initialiseUniform(1.0, {0.0, 0.0, 0.0});
        ib = std::make_unique<lbm::ImmersedBoundary>(*lattice, units, settings->collision,
                                                     scene->box.lo);
        lbm::CouplingOptions options;
        options.subSteps = subSteps;
        options.lambda = run.lambda;
        // -grad p standing behind the drive, N/m^3
        if (settings->driveOnParticles) options.drivingForceDensity = settings->drivingForceDensity();
        coupled = std::make_unique<lbm::CoupledSystem>(*lattice, *ib, *system, units, options);
    }

    const double dt = fluid ? settings->units.dt : run.timeStep;
    const long steps = std::max(1L, std::lround(run.endTime/dt));
    const long outputEvery = std::max(1L, std::lround(run.outputInterval/dt));
    const long vtkEvery = fluid && settings->vtkInterval > 0.0
        ? std::max(1L, std::lround(settings->vtkInterval/dt)) : 0;
    const long checkpointEvery =
        checkpointInterval > 0.0 ? std::max(1L, std::lround(checkpointInterval/dt)) : 0;
    const long checkEvery = std::min(outputEvery, 100L);
    const std::int64_t cells = fluid ? settings->domain.cells() : 0;
    const std::array<double, 3> origin{scene->box.lo[0], scene->box.lo[1], scene->box.lo[2]};

    CheckpointHeader state;
    state.dt = dt;
    state.hasFluid = fluid;
    state.cells = cells;
    state.particles = system->particles().size();
    double machSeen = 0.0;
    int vtkFiles = 0;
    long first = 1;
    double restartedFrom = -1.0;
    std::optional<dem::ParticleTimeSeriesWriter> series;
    try
    {
        if (restart)
        {
            const CheckpointHeader saved =
                readCheckpoint(checkpointPath, state, lattice.get(), *system);
            if (saved.step >= steps)
            {
                throw InputError(checkpointPath.string() + ": the checkpoint is at t = "
                                 + format(saved.time) + " s (step " + std::to_string(saved.step)
                                 + "), at or after time.end = " + format(run.endTime)
                                 + " s (step " + std::to_string(steps)
                                 + "): nothing to continue; raise time.end");
            }
            cutSeries(seriesPath, saved.seriesBytes);
            state.seriesBytes = saved.seriesBytes;
            machSeen = saved.machSeen;
            vtkFiles = saved.vtkFiles;
            if (coupled) coupled->restoreSteps(saved.step, saved.lastSubSteps);
            first = long(saved.step) + 1;
            restartedFrom = saved.time;
            series.emplace(seriesPath.string(), saved.time);
        }
    }
    catch (const std::runtime_error& e)
    {
        std::cerr << "lbmDem: " << e.what() << '\n';
        return 1;
    }

    if (fluid)
    {
        const lbm::LatticeUnits& units = settings->units;
        std::printf("lbmDem: %d x %d x %d cells, %s\n", settings->domain.nx, settings->domain.ny,
                    settings->domain.nz, units.summary().c_str());
        for (const std::string& note : units.warnings())
            std::printf("lbmDem: %s\n", note.c_str());
        std::printf("lbmDem: %zu particles, %ld steps of %.4g s, %d DEM sub-steps per step "
                    "(%s), output every %ld steps to %s\n",
                    system->particles().size(), steps, dt, coupled->subStepsFor(),
                    subSteps > 0 ? "fluid.demSubSteps"
                    : system->lubricationStepBound() < system->contactStepBound(run.lambda)
                        ? "the lubrication bound" : "eq (14)",
                    outputEvery, output.string().c_str());
    }
    else
    {
        const double bound = system->timeStepBound(run.lambda);
        std::printf("lbmDem: no fluid section: the DEM alone, %zu particles, %ld steps of "
                    "%.4g s (step bound: %s), output every %ld steps to %s\n",
                    system->particles().size(), steps, dt,
                    std::isfinite(bound) ? system->stepBoundText(run.lambda).c_str()
                                         : "none: no contact or lubrication law, or no free "
                                           "particle",
                    outputEvery, output.string().c_str());
    }
    if (restart)
    {
        std::printf("lbmDem: restarting from %s at t = %.6g s (step %ld)\n",
                    checkpointPath.string().c_str(), restartedFrom, first - 1);
    }
    std::fflush(stdout);

    auto writeFields = [&](std::int64_t step) {
        char name[64];
        std::snprintf(name, sizeof name, "fluid_%08lld.vti", static_cast<long long>(step));
        lbm::writeVti((output / name).string(), *lattice, settings->units, origin);
        ++vtkFiles;
    };
    auto now = [&] { return fluid ? coupled->time() : system->time(); };
    // The bookkeeping of the state after step s
    auto header = [&](long s) {
        state.step = s;
        state.time = now();
        state.vtkFiles = vtkFiles;
        state.lastSubSteps = fluid ? coupled->lastSubSteps() : 0;
        state.machSeen = machSeen;
        return state;
    };
    int checkpoints = 0;
    auto writeCheckpoint = [&](const CheckpointHeader& h) {
        writeCheckpointFile(checkpointPath, h, lattice.get(), *system);
        ++checkpoints;
    };

    if (!restart)
    {
        series.emplace(seriesPath.string());
        system->prepare();
        series->write(*system);
        state.seriesBytes = fs::file_size(seriesPath);
        if (vtkEvery > 0) writeFields(0);
    }
    // The last state that passed the checks, kept in memory at every output
    // and checkpoint (a copy of the particles and of the lattice's arrays,
    // no file): a failed run writes it as lastGoodState.csv and checkpoint.bin
    dem::DemSystem lastGood = *system;
    lbm::FluidLattice::Snapshot lastGoodLattice;
    CheckpointHeader lastGoodHeader = header(first - 1);
    auto remember = [&](long s) {
        lastGood = *system;
        if (fluid) lattice->save(lastGoodLattice);
        lastGoodHeader = header(s);
    };
    if (fluid) lattice->save(lastGoodLattice);

    const auto start = dem::ProgressClock::now();
    auto lastProgress = start;
    std::string failure;
    // Throughput of this invocation: the steps since the start or the restart
    auto rate = [&](double wall) {
        const double done =
            double((fluid ? std::int64_t(coupled->stepCount()) : std::int64_t(system->stepCount()))
                   - (first - 1));
        if (!(wall > 0.0)) return 0.0;
        return fluid ? double(cells)*done/wall/1e6
                     : double(system->particles().size())*done/wall;
    };
    auto progress = [&](double wall) {
        dem::printProgress(now(), run.endTime, wall, rate(wall),
                           fluid ? "MLUPS" : "particle-steps/s");
    };
    for (long s = first; s <= steps; ++s)
    {
        try
        {
            if (fluid) coupled->step();
            else system->step(dt);
        }
        catch (const std::exception& e)
        {
            // The DEM's SimulationError says what, where and when; anything
            // else (the immersed boundary refusing a sphere, say) gets the
            // step. A fluid gone non-finite shows first in the particles'
            // forces: name it as the cause.
            std::string what = e.what();
            if (!dynamic_cast<const dem::SimulationError*>(&e))
            {
                what += " (in step " + std::to_string(s) + ", from t = " + format(now()) + " s)";
            }
            double ignored = 0.0;
            const std::string fluidState =
                fluid ? checkFluid(*lattice, settings->units, scene->box.lo, 1e300, coupled->time(),
                                   s, &ignored)
                      : std::string();
            failure = fluidState.empty() ? what : fluidState + "; then: " + what;
            break;
        }
        const bool regular = s % outputEvery == 0;
        const bool out = regular || s == steps;
        const bool vtk = vtkEvery > 0 && (s % vtkEvery == 0 || s == steps);
        const bool checkpoint = (checkpointEvery > 0 && s % checkpointEvery == 0) || s == steps;
        const bool report = dem::secondsSince(lastProgress) >= run.progressInterval;
        // Not at the progress lines, which follow the wall clock: the checks,
        // and so the largest Mach number seen, must not differ between a run
        // and its restart
        if (fluid && (out || vtk || checkpoint || s % checkEvery == 0))
        {
            failure = checkFluid(*lattice, settings->units, scene->box.lo, settings->maxMach,
                                 coupled->time(), s, &machSeen);
            if (!failure.empty()) break;
        }
        if (out)
        {
            series->write(*system);
            if (regular) state.seriesBytes = fs::file_size(seriesPath);
        }
        if (vtk) writeFields(s);
        if (out || checkpoint) remember(s);
        if (checkpoint) writeCheckpoint(lastGoodHeader);
        if (report)
        {
            progress(dem::secondsSince(start));
            lastProgress = dem::ProgressClock::now();
        }
    }
    const double wall = dem::secondsSince(start);

    nlohmann::json summary;
    summary["scene"] = args->scene;
    summary["fluid"] = fluid;
    summary["particles"] = system->particles().size();
    summary["steps"] = fluid ? std::int64_t(coupled->stepCount()) : std::int64_t(system->stepCount());
    summary["demSteps"] = system->stepCount();
    summary["timeStep_s"] = dt;
    summary["simulatedTime_s"] = now();
    summary["wallTime_s"] = wall;
    if (fluid)
    {
        summary["cells"] = cells;
        summary["lattice"] = {settings->domain.nx, settings->domain.ny, settings->domain.nz};
        summary["demSubSteps"] = coupled->lastSubSteps();
        summary["tau"] = settings->units.tau;
        summary["MLUPS"] = rate(wall);
        summary["maxMachNumber"] = machSeen;
        // Fastest cell of the last state: the flow's maximum velocity
        summary["finalMaxSpeed_m_s"] = settings->units.velocityToSI(lattice->maxSpeed());
        summary["vtkFiles"] = vtkFiles;
    }
    else
    {
        summary["particleStepsPerSecond"] = rate(wall);
        summary["neighbourListBuilds"] = system->neighbours().builds();
        summary["kineticEnergy_J"] = system->kineticEnergy();
    }
    if (restart) summary["restartedFrom_s"] = restartedFrom;
    summary["checkpoint"] = checkpointPath.string();
    // On failure one more: the last good state's
    summary["checkpointsWritten"] = checkpoints + (failure.empty() ? 0 : 1);
    summary["completed"] = failure.empty();
    if (!failure.empty()) summary["failure"] = failure;

    if (!failure.empty())
    {
        // Back to the last good state (the failed one is of no further use),
        // and its checkpoint from there
        if (fluid)
        {
            lattice->restore(lastGoodLattice);
            coupled->restoreSteps(lastGoodHeader.step, lastGoodHeader.lastSubSteps);
        }
        *system = lastGood;
        writeCheckpoint(lastGoodHeader);
    }
    std::ofstream(output / "summary.json") << summary.dump(2) << '\n';

    if (!failure.empty())
    {
        dem::writeParticleState(lastGood, (output / "lastGoodState.csv").string());
        std::cerr << "lbmDem: the run failed: " << failure << "\n"
                  << "lbmDem: the last good state (t = " << lastGood.time() << " s) is in "
                  << (output / "lastGoodState.csv").string() << " and, to restart from, in "
                  << checkpointPath.string() << " (lbmDem " << args->scene << " -restart)\n";
        return 2;
    }
    progress(wall);
    std::printf("lbmDem: done; %s, %s\n", seriesPath.string().c_str(),
                (output / "summary.json").string().c_str());
    return 0;
}
