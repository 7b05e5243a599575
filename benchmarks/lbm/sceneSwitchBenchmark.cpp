// sceneSwitchBenchmark: what modelling no more than a scene needs saves on a
// coupled lbmDem scene (not a test): the scene check's advice
// (applications/utilities/sceneCheck) applied, each force law switched off
// alone (what it costs, whatever the advice), and the immersed boundary's
// incremental update against the full one (ImmersedBoundary::setIncremental).
//
// Each configuration is the scene as lbmDem runs it (lbm::readFluid, the same
// lattice, drive, immersed boundary and DEM sub-steps from eq (14) and the
// lubrication bound), timed over a number of coupled steps after two warm-up
// steps, in CPU time of the process (run it with --threads 1 on a shared
// machine: the time it waits for a core does not count); every figure is the
// best of the rounds, each round timing every configuration once.
//
// Usage: sceneSwitchBenchmark scene.json [--steps N] [--rounds R] [--threads T]
//   benchmarks/lbm/runSceneSwitchBenchmark.sh makes the liberation scene from
//   tutorials/liberation/case (blockMesh, placeParticles, caseToScene) and
//   runs this on it.
#include "sceneCheck.h"

#include "dem/scene.h"
#include "lbm/coupledSystem.h"
#include "lbm/fluidLattice.h"
#include "lbm/fluidSettings.h"
#include "lbm/immersedBoundary.h"

#include <omp.h>

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

using namespace fines;

namespace
{

struct Config
{
    std::string name;
    bool incremental = true;
    bool dlvo = true, lubrication = true, gravity = true;
};

struct Timing
{
    double best = 1e300; // seconds per coupled step
    int subSteps = 0;
    double recomputedFraction = 0.0; // cells the last IB update worked out / marked
    double demStep = 1e300; // CPU seconds of one DEM step alone (the laws' cost)
};

//- CPU seconds of this process: on a shared machine the time it was not
//  running does not count (the figures are per thread with --threads 1)
double cpuNow()
{
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9*double(t.tv_nsec);
}

void timeOnce(const dem::Scene& original, const lbm::FluidSettings& fs, const Config& c,
              int steps, Timing& out)
{
    dem::Scene scene = original;
    if (!c.dlvo) scene.laws.dlvo.reset();
    if (!c.lubrication) scene.laws.lubrication.reset();
    if (!c.gravity) scene.laws.gravity.reset();
    scene.run.timeStep = 0.0;
    dem::DemSystem dem = dem::buildSystem(scene);
    const lbm::LatticeUnits& units = fs.units;
    lbm::FluidLattice lattice(fs.domain, units.tau);
    const Eigen::Vector3d& v = fs.driveValue;
    if (fs.drive == lbm::FluidSettings::Drive::bodyForce)
        lattice.setAcceleration({units.accelerationToLattice(v[0]), units.accelerationToLattice(v[1]),
                                 units.accelerationToLattice(v[2])});
    else if (fs.drive == lbm::FluidSettings::Drive::pressureGradient)
        lattice.setForceDensity({units.pressureGradientToForceDensity(v[0]),
                                 units.pressureGradientToForceDensity(v[1]),
                                 units.pressureGradientToForceDensity(v[2])});
    lattice.initialiseUniform(1.0, {0.0, 0.0, 0.0});
    lbm::ImmersedBoundary ib(lattice, units, fs.collision, scene.box.lo);
    ib.setIncremental(c.incremental);
    lbm::CouplingOptions options;
    options.subSteps = fs.demSubSteps;
    options.lambda = scene.run.lambda;
    if (fs.driveOnParticles) options.drivingForceDensity = fs.drivingForceDensity();
    lbm::CoupledSystem coupled(lattice, ib, dem, units, options);
    dem.prepare();
    coupled.run(2);
    const double t0 = cpuNow();
    coupled.run(steps);
    out.best = std::min(out.best, (cpuNow() - t0)/steps);
    out.subSteps = coupled.lastSubSteps();
    // The DEM alone, from the state the coupled run left, at its own
    // sub-step: what the laws cost per DEM step, apart from how many steps
    // they ask for
    const double demDt = units.dt/double(std::max(1, out.subSteps));
    const int demSteps = 20*steps;
    const double t1 = cpuNow();
    for (int k = 0; k < demSteps; ++k) dem.step(demDt);
    out.demStep = std::min(out.demStep, (cpuNow() - t1)/demSteps);
    out.recomputedFraction =
        ib.cellCount() > 0 ? double(ib.cellsRecomputed())/double(ib.cellCount()) : 0.0;
}

//- The immersed-boundary update alone, incremental and full, on the
//  particles' states of a coupled run: CPU seconds per update, best of rounds
void timeUpdates(const dem::Scene& original, const lbm::FluidSettings& fs, int steps, int rounds,
                 double& incremental, double& full, double& dirtyShare)
{
    dem::Scene scene = original;
    scene.run.timeStep = 0.0;
    dem::DemSystem dem = dem::buildSystem(scene);
    const lbm::LatticeUnits& units = fs.units;
    lbm::FluidLattice lattice(fs.domain, units.tau);
    const Eigen::Vector3d& v = fs.driveValue;
    if (fs.drive == lbm::FluidSettings::Drive::bodyForce)
        lattice.setAcceleration({units.accelerationToLattice(v[0]), units.accelerationToLattice(v[1]),
                                 units.accelerationToLattice(v[2])});
    lattice.initialiseUniform(1.0, {0.0, 0.0, 0.0});
    lbm::ImmersedBoundary ib(lattice, units, fs.collision, scene.box.lo);
    lbm::CouplingOptions options;
    options.subSteps = fs.demSubSteps;
    options.lambda = scene.run.lambda;
    if (fs.driveOnParticles) options.drivingForceDensity = fs.drivingForceDensity();
    lbm::CoupledSystem coupled(lattice, ib, dem, units, options);
    dem.prepare();
    std::vector<std::vector<lbm::ImmersedSphere>> states;
    for (int k = 0; k < steps; ++k)
    {
        coupled.step();
        const dem::Particles& P = dem.particles();
        std::vector<lbm::ImmersedSphere> spheres(P.size());
        for (std::size_t p = 0; p < P.size(); ++p)
            spheres[p] = {P.position[p], P.velocity[p], P.angularVelocity[p], P.radius[p]};
        states.push_back(spheres);
    }
    incremental = full = 1e300;
    std::size_t dirty = 0, marked = 0;
    for (int r = 0; r < rounds; ++r)
        for (const bool inc : {true, false})
        {
            lbm::FluidLattice l(fs.domain, units.tau);
            lbm::ImmersedBoundary b(l, units, fs.collision, scene.box.lo);
            b.setIncremental(inc);
            b.update(states.front());
            const double t0 = cpuNow();
            for (std::size_t k = 1; k < states.size(); ++k)
            {
                b.update(states[k]);
                if (inc && r == 0)
                {
                    dirty += b.cellsRecomputed();
                    marked += b.cellCount();
                }
            }
            const double t = (cpuNow() - t0)/double(states.size() - 1);
            (inc ? incremental : full) = std::min(inc ? incremental : full, t);
        }
    dirtyShare = marked > 0 ? double(dirty)/double(marked) : 0.0;
}

} // namespace

int main(int argc, char* argv[])
{
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-help"))
    {
        std::printf("Usage: sceneSwitchBenchmark scene.json [--steps N] [--rounds R] "
                    "[--threads T]\n");
        return argc < 2 ? 1 : 0;
    }
    int steps = 200, rounds = 3, threads = 0;
    for (int a = 2; a + 1 < argc; a += 2)
    {
        if (!std::strcmp(argv[a], "--steps")) steps = std::max(1, std::atoi(argv[a + 1]));
        else if (!std::strcmp(argv[a], "--rounds")) rounds = std::max(1, std::atoi(argv[a + 1]));
        else if (!std::strcmp(argv[a], "--threads")) threads = std::max(1, std::atoi(argv[a + 1]));
    }
    if (threads > 0) omp_set_num_threads(threads);

    dem::Scene scene;
    lbm::FluidSettings fs;
    sceneCheck::Report report;
    try
    {
        scene = dem::readScene(argv[1]);
        fs = lbm::readFluid(scene);
        report = sceneCheck::checkScene(scene);
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "sceneSwitchBenchmark: %s\n", e.what());
        return 1;
    }

    // What the scene check says can go
    Config advised{"scene check's advice", true, true, true, true};
    std::string switched;
    for (const sceneCheck::Verdict& v : report.verdicts)
    {
        if (v.advice != "can be switched off") continue;
        if (v.physics == "DLVO") advised.dlvo = false;
        else if (v.physics == "lubrication") advised.lubrication = false;
        else if (v.physics == "gravity") advised.gravity = false;
        else continue;
        switched += (switched.empty() ? "" : ", ") + v.physics;
    }
    std::printf("Scene %s: %d x %d x %d cells, %zu particles (%zu free), tau %.3g, %d thread(s), "
                "%d steps x %d rounds\n",
                argv[1], fs.domain.nx, fs.domain.ny, fs.domain.nz, scene.particles.size(),
                report.numbers.freeParticles, fs.units.tau, omp_get_max_threads(), steps, rounds);
    std::printf("Scene check: switch off %s\n", switched.empty() ? "nothing" : switched.c_str());
    for (const sceneCheck::Verdict& v : report.verdicts)
        std::printf("  %-16s %-22s %s\n", v.physics.c_str(), v.advice.c_str(), v.reason.c_str());

    std::vector<Config> configs;
    configs.push_back({"full physics, full IB update (before)", false});
    configs.push_back({"full physics, incremental IB", true});
    configs.push_back(advised);
    if (scene.laws.lubrication) configs.push_back({"lubrication off", true, true, false, true});
    if (scene.laws.dlvo) configs.push_back({"DLVO off", true, false, true, true});
    if (scene.laws.gravity) configs.push_back({"gravity off", true, true, true, false});
    if (scene.laws.lubrication && scene.laws.dlvo)
        configs.push_back({"DLVO and lubrication off", true, false, false, true});
    std::vector<Timing> timing(configs.size());
    try
    {
        for (int r = 0; r < rounds; ++r)
            for (std::size_t k = 0; k < configs.size(); ++k)
                timeOnce(scene, fs, configs[k], steps, timing[k]);
    }
    catch (const std::runtime_error& e)
    {
        std::fprintf(stderr, "sceneSwitchBenchmark: the run failed: %s\n", e.what());
        return 2;
    }

    const double cells = double(fs.domain.cells());
    const double base = timing[0].best;
    std::printf("\n  %-40s %9s %12s %8s %10s %14s %14s\n", "configuration", "DEM subs",
                "ms per step", "MLUPS", "vs before", "IB cells redone", "us/DEM step");
    for (std::size_t k = 0; k < configs.size(); ++k)
    {
        const Timing& t = timing[k];
        std::printf("  %-40s %9d %12.3f %8.2f %9.2fx %13.0f%% %14.2f\n", configs[k].name.c_str(),
                    t.subSteps, 1e3*t.best, cells/t.best/1e6, base/t.best,
                    100.0*t.recomputedFraction, 1e6*t.demStep);
    }
    std::printf("  (CPU time per coupled step; vs before: the speed-up over full physics with "
                "the full IB update; IB cells redone: share of the marked cells the last update "
                "worked out; us/DEM step: one DEM step alone at its sub-step, the laws' own "
                "cost)\n");

    double inc = 0.0, full = 0.0, dirty = 0.0;
    timeUpdates(scene, fs, std::max(steps, 20), std::max(rounds, 3), inc, full, dirty);
    std::printf("\nImmersed-boundary update alone, on the particles of %d coupled steps: "
                "incremental %.3f ms, full %.3f ms per update (full / incremental %.2f); "
                "the incremental updates redid %.0f%% of the marked cells\n",
                std::max(steps, 20), 1e3*inc, 1e3*full, full/inc, 100.0*dirty);
    return 0;
}
