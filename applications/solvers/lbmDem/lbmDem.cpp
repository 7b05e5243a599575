// lbmDem: run a coupled LBM-DEM scene: the DEM scene of src/dem/sceneFormat.md
// with its "fluid" section, a D3Q15 lattice over the whole box, coupled by the
// Noble-Torczynski immersed boundary (lbmReference, CoupledSystem).
//
// Writes, in the scene's output folder: particles.csv (the project's particle
// time series, fh = the fluid's force) at output.interval, fluid_<step>.vti at
// fluid.vtkInterval, summary.json at the end, and, if the run fails (a
// non-finite fluid or particle state, a lattice Mach number above
// fluid.maxMach, a particle through a wall), lastGoodState.csv with the last
// particle state that passed the checks.
// Exit status: 0 done, 1 bad input, 2 the run failed.
#include "dem/particleTimeSeries.h"
#include "dem/progress.h"
#include "dem/scene.h"
#include "lbm/coupledSystem.h"
#include "lbm/fluidLattice.h"
#include "lbm/immersedBoundary.h"
#include "lbm/units.h"
#include "lbm/vtkWriter.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

namespace fs = std::filesystem;
using namespace fines;
using dem::SceneError;
using dem::SceneSection;

namespace
{

//- What the "fluid" section asks for
struct FluidSettings
{
    lbm::LatticeUnits units;
    lbm::Domain domain;
    enum class Drive
    {
        none,
        bodyForce,
        pressureGradient
    } drive = Drive::none;
    //- bodyForce [m/s^2] or pressureGradient [Pa/m]
    Eigen::Vector3d driveValue = Eigen::Vector3d::Zero();
    lbm::SolidCollision collision = lbm::SolidCollision::bounceBackNonEquilibrium;
    double maxMach = 0.1;
    //- [s]; 0: no field output
    double vtkInterval = 0.0;
    //- 0: from eq (14)
    int demSubSteps = 0;
    //- The driving pressure gradient acts on the particles' volume too
    bool driveOnParticles = true;
};

std::string format(double x)
{
    std::ostringstream s;
    s << x;
    return s.str();
}

//- Reads and checks the fluid section; the scene's time step must be absent
//  or equal the lattice's
FluidSettings readFluid(const dem::Scene& scene)
{
    const SceneSection root(scene.file, "", scene.document);
    if (!root.has("fluid"))
    {
        root.fail("fluid", "lbmDem needs a fluid section (src/dem/sceneFormat.md); "
                           "demRun runs a scene without fluid");
    }
    const SceneSection f = root.section("fluid");
    f.allowOnly({"density", "viscosity", "spacing", "tau", "bodyForce", "pressureGradient",
                 "solidCollision", "maxMach", "vtkInterval", "demSubSteps",
                 "driveOnParticles"});
    FluidSettings s;
    const double rho = f.positive("density", "fluid density [kg/m^3]");
    const double nu = f.positive("viscosity", "kinematic viscosity nu [m^2/s]");
    const double dx = f.positive("spacing", "lattice spacing dx [m]");
    const double tau = f.number("tau", "BGK relaxation time tau [-]");
    if (!(tau > 0.5) || !std::isfinite(tau))
    {
        f.fail("tau", "must be above 1/2, got " + format(tau)
                          + ": eq (19), nu = (tau - 1/2) dx^2/(3 dt), needs it for a positive "
                            "viscosity");
    }
    s.units = lbm::LatticeUnits::fromRelaxationTime(dx, nu, tau, rho);

    // The lattice covers the box
    const Eigen::Vector3d length = scene.box.length();
    int* cells[3] = {&s.domain.nx, &s.domain.ny, &s.domain.nz};
    for (int a = 0; a < 3; ++a)
    {
        const double n = length[a]/dx;
        const double whole = std::round(n);
        if (!(whole >= 1.0) || std::abs(n - whole) > 1e-6*whole || whole > 2e9)
        {
            std::ostringstream msg;
            msg << scene.file << ": box, fluid.spacing: the box length along " << "xyz"[a]
                << " (" << length[a] << " m) is not a whole multiple of the lattice spacing "
                << dx << " m (" << n << " cells)";
            throw SceneError(msg.str());
        }
        *cells[a] = int(whole);
        s.domain.boundary[a] =
            scene.box.periodic(a) ? lbm::Boundary::periodic : lbm::Boundary::wall;
    }

    if (f.has("bodyForce") && f.has("pressureGradient"))
    {
        f.fail("pressureGradient", "give bodyForce or pressureGradient, not both");
    }
    if (f.has("bodyForce"))
    {
        s.drive = FluidSettings::Drive::bodyForce;
        s.driveValue = f.vector("bodyForce", "body-force acceleration [m/s^2]");
    }
    else if (f.has("pressureGradient"))
    {
        s.drive = FluidSettings::Drive::pressureGradient;
        s.driveValue = f.vector("pressureGradient", "pressure gradient [Pa/m]");
    }
    if (f.has("solidCollision")
        && f.word("solidCollision", {"bounceBackNonEquilibrium", "superposition"})
               == "superposition")
    {
        s.collision = lbm::SolidCollision::superposition;
    }
    s.maxMach = f.positive("maxMach", "largest lattice Mach number u/c_s [-]", 0.1);
    s.driveOnParticles = f.boolean("driveOnParticles", true);
    if (f.has("vtkInterval")) s.vtkInterval = f.positive("vtkInterval", "VTK interval [s]");
    if (f.has("demSubSteps"))
    {
        const long n = f.integer("demSubSteps", "DEM sub-steps per fluid step");
        if (n < 1 || n > 1000000000L) f.fail("demSubSteps", "expected a whole number >= 1");
        s.demSubSteps = int(n);
    }

    // Start-up Mach estimate: plane Poiseuille flow between the closest pair
    // of walls, u_max = g H^2 / (8 nu), g the driving acceleration along the
    // periodic axes (an upper bound for a duct and for a channel with spheres)
    if (s.drive != FluidSettings::Drive::none)
    {
        const Eigen::Vector3d g = s.drive == FluidSettings::Drive::bodyForce
            ? s.driveValue : Eigen::Vector3d(-s.driveValue/rho);
        double gAlong = 0.0, H = 0.0;
        bool wall = false, periodic = false;
        for (int a = 0; a < 3; ++a)
        {
            if (scene.box.periodic(a))
            {
                periodic = true;
                gAlong += g[a]*g[a];
            }
            else
            {
                H = wall ? std::min(H, length[a]) : length[a];
                wall = true;
            }
        }
        gAlong = std::sqrt(gAlong);
        if (wall && periodic && gAlong > 0.0)
        {
            const double u = gAlong*H*H/(8.0*nu);
            const double ma = s.units.machNumber(u);
            if (ma > s.maxMach)
            {
                const char* key = s.drive == FluidSettings::Drive::bodyForce
                    ? "bodyForce" : "pressureGradient";
                f.fail(key, "the Poiseuille estimate of the peak velocity between the walls, "
                            "g H^2/(8 nu) = " + format(u) + " m/s (g = " + format(gAlong)
                                + " m/s^2, H = " + format(H) + " m), has the lattice Mach "
                                  "number " + format(ma) + ", above fluid.maxMach = "
                                + format(s.maxMach)
                                + ": lower the force, or lower tau or the spacing");
            }
        }
    }

    if (scene.run.timeStep > 0.0
        && std::abs(scene.run.timeStep - s.units.dt) > 1e-9*s.units.dt)
    {
        root.section("time").fail(
            "step", "the coupled step is the lattice's, dt = (tau - 1/2) dx^2/(3 nu) = "
                        + format(s.units.dt) + " s by eq (19); leave time.step out or give "
                          "that value (the DEM sub-steps come from eq (14) or "
                          "fluid.demSubSteps), got " + format(scene.run.timeStep) + " s");
    }
    return s;
}

//- Empty when the fluid is healthy; otherwise what failed
std::string checkFluid(const lbm::FluidLattice& lattice, const lbm::LatticeUnits& units,
                       double maxMach, double time, std::int64_t step, double* machSeen)
{
    const double mass = lattice.totalMass();
    const double umax = lattice.maxSpeed();
    std::ostringstream msg;
    if (!std::isfinite(mass) || !std::isfinite(umax))
    {
        msg << "the fluid state is not finite (total mass " << mass << ", max speed " << umax
            << " dx/dt) at t = " << time << " s (step " << step << ")";
        return msg.str();
    }
    const double ma = units.machNumber(units.velocityToSI(umax));
    *machSeen = std::max(*machSeen, ma);
    if (ma > maxMach)
    {
        msg << "the lattice Mach number of the fastest cell, " << ma << " (u = "
            << units.velocityToSI(umax) << " m/s), exceeds fluid.maxMach = " << maxMach
            << " at t = " << time << " s (step " << step
            << "): lower the driving force, or lower tau or the spacing";
        return msg.str();
    }
    return {};
}

} // namespace

int main(int argc, char* argv[])
{
    if (argc != 2 || std::string(argv[1]) == "-help" || std::string(argv[1]) == "--help")
    {
        std::cout << "Usage: lbmDem <scene.json>\n"
                     "Runs a coupled lattice Boltzmann - DEM scene; the scene format, every\n"
                     "key with its unit, the fluid section included, is documented in\n"
                     "src/dem/sceneFormat.md.\n";
        return argc == 2 ? 0 : 1;
    }

    std::optional<dem::Scene> scene;
    std::optional<FluidSettings> settings;
    std::optional<dem::DemSystem> system;
    int subSteps = 0;
    try
    {
        scene = dem::readScene(argv[1]);
        settings = readFluid(*scene);
        // The step is the lattice's; eq (14) applies to the DEM sub-step
        // (checked below), not to the coupled step
        scene->run.timeStep = 0.0;
        system = dem::buildSystem(*scene);
        const double dt = settings->units.dt;
        const double bound = system->timeStepBound(scene->run.lambda);
        if (settings->demSubSteps > 0)
        {
            subSteps = settings->demSubSteps;
            if (dt/subSteps > bound && !scene->run.allowStepAboveBound)
            {
                SceneSection(scene->file, "", scene->document)
                    .section("fluid")
                    .fail("demSubSteps",
                          "the DEM sub-step dt/n = " + format(dt/subSteps) + " s exceeds "
                              + system->stepBoundText(scene->run.lambda)
                              + "; raise demSubSteps, leave it out (then from that bound) or "
                                "set time.allowStepAboveBound to true");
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
        std::cerr << "lbmDem: " << argv[1] << ": fluid: " << e.what() << '\n';
        return 1;
    }

    const dem::RunControl& run = scene->run;
    const lbm::LatticeUnits& units = settings->units;
    const fs::path output = fs::path(argv[1]).parent_path() / run.outputDirectory;
    fs::create_directories(output);

    lbm::FluidLattice lattice(settings->domain, units.tau);
    const Eigen::Vector3d& d = settings->driveValue;
    if (settings->drive == FluidSettings::Drive::bodyForce)
    {
        lattice.setAcceleration({units.accelerationToLattice(d[0]),
                                 units.accelerationToLattice(d[1]),
                                 units.accelerationToLattice(d[2])});
    }
    else if (settings->drive == FluidSettings::Drive::pressureGradient)
    {
        lattice.setForceDensity({units.pressureGradientToForceDensity(d[0]),
                                 units.pressureGradientToForceDensity(d[1]),
                                 units.pressureGradientToForceDensity(d[2])});
    }
    lattice.initialiseUniform(1.0, {0.0, 0.0, 0.0});
    lbm::ImmersedBoundary ib(lattice, units, settings->collision, scene->box.lo);
    lbm::CouplingOptions options;
    options.subSteps = subSteps;
    options.lambda = run.lambda;
    if (settings->driveOnParticles)
    {
        // -grad p standing behind the drive, N/m^3
        options.drivingForceDensity = settings->drive == FluidSettings::Drive::bodyForce
            ? Eigen::Vector3d(units.rho*d)
            : Eigen::Vector3d(-d);
    }
    lbm::CoupledSystem coupled(lattice, ib, *system, units, options);

    const double dt = units.dt;
    const long steps = std::max(1L, std::lround(run.endTime/dt));
    const long outputEvery = std::max(1L, std::lround(run.outputInterval/dt));
    const long vtkEvery =
        settings->vtkInterval > 0.0 ? std::max(1L, std::lround(settings->vtkInterval/dt)) : 0;
    const long checkEvery = std::min(outputEvery, 100L);
    const std::int64_t cells = settings->domain.cells();
    const std::array<double, 3> origin{scene->box.lo[0], scene->box.lo[1], scene->box.lo[2]};

    std::printf("lbmDem: %d x %d x %d cells, %s\n", settings->domain.nx, settings->domain.ny,
                settings->domain.nz, units.summary().c_str());
    for (const std::string& note : units.warnings()) std::printf("lbmDem: %s\n", note.c_str());
    std::printf("lbmDem: %zu particles, %ld steps of %.4g s, %d DEM sub-steps per step "
                "(%s), output every %ld steps to %s\n",
                system->particles().size(), steps, dt, coupled.subStepsFor(),
                subSteps > 0 ? "fluid.demSubSteps"
                : system->lubricationStepBound() < system->contactStepBound(run.lambda)
                    ? "the lubrication bound" : "eq (14)",
                outputEvery,
                output.string().c_str());
    std::fflush(stdout);

    int vtkFiles = 0;
    auto writeFields = [&](std::int64_t step) {
        char name[64];
        std::snprintf(name, sizeof name, "fluid_%08lld.vti", static_cast<long long>(step));
        lbm::writeVti((output / name).string(), lattice, units, origin);
        ++vtkFiles;
    };

    dem::ParticleTimeSeriesWriter series((output / "particles.csv").string());
    system->prepare();
    series.write(*system);
    if (vtkEvery > 0) writeFields(0);
    dem::DemSystem lastGood = *system;

    double machSeen = 0.0;
    const auto start = dem::ProgressClock::now();
    auto lastProgress = start;
    std::string failure;
    auto progress = [&](double wall) {
        dem::printProgress(coupled.time(), run.endTime, wall,
                           wall > 0.0 ? double(cells)*double(coupled.stepCount())/wall/1e6 : 0.0,
                           "MLUPS");
    };
    for (long s = 1; s <= steps; ++s)
    {
        try
        {
            coupled.step();
        }
        catch (const std::runtime_error& e)
        {
            failure = e.what();
            break;
        }
        const bool out = s % outputEvery == 0 || s == steps;
        const bool vtk = vtkEvery > 0 && (s % vtkEvery == 0 || s == steps);
        const bool report = dem::secondsSince(lastProgress) >= run.progressInterval;
        if (out || vtk || report || s % checkEvery == 0)
        {
            failure = checkFluid(lattice, units, settings->maxMach, coupled.time(), s,
                                 &machSeen);
            if (!failure.empty()) break;
        }
        if (out)
        {
            series.write(*system);
            lastGood = *system;
        }
        if (vtk) writeFields(s);
        if (report)
        {
            progress(dem::secondsSince(start));
            lastProgress = dem::ProgressClock::now();
        }
    }
    const double wall = dem::secondsSince(start);

    nlohmann::json summary;
    summary["scene"] = argv[1];
    summary["cells"] = cells;
    summary["lattice"] = {settings->domain.nx, settings->domain.ny, settings->domain.nz};
    summary["particles"] = system->particles().size();
    summary["steps"] = coupled.stepCount();
    summary["demSteps"] = system->stepCount();
    summary["timeStep_s"] = dt;
    summary["demSubSteps"] = coupled.lastSubSteps();
    summary["tau"] = units.tau;
    summary["simulatedTime_s"] = coupled.time();
    summary["wallTime_s"] = wall;
    summary["MLUPS"] = wall > 0.0 ? double(cells)*double(coupled.stepCount())/wall/1e6 : 0.0;
    summary["maxMachNumber"] = machSeen;
    // Fastest cell of the last state: the flow's maximum velocity
    summary["finalMaxSpeed_m_s"] = units.velocityToSI(lattice.maxSpeed());
    summary["vtkFiles"] = vtkFiles;
    summary["completed"] = failure.empty();
    if (!failure.empty()) summary["failure"] = failure;
    std::ofstream(output / "summary.json") << summary.dump(2) << '\n';

    if (!failure.empty())
    {
        dem::writeParticleState(lastGood, (output / "lastGoodState.csv").string());
        std::cerr << "lbmDem: the run failed: " << failure << "\n"
                  << "lbmDem: the last good state (t = " << lastGood.time()
                  << " s) is in " << (output / "lastGoodState.csv").string() << '\n';
        return 2;
    }
    progress(wall);
    std::printf("lbmDem: done; %s, %s\n", (output / "particles.csv").string().c_str(),
                (output / "summary.json").string().c_str());
    return 0;
}
