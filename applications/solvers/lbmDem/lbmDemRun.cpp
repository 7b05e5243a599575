#include "lbmDemRun.h"

#include "dem/progress.h"
#include "lbm/units.h"
#include "lbm/vtkWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace fines::lbmDem
{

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
        const double speed = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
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
    const lbm::CellCoordinates c = d.coordinates(at);
    std::ostringstream s;
    s << "cell (" << c.ix << ", " << c.iy << ", " << c.iz << ") at ("
      << origin[0] + (c.ix + 0.5) * units.dx << ", " << origin[1] + (c.iy + 0.5) * units.dx << ", "
      << origin[2] + (c.iz + 0.5) * units.dx << ") m";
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
        msg << "the lattice Mach number of the fastest cell, " << ma
            << " (u = " << units.velocityToSI(umax) << " m/s in "
            << whereInFluid(lattice, units, origin) << "), exceeds fluid.maxMach = " << maxMach
            << " at t = " << time << " s (step " << step
            << "): lower the driving force, or lower tau or the spacing";
        return msg.str();
    }
    return {};
}

long stepsIn(double interval, double dt)
{
    return std::max(1L, std::lround(interval / dt));
}

} // namespace

// ---- Read and check ----------------------------------------------------------

Run::Run(const Arguments& args) : args_(args), restart_(args.restart)
{
    readScene();
    const dem::RunControl& run = scene_->run;
    fluid_ = settings_.has_value();
    output_ = fs::path(args_.scene).parent_path() / run.outputDirectory;
    fs::create_directories(output_);
    seriesPath_ = output_ / "particles.csv";
    checkpointPath_ = output_ / "checkpoint.bin";
    if (fluid_)
    {
        buildFluid();
        checkSubStepCount();
    }
    countSteps();
    if (restart_) restartFromCheckpoint();
}

void Run::readScene()
{
    try
    {
        scene_ = dem::readScene(args_.scene);
        const SceneSection root(scene_->file, "", scene_->document);
        restart_ = restart_ || root.boolean("restart", false);
        if (const auto out = root.optionalSection("output"))
        {
            checkpointInterval_ =
                out->nonNegative("checkpointInterval", "checkpoint interval [s]", 0.0);
        }
        if (lbm::hasFluid(*scene_))
        {
            settings_ = lbm::readFluid(*scene_);
            dem::scaleInertia(*scene_, settings_->inertiaScale);
            // The step is the lattice's; eq (14) applies to the DEM sub-step
            // (checked below), not to the coupled step
            scene_->run.timeStep = 0.0;
        }
        system_ = dem::buildSystem(*scene_);
        if (settings_ && settings_->demSubSteps > 0) checkGivenSubSteps(root);
    }
    catch (const SceneError& e)
    {
        throw InputError(e.what());
    }
    catch (const std::invalid_argument& e)
    {
        throw InputError(args_.scene + ": fluid: " + e.what());
    }
}

void Run::checkGivenSubSteps(const SceneSection& root) const
{
    const double dt = settings_->units.dt;
    const double lambda = scene_->run.lambda;
    const double bound = system_->timeStepBound(lambda);
    const int n = settings_->demSubSteps;
    if (dt / n > bound && !scene_->run.allowStepAboveBound)
    {
        root.section("fluid").fail("demSubSteps",
                                   "the DEM sub-step dt/n = " + format(dt / n) + " s exceeds "
                                       + system_->stepBoundText(lambda)
                                       + "; raise demSubSteps, leave it out (then from that "
                                         "bound) or set time.allowStepAboveBound to true");
    }
}

void Run::buildFluid()
{
    const lbm::LatticeUnits& units = settings_->units;
    lattice_ = std::make_unique<lbm::FluidLattice>(settings_->domain, units.tau);
    lattice_->setCollision(settings_->fluidCollision, settings_->magic);
    const Eigen::Vector3d& d = settings_->driveValue;
    if (settings_->drive == FluidSettings::Drive::bodyForce)
    {
        const Eigen::Vector3d g = settings_->fluidAcceleration();
        lattice_->setAcceleration({units.accelerationToLattice(g[0]),
                                   units.accelerationToLattice(g[1]),
                                   units.accelerationToLattice(g[2])});
    }
    else if (settings_->drive == FluidSettings::Drive::pressureGradient)
    {
        lattice_->setForceDensity({units.pressureGradientToForceDensity(d[0]),
                                   units.pressureGradientToForceDensity(d[1]),
                                   units.pressureGradientToForceDensity(d[2])});
    }
    lattice_->initialiseUniform(1.0, {0.0, 0.0, 0.0});
    ib_ = std::make_unique<lbm::ImmersedBoundary>(*lattice_, units, settings_->collision,
                                                  scene_->box.lo);
    ib_->setWeighting(settings_->solidWeighting);
    lbm::CouplingOptions options;
    options.subSteps = settings_->demSubSteps;
    options.lambda = scene_->run.lambda;
    // -grad p standing behind the drive, N/m^3
    if (settings_->driveOnParticles) options.drivingForceDensity = settings_->drivingForceDensity();
    coupled_ = std::make_unique<lbm::CoupledSystem>(*lattice_, *ib_, *system_, units, options);
    subSteps_ = settings_->demSubSteps;
}

void Run::checkSubStepCount() const
{
    try
    {
        coupled_->subStepsFor();
    }
    catch (const std::range_error& e)
    {
        // The smaller of the two bounds of eq (14) sets the count, over the
        // coupled step of eq (19)
        const bool lubrication =
            system_->lubricationStepBound() < system_->contactStepBound(scene_->run.lambda);
        throw InputError(args_.scene + ": "
                         + (lubrication ? "forces.lubrication.viscosity, "
                                          "forces.lubrication.innerCutoff"
                                        : "material.normalStiffness, material.density, "
                                          "time.lambda")
                         + " against fluid.tau, fluid.spacing, fluid.viscosity: " + e.what());
    }
}

void Run::countSteps()
{
    const dem::RunControl& run = scene_->run;
    dt_ = fluid_ ? settings_->units.dt : run.timeStep;
    steps_ = stepsIn(run.endTime, dt_);
    outputEvery_ = stepsIn(run.outputInterval, dt_);
    vtkEvery_ = fluid_ && settings_->vtkInterval > 0.0 ? stepsIn(settings_->vtkInterval, dt_) : 0;
    checkpointEvery_ = checkpointInterval_ > 0.0 ? stepsIn(checkpointInterval_, dt_) : 0;
    checkEvery_ = std::min(outputEvery_, 100L);
    cells_ = fluid_ ? settings_->domain.cells() : 0;
    origin_ = {scene_->box.lo[0], scene_->box.lo[1], scene_->box.lo[2]};
    state_.dt = dt_;
    state_.hasFluid = fluid_;
    state_.cells = cells_;
    state_.particles = system_->particles().size();
}

void Run::restartFromCheckpoint()
{
    try
    {
        continueFrom(readCheckpoint(checkpointPath_, state_, lattice_.get(), *system_));
    }
    catch (const std::runtime_error& e)
    {
        // Continuing the particle series is part of reading the restart
        throw InputError(e.what());
    }
}

void Run::continueFrom(const CheckpointHeader& saved)
{
    if (saved.step >= steps_)
    {
        throw InputError(checkpointPath_.string() + ": the checkpoint is at t = "
                         + format(saved.time) + " s (step " + std::to_string(saved.step)
                         + "), at or after time.end = " + format(scene_->run.endTime) + " s (step "
                         + std::to_string(steps_) + "): nothing to continue; raise time.end");
    }
    cutSeries(seriesPath_, saved.seriesBytes);
    state_.seriesBytes = saved.seriesBytes;
    machSeen_ = saved.machSeen;
    vtkFiles_ = saved.vtkFiles;
    if (coupled_) coupled_->restoreSteps(saved.step, saved.lastSubSteps);
    first_ = long(saved.step) + 1;
    restartedFrom_ = saved.time;
    series_.emplace(seriesPath_.string(), saved.time);
}

// ---- The loop ----------------------------------------------------------------

int Run::execute()
{
    printStart();
    writeStart();
    const auto start = dem::ProgressClock::now();
    auto lastProgress = start;
    for (long s = first_; s <= steps_; ++s)
    {
        if (!advance(s)) break;
        if (dem::secondsSince(lastProgress) >= scene_->run.progressInterval)
        {
            progress(dem::secondsSince(start));
            lastProgress = dem::ProgressClock::now();
        }
    }
    return finish(dem::secondsSince(start));
}

void Run::printStart() const
{
    const dem::RunControl& run = scene_->run;
    const dem::DemSystem& system = *system_;
    if (fluid_)
    {
        const lbm::LatticeUnits& units = settings_->units;
        std::printf("lbmDem: %d x %d x %d cells, %s\n", settings_->domain.nx, settings_->domain.ny,
                    settings_->domain.nz, units.summary().c_str());
        for (const std::string& note : units.warnings()) std::printf("lbmDem: %s\n", note.c_str());
        if (settings_->inertiaScale != 1.0)
        {
            std::printf("lbmDem: inertia scale k = %g (fluid.inertiaScale): the fluid's and the "
                        "particles' densities times k, nu = %.4g m^2/s divided by k; the forces "
                        "keep their values\n",
                        settings_->inertiaScale, units.nu * settings_->inertiaScale);
        }
        std::printf("lbmDem: %zu particles, %ld steps of %.4g s, %d DEM sub-steps per step "
                    "(%s), output every %ld steps to %s\n",
                    system.particles().size(), steps_, dt_, coupled_->subStepsFor(),
                    subSteps_ > 0 ? "fluid.demSubSteps"
                    : system.lubricationStepBound() < system.contactStepBound(run.lambda)
                        ? "the lubrication bound"
                        : "eq (14)",
                    outputEvery_, output_.string().c_str());
    }
    else
    {
        const double bound = system.timeStepBound(run.lambda);
        std::printf("lbmDem: no fluid section: the DEM alone, %zu particles, %ld steps of "
                    "%.4g s (step bound: %s), output every %ld steps to %s\n",
                    system.particles().size(), steps_, dt_,
                    std::isfinite(bound) ? system.stepBoundText(run.lambda).c_str()
                                         : "none: no contact or lubrication law, or no free "
                                           "particle",
                    outputEvery_, output_.string().c_str());
    }
    if (restart_)
    {
        std::printf("lbmDem: restarting from %s at t = %.6g s (step %ld)\n",
                    checkpointPath_.string().c_str(), restartedFrom_, first_ - 1);
    }
    std::fflush(stdout);
}

void Run::writeStart()
{
    if (!restart_)
    {
        series_.emplace(seriesPath_.string());
        system_->prepare();
        series_->write(*system_);
        state_.seriesBytes = fs::file_size(seriesPath_);
        if (vtkEvery_ > 0) writeFields(0);
    }
    lastGood_ = *system_;
    lastGoodHeader_ = header(first_ - 1);
    if (fluid_) lattice_->save(lastGoodLattice_);
}

bool Run::advance(long s)
{
    try
    {
        if (fluid_) coupled_->step();
        else system_->step(dt_);
    }
    catch (const std::exception& e)
    {
        failure_ = stepFailure(e, s);
        return false;
    }
    const bool regular = s % outputEvery_ == 0;
    const bool out = regular || s == steps_;
    const bool vtk = vtkEvery_ > 0 && (s % vtkEvery_ == 0 || s == steps_);
    const bool checkpoint = (checkpointEvery_ > 0 && s % checkpointEvery_ == 0) || s == steps_;
    // Not at the progress lines, which follow the wall clock: the checks,
    // and so the largest Mach number seen, must not differ between a run
    // and its restart
    if (fluid_ && (out || vtk || checkpoint || s % checkEvery_ == 0))
    {
        failure_ = checkFluid(*lattice_, settings_->units, scene_->box.lo, settings_->maxMach,
                              coupled_->time(), s, &machSeen_);
        if (!failure_.empty()) return false;
    }
    if (out)
    {
        series_->write(*system_);
        if (regular) state_.seriesBytes = fs::file_size(seriesPath_);
    }
    if (vtk) writeFields(s);
    if (out || checkpoint) remember(s);
    if (checkpoint) writeCheckpoint(lastGoodHeader_);
    return true;
}

std::string Run::stepFailure(const std::exception& e, long s) const
{
    // The DEM's SimulationError says what, where and when; anything else
    // (the immersed boundary refusing a sphere, eq (14) asking for more
    // sub-steps than an int holds, say) gets the step. A fluid gone
    // non-finite shows first in the particles' forces: name it as the cause.
    std::string what = e.what();
    if (!dynamic_cast<const dem::SimulationError*>(&e))
    {
        what += " (in step " + std::to_string(s) + ", from t = " + format(now()) + " s)";
    }
    double ignored = 0.0;
    const std::string fluidState = fluid_ ? checkFluid(*lattice_, settings_->units, scene_->box.lo,
                                                       1e300, coupled_->time(), s, &ignored)
                                          : std::string();
    return fluidState.empty() ? what : fluidState + "; then: " + what;
}

void Run::writeFields(std::int64_t step)
{
    char name[64];
    std::snprintf(name, sizeof name, "fluid_%08lld.vti", static_cast<long long>(step));
    lbm::writeVti((output_ / name).string(), *lattice_, settings_->units, origin_);
    ++vtkFiles_;
}

void Run::writeCheckpoint(const CheckpointHeader& h)
{
    writeCheckpointFile(checkpointPath_, h, lattice_.get(), *system_);
    ++checkpoints_;
}

CheckpointHeader Run::header(long s) const
{
    CheckpointHeader h = state_;
    h.step = s;
    h.time = now();
    h.vtkFiles = vtkFiles_;
    h.lastSubSteps = fluid_ ? coupled_->lastSubSteps() : 0;
    h.machSeen = machSeen_;
    return h;
}

void Run::remember(long s)
{
    *lastGood_ = *system_;
    if (fluid_) lattice_->save(lastGoodLattice_);
    lastGoodHeader_ = header(s);
}

// ---- Outputs and summary -----------------------------------------------------

double Run::now() const
{
    return fluid_ ? coupled_->time() : system_->time();
}

double Run::rate(double wall) const
{
    const double done =
        double((fluid_ ? std::int64_t(coupled_->stepCount()) : std::int64_t(system_->stepCount()))
               - (first_ - 1));
    if (!(wall > 0.0)) return 0.0;
    return fluid_ ? double(cells_) * done / wall / 1e6
                  : double(system_->particles().size()) * done / wall;
}

void Run::progress(double wall) const
{
    dem::printProgress(now(), scene_->run.endTime, wall, rate(wall),
                       fluid_ ? "MLUPS" : "particle-steps/s");
}

nlohmann::json Run::summary(double wall) const
{
    const dem::DemSystem& system = *system_;
    nlohmann::json s;
    s["scene"] = args_.scene;
    s["fluid"] = fluid_;
    s["particles"] = system.particles().size();
    s["steps"] = fluid_ ? std::int64_t(coupled_->stepCount()) : std::int64_t(system.stepCount());
    s["demSteps"] = system.stepCount();
    s["timeStep_s"] = dt_;
    s["simulatedTime_s"] = now();
    s["wallTime_s"] = wall;
    if (fluid_)
    {
        s["cells"] = cells_;
        s["lattice"] = {settings_->domain.nx, settings_->domain.ny, settings_->domain.nz};
        s["demSubSteps"] = coupled_->lastSubSteps();
        s["tau"] = settings_->units.tau;
        s["inertiaScale"] = settings_->inertiaScale;
        s["MLUPS"] = rate(wall);
        s["maxMachNumber"] = machSeen_;
        // Fastest cell of the last state: the flow's maximum velocity
        s["finalMaxSpeed_m_s"] = settings_->units.velocityToSI(lattice_->maxSpeed());
        s["vtkFiles"] = vtkFiles_;
        s["cost_s"] = costBreakdown(wall);
    }
    else
    {
        s["particleStepsPerSecond"] = rate(wall);
        s["neighbourListBuilds"] = system.neighbours().builds();
        s["kineticEnergy_J"] = system.kineticEnergy();
    }
    if (restart_) s["restartedFrom_s"] = restartedFrom_;
    s["checkpoint"] = checkpointPath_.string();
    // On failure one more: the last good state's
    s["checkpointsWritten"] = checkpoints_ + (failure_.empty() ? 0 : 1);
    s["completed"] = failure_.empty();
    if (!failure_.empty()) s["failure"] = failure_;
    return s;
}

nlohmann::json Run::costBreakdown(double wall) const
{
    const lbm::CouplingCost& c = coupled_->cost();
    nlohmann::json cost;
    cost["immersedBoundaryUpdate"] = c.immersedBoundaryUpdate;
    cost["fluidSweep"] = c.fluidSweep;
    cost["forceReduction"] = c.forceReduction;
    cost["demSubSteps"] = c.demSubSteps;
    // The rest of the loop: the fluid's checks, the particle series, the
    // last good state kept, checkpoints and VTK files
    cost["outputAndChecks"] = std::max(0.0, wall - c.total());
    cost["total"] = wall;
    return cost;
}

void Run::printCost(const nlohmann::json& cost) const
{
    dem::CostParts parts;
    for (const char* part : {"fluidSweep", "immersedBoundaryUpdate", "forceReduction",
                             "demSubSteps", "outputAndChecks"})
        parts.emplace_back(part, cost[part].get<double>());
    dem::printCostBreakdown("lbmDem", cost["total"].get<double>(), parts);
}

int Run::finish(double wall)
{
    const nlohmann::json s = summary(wall);
    if (!failure_.empty())
    {
        // Back to the last good state (the failed one is of no further use),
        // and its checkpoint from there
        if (fluid_)
        {
            lattice_->restore(lastGoodLattice_);
            coupled_->restoreSteps(lastGoodHeader_.step, lastGoodHeader_.lastSubSteps);
        }
        *system_ = *lastGood_;
        writeCheckpoint(lastGoodHeader_);
    }
    std::ofstream(output_ / "summary.json") << s.dump(2) << '\n';

    if (!failure_.empty())
    {
        const fs::path lastGoodPath = output_ / "lastGoodState.csv";
        dem::writeParticleState(*lastGood_, lastGoodPath.string());
        std::cerr << "lbmDem: the run failed: " << failure_ << "\n"
                  << "lbmDem: the last good state (t = " << lastGood_->time() << " s) is in "
                  << lastGoodPath.string() << " and, to restart from, in "
                  << checkpointPath_.string() << " (lbmDem " << args_.scene << " -restart)\n";
        return 2;
    }
    progress(wall);
    if (fluid_) printCost(s["cost_s"]);
    std::printf("lbmDem: done; %s, %s\n", seriesPath_.string().c_str(),
                (output_ / "summary.json").string().c_str());
    return 0;
}

} // namespace fines::lbmDem
