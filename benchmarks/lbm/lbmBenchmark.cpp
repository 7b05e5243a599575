// lbmBenchmark: how close the fluid sweep comes to the memory bandwidth, and
// how it compares with Palabos 1.5, measured in one run (not a test):
//   1. memory bandwidth on 1 and 2 threads, arrays of 256 MiB, 16 bytes per
//      element: STREAM's copy a[i] = b[i], and the in-place update
//      a[i] = s a[i]. With ordinary stores the copy moves 24 bytes per element
//      (the store first reads the line it allocates) but counts 16; the AA
//      pattern writes only lines it has just read, as the update does, so the
//      update is the tighter roofline for this kernel;
//   2. MLUPS (million lattice-cell updates per second) of the sweep on
//      periodic 64^3 and 128^3 boxes, 1 and 2 threads; and at 128^3 the
//      two-array pull scheme, the sweep with a body force, and the TRT
//      sweep without and with the force, with its ratio to BGK's;
//   3. the roofline: a cell update moves 240 bytes (15 doubles in, 15 out),
//      so bandwidth/240 B is the most MLUPS memory allows; and the fraction
//      of it reached;
//   4. Palabos (D3Q15Descriptor, BGKdynamics, periodic box) on 1 process and
//      on 2 (this program spawns a copy of itself through MPI), and the ratio;
//   5. the coupled dislodgement scene of tutorials/dislodgement (walls across
//      y, body force, six fixed bed particles and one free one, the immersed
//      boundary and the DEM): MLUPS of the coupled step at 8 and 16 cells per
//      diameter, beside the bare fluid sweep of the same lattice.
// The machine's cores and memory may be shared: every figure is the best of
// several rounds, and each round measures every case once, so that a burst of
// other work does not fall on one case only.
//
// Usage: lbmBenchmark [--quick] [--coupled]
//                                  (--quick: two short rounds, a smoke run;
//                                  --coupled: the coupled scene (5.) only)
//        mpirun -np N lbmBenchmark --palabos-only [--quick]
//                                  (Palabos alone on the N processes of mpirun,
//                                  where MPI cannot spawn processes itself)
#include "cli/guardedMain.h"
#include "lbm/coupledSystem.h"
#include "lbm/fluidLattice.h"
#include "lbm/immersedBoundary.h"
#include "lbm/units.h"

#include "dem/demSystem.h"

#ifdef FINES_HAVE_PALABOS
#include "palabosBox.h"
#endif

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <sys/mman.h>

using namespace fines::lbm;

namespace
{

const double bytesPerCellUpdate = 240.0; // 15 doubles read, 15 written
const double tau = 0.8;

double seconds(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double mlupsOfBandwidth(double gbs)
{
    return gbs*1e9/bytesPerCellUpdate/1e6;
}

// CPU time of the whole machine and of this process, from /proc: the share
// other processes took while we measured (a busy machine gives low figures)
class CpuShare
{
public:
    CpuShare() : machine0_(machineBusy()), self0_(selfBusy()), wall0_(now()) {}

    //- Cores' worth of CPU used by other processes so far
    double others() const
    {
        const double wall = seconds(wall0_);
        return wall > 0 ? std::max(0.0, (machineBusy() - machine0_) - (selfBusy() - self0_))/wall
                        : 0.0;
    }

private:
    static std::chrono::steady_clock::time_point now() { return std::chrono::steady_clock::now(); }
    static double machineBusy()
    {
        std::ifstream in("/proc/stat");
        std::string cpu;
        double user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0,
               steal = 0;
        in >> cpu >> user >> nice >> system >> idle >> iowait >> irq >> softirq >> steal;
        return (user + nice + system + irq + softirq + steal)/100.0; // USER_HZ = 100
    }
    static double selfBusy()
    {
        std::ifstream in("/proc/self/stat");
        std::string field;
        double utime = 0, stime = 0;
        for (int i = 1; i <= 15 && in >> field; ++i)
        {
            if (i == 14) utime = std::atof(field.c_str());
            if (i == 15) stime = std::atof(field.c_str());
        }
        return (utime + stime)/100.0;
    }

    double machine0_, self0_;
    std::chrono::steady_clock::time_point wall0_;
};

// Two 256 MiB arrays for the bandwidth probes
class BandwidthProbe
{
public:
    BandwidthProbe() : n_(std::size_t(32) << 20)
    {
        a_ = allocate(n_);
        b_ = allocate(n_);
#pragma omp parallel for schedule(static) num_threads(2)
        for (std::size_t i = 0; i < n_; ++i)
        {
            a_[i] = 0.0;
            b_[i] = double(i);
        }
    }
    ~BandwidthProbe()
    {
        std::free(a_);
        std::free(b_);
    }
    BandwidthProbe(const BandwidthProbe&) = delete;
    BandwidthProbe& operator=(const BandwidthProbe&) = delete;

    //- STREAM copy a[i] = b[i] [GB/s], 16 bytes per element
    double copy(int threads)
    {
        double* __restrict a = a_;
        const double* __restrict b = b_;
        const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static) num_threads(threads)
        for (std::size_t i = 0; i < n_; ++i) a[i] = b[i];
        const double t = seconds(t0);
        if (a_[n_/2] != double(n_/2)) std::printf("copy check failed\n");
        return 16.0*double(n_)/t/1e9;
    }

    //- In-place update a[i] = s a[i] [GB/s], 16 bytes per element
    double update(int threads)
    {
        double* __restrict a = a_;
        const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static) num_threads(threads)
        for (std::size_t i = 0; i < n_; ++i) a[i] = 1.0000001*a[i];
        return 16.0*double(n_)/seconds(t0)/1e9;
    }

private:
    // As the lattice allocates its populations: aligned to a huge page, and
    // transparent huge pages requested
    static double* allocate(std::size_t n)
    {
        void* p = nullptr;
        if (posix_memalign(&p, std::size_t(2) << 20, n*sizeof(double)) != 0) std::abort();
        madvise(p, n*sizeof(double), MADV_HUGEPAGE);
        return static_cast<double*>(p);
    }

    std::size_t n_;
    double* a_ = nullptr;
    double* b_ = nullptr;
};

// One measured configuration of our sweep
struct Case
{
    std::string name;
    int n;
    Scheme scheme;
    bool force;
    int steps; // even: both AA parities in every measurement
    std::unique_ptr<FluidLattice> fluid;
    double best[2] = {0.0, 0.0}; // MLUPS on 1 and 2 threads
    CollisionKind collision = CollisionKind::bgk;

    void setUp()
    {
        Domain d;
        d.nx = d.ny = d.nz = n;
        fluid = std::make_unique<FluidLattice>(d, tau, scheme);
        fluid->setCollision(collision);
        if (force) fluid->setForceDensity({1e-6, 0.0, 0.0});
        const double k = 2.0*3.14159265358979323846/n;
        fluid->initialise([&](int ix, int iy, int iz) {
            return CellState{1.0,
                             {0.01*std::sin(k*iy), 0.01*std::sin(k*iz), 0.01*std::sin(k*ix)}};
        });
        fluid->run(2); // first touch and warm-up outside the timing
    }

    void measure(int threads)
    {
        omp_set_num_threads(threads);
        const auto t0 = std::chrono::steady_clock::now();
        fluid->run(steps);
        const double mlups = double(fluid->domain().cells())*steps/seconds(t0)/1e6;
        best[threads - 1] = std::max(best[threads - 1], mlups);
    }

    bool massConserved() const
    {
        return std::abs(fluid->totalMass()/double(fluid->domain().cells()) - 1.0) < 1e-12;
    }
};

// The dislodgement scene (tutorials/dislodgement/makeScenes.py): 30 x 10 x
// 7 um, walls across y, six fixed 2 um particles 5 um apart on the lower wall
// and one free on top, tau = 0.6, dP = 1 Pa. MLUPS of the coupled step and of
// the bare fluid sweep on the same lattice (walls, body force).
struct CoupledSceneResult
{
    Domain domain;
    std::int64_t markedCells = 0;
    double coupled = 0.0;
    //- The same with a full immersed-boundary update every step (the update
    //  before it became incremental), timed in the same rounds
    double coupledFullUpdate = 0.0;
    //- The same with the marked cells one by one (ImmersedBoundary::
    //  setBatchedCells(false), as before the batches), timed in the same rounds
    double coupledCellByCell = 0.0;
    double fluidOnly = 0.0;
    //- Where the incremental coupled step's time went, over all its steps
    CouplingCost cost;
    std::int64_t costSteps = 0;
};

CoupledSceneResult coupledScene(int cellsPerDiameter, int steps, int rounds)
{
    const double r = 2e-6, dx = 2.0*r/cellsPerDiameter;
    const LatticeUnits units = LatticeUnits::fromRelaxationTime(dx, 1e-6, 0.6, 1000.0);
    Domain d;
    d.nx = int(std::lround(30e-6/dx));
    d.ny = int(std::lround(10e-6/dx));
    d.nz = int(std::lround(7e-6/dx));
    d.boundary[1] = Boundary::wall;
    const double g = 1.0/(1000.0*30e-6);

    fines::dem::Box box;
    box.lo = Eigen::Vector3d::Zero();
    box.hi = Eigen::Vector3d(30e-6, 10e-6, 7e-6);
    box.boundary[1] = fines::dem::Boundary::wall;
    fines::dem::ForceLaws laws;
    fines::dem::ContactLaw contact;
    contact.normalStiffness = 0.5;
    contact.tangentialStiffness = 0.5*2.0/7.0;
    laws.contact = contact;
    fines::dem::DemSystem dem(box, laws, false, 0.5e-6);
    for (int i = 0; i < 6; ++i)
    {
        fines::dem::ParticleSpec p;
        p.id = i + 1;
        p.radius = r;
        p.density = 2650.0;
        p.fixed = true;
        p.position = Eigen::Vector3d((i + 0.5)*5e-6, r, 3.5e-6);
        dem.addParticle(p);
    }
    fines::dem::ParticleSpec top;
    top.radius = r;
    top.density = 2650.0;
    top.position = Eigen::Vector3d(15e-6, r + std::sqrt(std::pow(2.02*r, 2) - 6.25e-12), 3.5e-6);
    dem.addParticle(top);
    dem.prepare();

    CoupledSceneResult out;
    out.domain = d;
    {
        // The default, a full immersed-boundary update every step and the
        // marked cells one by one, alternating round by round on their own
        // copies of the scene
        fines::dem::DemSystem demFull = dem, demOneByOne = dem;
        FluidLattice fluid(d, units.tau), fluidFull(d, units.tau), fluidOneByOne(d, units.tau);
        for (FluidLattice* f : {&fluid, &fluidFull, &fluidOneByOne})
        {
            f->setAcceleration({units.accelerationToLattice(g), 0.0, 0.0});
            f->initialiseUniform(1.0, {0.0, 0.0, 0.0});
        }
        const SolidCollision op = SolidCollision::bounceBackNonEquilibrium;
        ImmersedBoundary ib(fluid, units, op, box.lo), ibFull(fluidFull, units, op, box.lo),
            ibOneByOne(fluidOneByOne, units, op, box.lo);
        ibFull.setIncremental(false);
        ibOneByOne.setBatchedCells(false);
        CouplingOptions options;
        options.drivingForceDensity = Eigen::Vector3d(1000.0*g, 0.0, 0.0);
        CoupledSystem coupled(fluid, ib, dem, units, options);
        CoupledSystem coupledFull(fluidFull, ibFull, demFull, units, options);
        CoupledSystem coupledOneByOne(fluidOneByOne, ibOneByOne, demOneByOne, units, options);
        for (CoupledSystem* c : {&coupled, &coupledFull, &coupledOneByOne}) c->run(2);
        out.markedCells = std::int64_t(ib.cellCount());
        auto timed = [&](CoupledSystem& c, double& best) {
            const auto t0 = std::chrono::steady_clock::now();
            c.run(steps);
            best = std::max(best, double(d.cells())*steps/seconds(t0)/1e6);
        };
        for (int k = 0; k < rounds; ++k)
        {
            timed(coupled, out.coupled);
            timed(coupledFull, out.coupledFullUpdate);
            timed(coupledOneByOne, out.coupledCellByCell);
        }
        out.cost = coupled.cost();
        out.costSteps = coupled.stepCount();
    }
    {
        FluidLattice fluid(d, units.tau);
        fluid.setAcceleration({units.accelerationToLattice(g), 0.0, 0.0});
        fluid.initialiseUniform(1.0, {0.0, 0.0, 0.0});
        fluid.run(2);
        for (int k = 0; k < rounds; ++k)
        {
            const auto t0 = std::chrono::steady_clock::now();
            fluid.run(steps);
            out.fluidOnly = std::max(out.fluidOnly, double(d.cells())*steps/seconds(t0)/1e6);
        }
    }
    return out;
}

//- One lattice's row of the coupled step's cost: each part's share of it
void printCostShares(const CoupledSceneResult& c)
{
    const CouplingCost& k = c.cost;
    const double total = k.total();
    const double bulk =
        std::min(k.fluidSweep, double(c.domain.cells())*double(c.costSteps)/(c.fluidOnly*1e6));
    char lattice[40];
    std::snprintf(lattice, sizeof lattice, "%dx%dx%d", c.domain.nx, c.domain.ny, c.domain.nz);
    std::printf("  %-22s %11.1f%% %13.1f%% %11.1f%% %11.1f%% %11.1f%%\n", lattice,
                100.0*bulk/total, 100.0*(k.fluidSweep - bulk)/total,
                100.0*k.immersedBoundaryUpdate/total, 100.0*k.forceReduction/total,
                100.0*k.demSubSteps/total);
}

void coupledSection(bool quick)
{
    omp_set_num_threads(2);
    std::printf("\nCoupled dislodgement scene (tutorials/dislodgement: walls, body force, 6 fixed "
                "+ 1 free particle, tau = 0.6), 2 threads:\n");
    std::printf("  %-22s %10s %14s %16s %18s %14s %10s\n", "lattice", "cells", "marked cells",
                "coupled MLUPS", "full IB update", "cell by cell", "fluid only");
    std::vector<CoupledSceneResult> results;
    for (const int cpd : {8, 16})
    {
        const CoupledSceneResult& c = results.emplace_back(
            coupledScene(cpd, quick ? 20 : (cpd == 8 ? 600 : 60), quick ? 1 : 9));
        char lattice[40];
        std::snprintf(lattice, sizeof lattice, "%dx%dx%d (%d/diameter)", c.domain.nx,
                      c.domain.ny, c.domain.nz, cpd);
        std::printf("  %-22s %10lld %14lld %16.1f %18.1f %14.1f %10.1f\n", lattice,
                    static_cast<long long>(c.domain.cells()),
                    static_cast<long long>(c.markedCells), c.coupled, c.coupledFullUpdate,
                    c.coupledCellByCell, c.fluidOnly);
    }
    std::printf("  (coupled: the incremental immersed-boundary update and the marked cells in "
                "batches, the default; full IB update: every step from scratch, as before it; "
                "cell by cell: the marked cells one by one, as before the batches; the three "
                "alternate round by round, best of 9 short rounds, so that load falls on all)\n");
    std::printf("  (lattices below 32768 cells run on one thread: too small to share)\n");
    std::printf("  Where the coupled step's time goes (all its steps; the marked cells: the "
                "sweep's time less the bare sweep's at the fluid-only rate):\n");
    std::printf("  %-22s %12s %14s %12s %12s %12s\n", "lattice", "bulk sweep", "marked cells",
                "IB update", "forces", "DEM");
    for (const CoupledSceneResult& c : results) printCostShares(c);
}

} // namespace

namespace
{

int runBenchmarks(int argc, char* argv[])
{
#ifdef FINES_HAVE_PALABOS
    fines::benchmark::palabosInit(&argc, &argv); // a spawned worker never returns
#endif
    bool quick = false, palabosOnly = false, coupledOnly = false;
    for (int i = 1; i < argc; ++i)
    {
        if (std::strcmp(argv[i], "--quick") == 0) quick = true;
        if (std::strcmp(argv[i], "--palabos-only") == 0) palabosOnly = true;
        if (std::strcmp(argv[i], "--coupled") == 0) coupledOnly = true;
    }
    const int rounds = quick ? 2 : 9;
#ifdef FINES_HAVE_PALABOS
    if (palabosOnly)
    {
        using namespace fines::benchmark;
        const int n[2] = {64, 128}, steps[2] = {quick ? 4 : 20, quick ? 2 : 6};
        double mlups[2];
        for (int s = 0; s < 2; ++s) mlups[s] = palabosMlups(n[s], steps[s], quick ? 2 : 5, tau);
        if (palabosRank() == 0)
            for (int s = 0; s < 2; ++s)
                std::printf("Palabos 1.5, D3Q15 BGKdynamics, periodic %d^3, %d processes: %.1f "
                            "MLUPS\n",
                            n[s], palabosProcesses(), mlups[s]);
        palabosFinalize();
        return 0;
    }
#else
    if (palabosOnly)
    {
        std::printf("lbmBenchmark: built without Palabos\n");
        return 1;
    }
#endif
    const CpuShare share;
    if (coupledOnly)
    {
        coupledSection(quick);
        const double others = share.others();
        std::printf("\nOther processes used %.2f cores on average during the run\n", others);
        return 0;
    }

    const char* waitPolicy = std::getenv("OMP_WAIT_POLICY");
    std::printf("lbmBenchmark: D3Q15 BGK and TRT fluid sweep (AA pattern, double, SoA), tau = %.2f\n"
                "  %d hardware threads, OpenMP (OMP_WAIT_POLICY=%s); best of %d interleaved "
                "rounds\n\n",
                tau, omp_get_num_procs(), waitPolicy ? waitPolicy : "default", rounds);
    std::fflush(stdout);

    std::vector<Case> cases;
    cases.push_back({"AA pattern", 64, Scheme::aaPattern, false, quick ? 4 : 20, nullptr});
    cases.push_back({"AA pattern", 128, Scheme::aaPattern, false, quick ? 2 : 6, nullptr});
    cases.push_back({"two arrays (A/B pull)", 128, Scheme::twoArrays, false, quick ? 2 : 6,
                     nullptr});
    cases.push_back({"AA pattern, body force", 128, Scheme::aaPattern, true, quick ? 2 : 6,
                     nullptr});
    // The same two with the TRT collision (Lambda 3/16): cases 4 and 5
    cases.push_back({"AA pattern, TRT", 128, Scheme::aaPattern, false, quick ? 2 : 6, nullptr});
    cases.push_back({"AA pattern, TRT, body force", 128, Scheme::aaPattern, true, quick ? 2 : 6,
                     nullptr});
    cases[4].collision = cases[5].collision = CollisionKind::trt;
    for (Case& c : cases) c.setUp();

    BandwidthProbe probe;
    double copy[2] = {0.0, 0.0}, update[2] = {0.0, 0.0};
    for (int r = 0; r < rounds; ++r)
        for (int t = 1; t <= 2; ++t)
        {
            copy[t - 1] = std::max(copy[t - 1], probe.copy(t));
            update[t - 1] = std::max(update[t - 1], probe.update(t));
            for (Case& c : cases) c.measure(t);
        }

    std::printf("Memory bandwidth, 2 x 256 MiB arrays, 16 bytes per element (GB/s):\n");
    std::printf("  %-44s %10s %10s\n", "", "1 thread", "2 threads");
    std::printf("  %-44s %10.1f %10.1f\n", "STREAM copy a[i] = b[i]", copy[0], copy[1]);
    std::printf("  %-44s %10.1f %10.1f\n", "in-place update a[i] = s a[i]", update[0], update[1]);

    std::printf("\nFluid sweep, periodic box (MLUPS):\n");
    std::printf("  %-6s %-37s %10s %10s\n", "box", "scheme", "1 thread", "2 threads");
    for (const Case& c : cases)
    {
        std::printf("  %3d^3  %-37s %10.1f %10.1f\n", c.n, c.name.c_str(), c.best[0], c.best[1]);
        if (!c.massConserved()) std::printf("  warning: mass drifted in this case\n");
    }
    std::printf("  TRT / BGK, 128^3, 2 threads: %.3f bare, %.3f with body force\n",
                cases[4].best[1]/cases[1].best[1], cases[5].best[1]/cases[3].best[1]);

    std::printf("\nRoofline, %g bytes per cell update, and the AA pattern's fraction of it:\n",
                bytesPerCellUpdate);
    std::printf("  %-44s %10s %10s\n", "", "1 thread", "2 threads");
    std::printf("  %-44s %10.1f %10.1f\n", "from STREAM copy (MLUPS)", mlupsOfBandwidth(copy[0]),
                mlupsOfBandwidth(copy[1]));
    std::printf("  %-44s %10.1f %10.1f\n", "from in-place update (MLUPS)",
                mlupsOfBandwidth(update[0]), mlupsOfBandwidth(update[1]));
    for (int s = 0; s < 2; ++s)
    {
        const Case& c = cases[std::size_t(s)];
        std::printf("  %3d^3 %-38s %9.0f%% %9.0f%%\n", c.n, "of the STREAM-copy roofline",
                    100.0*c.best[0]/mlupsOfBandwidth(copy[0]),
                    100.0*c.best[1]/mlupsOfBandwidth(copy[1]));
        std::printf("  %3d^3 %-38s %9.0f%% %9.0f%%\n", c.n, "of the in-place-update roofline",
                    100.0*c.best[0]/mlupsOfBandwidth(update[0]),
                    100.0*c.best[1]/mlupsOfBandwidth(update[1]));
    }
    std::printf("  (64^3 holds 31 MiB of populations, partly cache-resident; 128^3, 250 MiB, "
                "does not)\n");
    std::fflush(stdout);
    [[maybe_unused]] const double ours[2][2] = {{cases[0].best[0], cases[0].best[1]},
                               {cases[1].best[0], cases[1].best[1]}};
    cases.clear(); // the memory back before Palabos allocates its own

#ifdef FINES_HAVE_PALABOS
    using namespace fines::benchmark;
    const int sizes[2] = {64, 128};
    const int steps[2] = {quick ? 4 : 20, quick ? 2 : 6};
    const int palabosRepeats = quick ? 2 : 5;
    std::printf("\nPalabos 1.5, D3Q15Descriptor + BGKdynamics, periodic box, collideAndStream "
                "(MLUPS):\n");
    double theirs[2][2] = {};
    for (int s = 0; s < 2; ++s)
        theirs[s][0] = palabosMlups(sizes[s], steps[s], palabosRepeats, tau);
    std::string why;
    const bool two = palabosSpawnWorkers(argv[0], 2, why);
    if (two)
        for (int s = 0; s < 2; ++s)
            theirs[s][1] = palabosMlups(sizes[s], steps[s], palabosRepeats, tau);
    palabosFinalize();
    std::printf("  %-6s %10s %12s %16s %16s\n", "box", "1 process", "2 processes",
                "ours/Palabos 1", "ours/Palabos 2");
    for (int s = 0; s < 2; ++s)
    {
        if (two)
            std::printf("  %3d^3  %10.1f %12.1f %16.2f %16.2f\n", sizes[s], theirs[s][0],
                        theirs[s][1], ours[s][0]/theirs[s][0], ours[s][1]/theirs[s][1]);
        else
            std::printf("  %3d^3  %10.1f %12s %16.2f %16s\n", sizes[s], theirs[s][0], "-",
                        ours[s][0]/theirs[s][0], "-");
    }
    std::printf("  (ours on 1 and 2 OpenMP threads against Palabos on 1 and 2 MPI processes)\n");
    if (!two) std::printf("  Palabos on 2 processes: %s\n", why.c_str());
#else
    std::printf("\nPalabos: not built in (libplb-dev, libtinyxml-dev or MPI missing at "
                "configure time, or -DFINES_LBM_BENCHMARK_PALABOS=OFF); no comparison.\n");
#endif

    coupledSection(quick);

    const double others = share.others();
    std::printf("\nOther processes used %.2f cores on average during the run%s\n", others,
                others > 0.1 ? ": the machine was not quiet, figures may be low" : "");
    return 0;
}

} // namespace

int main(int argc, char* argv[])
{
    // A failed set-up (allocation, lattice) ends with a message and a status, not a signal
    return fines::cli::guardedMain("lbmBenchmark", [&] { return runBenchmarks(argc, argv); });
}
