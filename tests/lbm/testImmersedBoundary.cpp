// The Noble-Torczynski immersed moving boundary (lbm/immersedBoundary.h):
// solid fractions from the exact overlap, mass conservation with a moving
// sphere, the sign and balance of the force, and the drag of a periodic simple
// cubic array of spheres against Zick and Homsy (1982).
#include "lbm/fluidLattice.h"
#include "lbm/immersedBoundary.h"
#include "lbm/units.h"
#include "lbmTestCases.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

using namespace fines::lbm;

namespace
{

constexpr double pi = 3.14159265358979323846;

// SI scales of the tests: dx = 1 um, water-like nu and rho, tau = 1 (the paper)
LatticeUnits testUnits(double tau = 1.0)
{
    return LatticeUnits::fromRelaxationTime(1e-6, 1e-6, tau, 1000.0);
}

using test::periodicBox;

const char* name(SolidCollision s)
{
    return s == SolidCollision::bounceBackNonEquilibrium ? "bounceBackNonEquilibrium"
                                                         : "superposition";
}

bool sameVectors(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t p = 0; p < a.size(); ++p)
        if (std::memcmp(a[p].data(), b[p].data(), sizeof(double)*3) != 0) return false;
    return true;
}

// Three moving, spinning spheres in a channel (walls across y): one across
// the periodic x faces (marked cells at both ends of rows), one overlapping it
// (cells with two spheres' shares, which the batch leaves to operator()), one
// by the upper wall
std::vector<ImmersedSphere> batchTestSpheres(const LatticeUnits& units, int step)
{
    std::vector<ImmersedSphere> s(3);
    const double centres[3][3] = {{1.5, 6.2, 10.1}, {7.4, 7.1, 9.6}, {14.2, 16.3, 8.3}};
    const double radii[3] = {3.6, 3.0, 3.2};
    for (int p = 0; p < 3; ++p)
    {
        s[std::size_t(p)].radius = radii[p]*units.dx;
        s[std::size_t(p)].velocity =
            Eigen::Vector3d(0.02, -0.01*p, 0.005)*(units.dx/units.dt);
        s[std::size_t(p)].angularVelocity = Eigen::Vector3d(0.0, 0.01, -0.02*p)/units.dt;
        s[std::size_t(p)].centre =
            (Eigen::Vector3d(centres[p][0], centres[p][1], centres[p][2])
             + 0.3*step*Eigen::Vector3d(1.0, 0.1, 0.2))*units.dx;
    }
    return s;
}

} // namespace

// The batched marked cells (ImmersedBoundary::Policy::batch, vectorised across
// cells) must give the bits of the same policy called cell by cell: every
// population and every force and torque, for both collisions, with and
// without a body force, and with the cells that collide with rates of their
// own (Noble and Torczynski's tau-1 cells at tau 0.7). The bounce-back
// operator is batched; the superposition operator stays cell by cell (its
// vectorised lanes differed in the last bit). The lattice is below
// detail::parallelCells, so one thread sums the forces in the same order
// either way.
static_assert(isBatchedPolicy<ImmersedBoundary::Policy<SolidCollision::bounceBackNonEquilibrium>>);
static_assert(!isBatchedPolicy<ImmersedBoundary::Policy<SolidCollision::superposition>>);
TEST(ImmersedBoundary, BatchedMarkedCellsGiveTheCellByCellBits)
{
    Domain d;
    d.nx = 24;
    d.ny = 20;
    d.nz = 20;
    d.boundary = {Boundary::periodic, Boundary::wall, Boundary::periodic};
    const LatticeUnits units = testUnits(0.7);
    struct Setting
    {
        CollisionKind collision;
        PartialWeighting weighting;
    };
    const Setting settings[] = {{CollisionKind::bgk, PartialWeighting::nobleTorczynski},
                                {CollisionKind::trt, PartialWeighting::nobleTorczynski},
                                {CollisionKind::trt, PartialWeighting::nobleTorczynskiTau1}};
    const SolidCollision op = SolidCollision::bounceBackNonEquilibrium;
    for (const Setting& setting : settings)
        for (const bool forced : {false, true})
            {
                FluidLattice batched(d, units.tau), oneByOne(d, units.tau);
                ImmersedBoundary ibBatched(batched, units, op), ibOneByOne(oneByOne, units, op);
                for (FluidLattice* lattice : {&batched, &oneByOne})
                {
                    lattice->setCollision(setting.collision);
                    if (forced) lattice->setForceDensity({2e-5, 0.0, -1e-5});
                    test::initialiseWavy(*lattice);
                }
                ibBatched.setWeighting(setting.weighting);
                ibOneByOne.setWeighting(setting.weighting);
                ibOneByOne.setBatchedCells(false);
                const std::string what = std::string(setting.collision == CollisionKind::trt ? "trt" : "bgk")
                                         + (forced ? " forced" : "") + " weighting "
                                         + std::to_string(int(setting.weighting));
                for (int step = 0; step < 5; ++step)
                {
                    const auto spheres = batchTestSpheres(units, step);
                    ibBatched.update(spheres);
                    ibOneByOne.update(spheres);
                    ibBatched.step();
                    ibOneByOne.step();
                    ASSERT_TRUE(sameVectors(ibBatched.latticeForces(), ibOneByOne.latticeForces()))
                        << what << ", step " << step;
                    ASSERT_TRUE(
                        sameVectors(ibBatched.latticeTorques(), ibOneByOne.latticeTorques()))
                        << what << ", step " << step;
                }
                EXPECT_GT(std::abs(ibBatched.forces()[0].x()), 0.0) << what;
                EXPECT_TRUE(test::samePopulations(batched, oneByOne)) << what;
            }
}

// Expected value: the sphere's volume 4/3 pi a^3. The overlap is exact
// (src/geometry), so the sum is the volume up to round-off wherever the sphere
// lies, also across a periodic boundary; acceptance 0.5% at 8 cells per
// diameter (what a sampled eps would have to meet).
TEST(ImmersedBoundary, SolidFractionSumsToSphereVolume)
{
    const LatticeUnits units = testUnits();
    FluidLattice lattice(periodicBox(16, 16, 16), units.tau);
    ImmersedBoundary ib(lattice, units);
    const double a = 4.0*units.dx; // 8 cells per diameter
    const double volume = 4.0/3.0*pi*a*a*a;
    const Eigen::Vector3d centres[] = {
        Eigen::Vector3d(7.31, 8.77, 6.05)*units.dx,
        Eigen::Vector3d(0.4, 15.9, 8.5)*units.dx, // straddles the periodic faces
        Eigen::Vector3d(8.0, 8.0, 8.0)*units.dx,  // on cell faces
    };
    double worst = 0.0;
    for (const Eigen::Vector3d& c : centres)
    {
        ImmersedSphere s;
        s.centre = c;
        s.radius = a;
        ib.update({s});
        const double sum = ib.totalSolidFraction()*units.dx*units.dx*units.dx;
        const double err = std::abs(sum/volume - 1.0);
        worst = std::max(worst, err);
        EXPECT_LT(err, 5e-3);
        // B_n in (0, eps]: eps (tau - 1/2)/((1 - eps) + tau - 1/2) <= eps
        EXPECT_LE(ib.totalWeight(), ib.totalSolidFraction() + 1e-12);
        EXPECT_GT(ib.totalWeight(), 0.0);
    }
    std::printf("solid fraction sum vs sphere volume, 8 cells per diameter: worst relative "
                "error %.3e\n",
                worst);
    RecordProperty("solidFractionSumRelativeError", std::to_string(worst));
}

// Two overlapping spheres: every cell keeps each particle's share, the total
// is capped at 1, and marks are replaced on the next update
TEST(ImmersedBoundary, OverlappingSpheresAndRemarking)
{
    const LatticeUnits units = testUnits();
    FluidLattice lattice(periodicBox(20, 16, 16), units.tau);
    ImmersedBoundary ib(lattice, units);
    ImmersedSphere s1, s2;
    s1.centre = Eigen::Vector3d(8.0, 8.0, 8.0)*units.dx;
    s2.centre = Eigen::Vector3d(11.0, 8.0, 8.0)*units.dx;
    s1.radius = s2.radius = 3.0*units.dx;
    ib.update({s1, s2});
    EXPECT_DOUBLE_EQ(ib.solidFraction(9, 8, 8), 1.0); // inside both: capped
    EXPECT_DOUBLE_EQ(ib.weight(9, 8, 8), 1.0);
    for (int iz = 0; iz < 16; ++iz)
        for (int iy = 0; iy < 16; ++iy)
            for (int ix = 0; ix < 20; ++ix)
            {
                EXPECT_LE(ib.solidFraction(ix, iy, iz), 1.0);
                EXPECT_EQ(lattice.marked(ix, iy, iz), ib.solidFraction(ix, iy, iz) > 0.0);
            }
    const std::int64_t before = lattice.markedCount();
    ib.update({s1});
    EXPECT_LT(lattice.markedCount(), before);
    EXPECT_EQ(ib.solidFraction(13, 8, 8), 0.0);
    EXPECT_FALSE(lattice.marked(13, 8, 8));
}

// Expected: the total mass is invariant. Both solid operators conserve mass
// cell by cell (sum_i Omega^s_i = 0) and the BGK part does, so a sphere moving
// and spinning through a periodic box, re-mapped every step, leaves the mass
// unchanged up to round-off (1e-12 relative).
TEST(ImmersedBoundary, MassConservedWithMovingSphere)
{
    for (const SolidCollision op :
         {SolidCollision::bounceBackNonEquilibrium, SolidCollision::superposition})
    {
        const LatticeUnits units = testUnits();
        FluidLattice lattice(periodicBox(24, 16, 16), units.tau);
        lattice.setForceDensity({1e-6, 0.0, 0.0});
        lattice.initialiseUniform(1.0, {0.0, 0.0, 0.0});
        ImmersedBoundary ib(lattice, units, op);
        ImmersedSphere s;
        s.centre = Eigen::Vector3d(5.3, 7.9, 8.2)*units.dx;
        s.velocity = Eigen::Vector3d(units.velocityToSI(0.05), units.velocityToSI(0.01), 0.0);
        s.angularVelocity = Eigen::Vector3d(0.0, 0.0, 0.01/units.dt);
        s.radius = 3.5*units.dx;
        const double m0 = lattice.totalMass();
        double worst = 0.0;
        for (int step = 0; step < 400; ++step) // 20 cells: across the periodic face
        {
            ib.update({s});
            ib.step();
            s.centre += s.velocity*units.dt;
            worst = std::max(worst, std::abs(lattice.totalMass()/m0 - 1.0));
        }
        // A sphere moving through (nearly) resting fluid is held back
        EXPECT_LT(ib.forces()[0].x(), 0.0) << name(op);
        EXPECT_LT(worst, 1e-12) << name(op);
        std::printf("%s: mass drift over 400 steps of a moving sphere: %.3e (relative)\n",
                    name(op), worst);
        RecordProperty(std::string("massDrift_") + name(op), std::to_string(worst));
    }
}

// A sphere spinning in fluid at rest feels a torque against its rotation,
// about Kirchhoff's T = -8 pi mu a^3 w (unbounded Stokes flow; the periodic
// images at L = 6a change it by O((a/L)^3), under 1%). Lever arm and rigid-body
// velocity from the nearest image (the sphere straddles the periodic faces).
// Acceptance 10% at 8 cells per diameter, tau = 0.55; no net force.
TEST(ImmersedBoundary, TorqueOnSpinningSphere)
{
    const LatticeUnits units = testUnits(0.55);
    const int L = 24;
    FluidLattice lattice(periodicBox(L, L, L), units.tau);
    ImmersedBoundary ib(lattice, units);
    ImmersedSphere s;
    s.centre = Eigen::Vector3d(0.3, 12.0, 12.0)*units.dx;
    s.radius = 4.0*units.dx;
    const double w = 1e-3; // rad per step
    s.angularVelocity = Eigen::Vector3d(0.0, 0.0, w/units.dt);
    ib.update({s});
    for (int step = 0; step < 4000; ++step) ib.step();
    const double mu = units.latticeViscosity(); // lattice density 1
    const double expected = -8.0*pi*mu*64.0*w;
    const double T = ib.latticeTorques()[0].z();
    std::printf("spinning sphere, 8 cells per diameter, tau = 0.55: T = %.5e, Kirchhoff %.5e, "
                "ratio %.4f\n",
                T, expected, T/expected);
    RecordProperty("spinningTorqueRatio", std::to_string(T/expected));
    EXPECT_LT(T, 0.0);
    EXPECT_NEAR(T/expected, 1.0, 0.10);
    EXPECT_NEAR(ib.torques()[0].z(), units.torqueToSI(T), 1e-12*std::abs(ib.torques()[0].z()));
    // (the off-lattice centre leaves a small asymmetry: 0.1% of T/a measured)
    EXPECT_LT(ib.latticeForces()[0].norm(), 1e-2*std::abs(T)/4.0);
    EXPECT_LT(std::abs(ib.latticeTorques()[0].x()), 1e-6*std::abs(T));
}

// The drag of a fixed sphere in a periodic simple cubic array (Zick and Homsy
// 1982), driven by a uniform body force density G (lattice units) standing for
// the pressure gradient -dp/dx:
//     F = 6 pi mu a K U
// with U the superficial velocity (mean over the whole periodic cell, solid
// included) and F the force per sphere of the pressure gradient, F = G L^3
// (the force balance of the periodic cell under a pressure gradient, the
// definition of Zick and Homsy and of Hasimoto 1959: their K agree at small
// phi, checked below). K = G L^3/(6 pi mu a U), mu = nu in lattice units.
// The immersed boundary's own force balance is checked too: the body force
// acts on the fluid as (1 - B_n) G (eq (20)), so at steady state the drag on
// the sphere is G sum_n (1 - B_n), and it points along the flow.
namespace
{

struct DragResult
{
    double K = 0.0;
    double phi = 0.0;
    int L = 0;
    double a = 0.0;
    long steps = 0;
    double balance = 0.0; // drag / (G sum (1 - B))
    double flux = 0.0;    // mass flux through the face at the box's edge / (rho U L^2)
    double lateral = 0.0; // |F_y| / F_x
    double seconds = 0.0;
};

// Zick and Homsy (1982), Table 2, simple cubic
struct ZickHomsy
{
    double phi;
    double K;
};
constexpr ZickHomsy zickHomsy[] = {
    {0.027, 2.008}, {0.064, 2.810}, {0.125, 4.292}, {0.216, 7.442}, {0.343, 15.4}};

double hasimoto(double phi)
{
    return 1.0/(1.0 - 1.7601*std::cbrt(phi) + phi - 1.5593*phi*phi);
}

// The mass crossing the face between the planes x = L - 1 and x = 0 per
// step: the populations that have just streamed across it, read before the
// next collision (those at x = 0 moving +x, those at x = L - 1 moving -x)
double faceFlux(const FluidLattice& lattice, int L)
{
    double flux = 0.0;
    for (int iy = 0; iy < L; ++iy)
        for (int iz = 0; iz < L; ++iz)
        {
            const auto in = lattice.populations(0, iy, iz);
            const auto back = lattice.populations(L - 1, iy, iz);
            for (int i = 0; i < d3q15::q; ++i)
            {
                if (d3q15::c[i][0] > 0) flux += in[i];
                if (d3q15::c[i][0] < 0) flux -= back[i];
            }
        }
    return flux;
}

DragResult measureK(double phi, double Kref, double cellsPerDiameter, SolidCollision op,
                    double tau, CollisionKind collision = CollisionKind::bgk,
                    PartialWeighting weighting = PartialWeighting::nobleTorczynski,
                    double shift = 0.0, double radiusOffset = 0.0)
{
    // shift: the sphere's centre moved by this many cells along each axis;
    // radiusOffset: the radius the cells' coverage sees, less the sphere's
    // (a hydrodynamic radius calibration), in cells; K is taken with the
    // sphere's radius
    const auto start = std::chrono::steady_clock::now();
    const LatticeUnits units = testUnits(tau);
    DragResult r;
    r.phi = phi;
    r.L = int(std::lround(cellsPerDiameter*std::cbrt(pi/(6.0*phi))));
    r.a = r.L*std::cbrt(3.0*phi/(4.0*pi)); // phi exact
    const int L = r.L;
    FluidLattice lattice(periodicBox(L, L, L), units.tau);
    lattice.setCollision(collision);
    const double nu = units.latticeViscosity();
    const double L3 = double(L)*L*L;
    // Aim at U = 2e-4 (Re = 2aU/nu below 0.04)
    const double G = 6.0*pi*nu*r.a*Kref*2e-4/L3;
    lattice.setForceDensity({G, 0.0, 0.0});
    // Start from the expected superficial velocity: fewer sound waves to wait for
    lattice.initialiseUniform(1.0, {2e-4, 0.0, 0.0});
    ImmersedBoundary ib(lattice, units, op);
    ib.setWeighting(weighting);
    ImmersedSphere s;
    s.centre = Eigen::Vector3d::Constant((0.5*L + shift)*units.dx);
    s.radius = (r.a + radiusOffset)*units.dx;
    ib.update({s});
    // The cells the body force acts on: the uncovered ones and each covered
    // cell's share (1 - B_n with Noble and Torczynski's weighting)
    const double fluidWeight = L3 - double(ib.cellCount()) + ib.totalForceShare();

    // The superficial velocity is the mass flux through a cross-section: the
    // mean momentum of the populations (streaming moves them without changing
    // their c_i). The lattice's velocity is Guo's mid-step one, j + G/2 in
    // every cell; in a covered cell the friction's half-step is not taken
    // off, so the mean of rho u overstates the flux by G/2 (3 pi nu a K/L^3
    // of U: 1e-4 to 7e-2 here, growing with tau). momentum: the populations'
    // total x momentum, mass: their total mass; U = momentum/mass
    struct Totals
    {
        double momentum = 0.0, mass = 0.0;
    };
    auto totals = [&]() {
        const MacroscopicFields f = lattice.fields();
        Totals t;
        for (std::size_t n = 0; n < f.rho.size(); ++n)
        {
            t.momentum += f.rho[n]*f.u[n][0] - 0.5*G;
            t.mass += f.rho[n];
        }
        return t;
    };
    // Steady state: the superficial velocity changes by less than 1e-6 of
    // itself per 100 steps (a remaining error of about 1e-5 times the
    // slowest relaxation time in units of 100 steps: below 1e-3), three checks in a row (a single check can stop
    // at an extremum of the sound waves the start sets off)
    const int chunk = 100;
    double U = 0.0, previous = 0.0;
    Totals last;
    long steps = 0;
    int quiet = 0;
    while (steps < 100000 && quiet < 3)
    {
        for (int k = 0; k < chunk; ++k) ib.step();
        steps += chunk;
        last = totals();
        U = last.momentum/last.mass;
        quiet = std::abs(U - previous) < 1e-5*std::abs(U) ? quiet + 1 : 0;
        previous = U;
    }
    r.steps = steps;
    r.K = G*L3/(6.0*pi*nu*r.a*U);
    r.balance = ib.latticeForces()[0].x()/(G*fluidWeight);
    // The flux through one face against the mean over the L faces, momentum/L
    r.flux = faceFlux(lattice, L)*L/last.momentum;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // Drag along the flow, in SI through the units
    EXPECT_GT(ib.forces()[0].x(), 0.0);
    EXPECT_NEAR(ib.forces()[0].x(), units.forceToSI(ib.latticeForces()[0].x()),
                1e-12*std::abs(ib.forces()[0].x()));
    // Across the flow nothing by symmetry where the centre sits on a node or
    // a cell centre; a quarter-cell shift breaks the lattice's mirror
    // symmetry about the sphere, which leaves a small lateral force (below
    // 1e-6 of the drag, measured) and a torque about the axes across the
    // flow (1e-5 to 0.9% of F_x a, measured: the drag's line of action
    // passes up to 0.04 cells from the centre)
    const bool mirrored = std::abs(shift - std::round(2.0*shift)/2.0) < 1e-12;
    r.lateral = std::abs(ib.latticeForces()[0].y())/ib.latticeForces()[0].x();
    const double torque = ib.latticeTorques()[0].norm()/(ib.latticeForces()[0].x()*r.a);
    EXPECT_LT(r.lateral, mirrored ? 1e-6 : 1e-5) << "phi " << phi << ", tau " << tau;
    EXPECT_LT(torque, mirrored ? 1e-6 : 2e-2)
        << "phi " << phi << ", tau " << tau << ", shift " << shift << ", radius offset "
        << radiusOffset;
    return r;
}

void zickHomsyTable(SolidCollision op, double tau, bool assertReference, bool dilute16 = true)
{
    struct Case
    {
        int zh;
        double cpd;
        double tolerance; // 0: report only
    };
    // 16 cells per diameter at two fractions only, to keep the run short
    const Case cases[] = {{0, 8, 0.05},  {1, 8, 0.05},  {2, 8, 0.05}, {3, 8, 0.05},
                          {4, 8, 0.0},   {1, 16, 0.03}, {3, 16, 0.03}, {4, 16, 0.0}};
    double err8[5] = {}, err16[5] = {};
    std::printf("Zick & Homsy drag, %s, tau = %g:\n"
                "  phi    d/dx   L     a     K_ZH    K_LBM   error    steps  balance  s\n",
                name(op), tau);
    for (const Case& c : cases)
    {
        // phi = 0.064 at 16 cells per diameter is the slow one (32^3, ~30000 steps)
        if (!dilute16 && c.cpd == 16 && c.zh == 1) continue;
        const ZickHomsy& ref = zickHomsy[c.zh];
        const DragResult r = measureK(ref.phi, ref.K, c.cpd, op, tau);
        const double err = r.K/ref.K - 1.0;
        (c.cpd == 8 ? err8 : err16)[c.zh] = err;
        std::printf("  %.3f  %4.0f  %3d  %6.3f  %6.3f  %6.3f  %+7.4f  %6ld  %.5f  %.1f\n",
                    ref.phi, c.cpd, r.L, r.a, ref.K, r.K, err, r.steps, r.balance, r.seconds);
        char key[96];
        std::snprintf(key, sizeof key, "K_%s_tau%g_phi%.3f_d%.0f", name(op), tau, ref.phi,
                      c.cpd);
        ::testing::Test::RecordProperty(key, std::to_string(r.K));
        // Steady state: the drag balances the body force on the fluid, and
        // the superficial velocity is the mass flux through a face (to 1e-6
        // measured; the mean of Guo's velocity is 1e-4 to 7e-2 above it)
        EXPECT_NEAR(r.balance, 1.0, 1e-3) << key;
        EXPECT_NEAR(r.flux, 1.0, 2e-5) << key;
        if (assertReference && c.tolerance > 0.0)
        {
            EXPECT_LT(std::abs(err), c.tolerance) << key << ": K = " << r.K;
        }
    }
    {
        for (const int zh : {1, 3})
        {
            if (err16[zh] == 0.0) continue; // not run
            EXPECT_LT(std::abs(err16[zh]), std::abs(err8[zh]))
                << "the error must fall with resolution, phi = " << zickHomsy[zh].phi;
        }
    }
}

} // namespace

// The reference's definition of K: Zick and Homsy's dilute value agrees with
// Hasimoto's expansion (F = 6 pi mu a K U for F = G L^3 per sphere)
TEST(ImmersedBoundary, ZickHomsyDefinitionMatchesHasimoto)
{
    EXPECT_NEAR(zickHomsy[0].K/hasimoto(zickHomsy[0].phi), 1.0, 0.005);
    EXPECT_NEAR(zickHomsy[1].K/hasimoto(zickHomsy[1].phi), 1.0, 0.02);
}

// tau = 0.55: the acceptance (5% at 8 cells per diameter, 3% at 16, phi up
// to 0.216) holds for the bounce-back of the non-equilibrium part. At the
// paper's tau = 1 the drag is low by 11-27% at 8 cells per diameter and 4-9%
// at 16 (the partially saturated cells' effective radius shrinks as tau
// grows: about 0.3 cells at tau = 1, 8 cells per diameter); measured and
// reported by ZickHomsyDragPaperTau. tau = 0.55 is the lower end of what
// LatticeUnits::warnings() accepts without a note.
TEST(ImmersedBoundary, ZickHomsyDragBounceBackNonEquilibrium)
{
    zickHomsyTable(SolidCollision::bounceBackNonEquilibrium, 0.55, true);
}

// The superposition operator misses the acceptance at every tau tried (0.55:
// -6 to -16% at 8 cells per diameter, -3 to -10% at 16): reported, and checked
// for the force balance and for an error that falls with resolution (16 cells
// per diameter at phi = 0.216 and 0.343 only, to keep the run short)
TEST(ImmersedBoundary, ZickHomsyDragSuperposition)
{
    zickHomsyTable(SolidCollision::superposition, 0.55, false, false);
}

// The paper's tau = 1, both operators: reported; force balance and
// convergence with resolution checked
TEST(ImmersedBoundary, ZickHomsyDragPaperTau)
{
    zickHomsyTable(SolidCollision::bounceBackNonEquilibrium, 1.0, false);
    zickHomsyTable(SolidCollision::superposition, 1.0, false);
}

// ---- TRT (collision.h, Lambda 3/16) ---------------------------------------------
//
// With TRT the bulk is the same for every tau at a fixed Lambda, but Noble and
// Torczynski's weighting, from tau+ as TCLB's d3q27_PSM and waLBerla's lbmpy
// PSM take it, is not: its partial cells leak more as tau rises, and the drag
// at 8 cells per diameter is low by 6-58% (tau 0.6-1.5, README). The weighting
// at a fixed permeability (solidCells.h) keeps the partial cells' friction
// per viscosity, and with it the drag, nearly independent of tau. The full
// tau x phi matrix, both weightings and both operators, is the study
// DISABLED_ZickHomsyStudy (benchmarks/lbm/runZickHomsyStudy.sh), whose
// committed CSV ZickHomsyStudyMeetsItsTolerances checks.
namespace
{

const char* name(PartialWeighting w)
{
    switch (w)
    {
        case PartialWeighting::fixedPermeability: return "fixedPermeability";
        case PartialWeighting::nobleTorczynskiTau1: return "nobleTorczynskiTau1";
        default: return "nobleTorczynski";
    }
}

struct StudyRow
{
    std::string collision, op, weighting;
    double tau = 0.0, phi = 0.0, error = 0.0;
};

//- The data lines of a committed study CSV, its commas turned to spaces for
//  reading with >>; none where the file cannot be read
std::vector<std::string> csvRecords(const char* path)
{
    std::ifstream in(path);
    std::vector<std::string> records;
    std::string line;
    std::getline(in, line); // the header
    while (std::getline(in, line))
    {
        std::replace(line.begin(), line.end(), ',', ' ');
        records.push_back(line);
    }
    return records;
}

} // namespace

// tau 0.6, 1, 1.5 at phi 0.064 and 0.216 (8 cells per diameter), TRT with the
// fixed-permeability weighting and the bounce-back operator: within 5%
// (measured -2.2 to +4.5%; the goal of 3% holds at tau 0.6, at 1 and 1.5
// but for phi 0.064 at tau 1), against -8.4 to -34% with Noble and
// Torczynski's weighting
TEST(ImmersedBoundary, ZickHomsyDragTrtFixedPermeability)
{
    std::printf("Zick & Homsy drag, TRT (Lambda 3/16), bounce-back, fixed-permeability "
                "weighting, 8 cells per diameter:\n  tau   phi    K_ZH    K_LBM   error   steps\n");
    for (const double tau : {0.6, 1.0, 1.5})
        for (const int zh : {1, 3})
        {
            const ZickHomsy& ref = zickHomsy[zh];
            const DragResult r = measureK(ref.phi, ref.K, 8, SolidCollision::bounceBackNonEquilibrium,
                                          tau, CollisionKind::trt,
                                          PartialWeighting::fixedPermeability);
            const double err = r.K/ref.K - 1.0;
            std::printf("  %.1f  %.3f  %6.3f  %6.3f  %+7.4f  %6ld\n", tau, ref.phi, ref.K, r.K, err,
                        r.steps);
            EXPECT_NEAR(r.balance, 1.0, 1e-3);
            EXPECT_NEAR(r.flux, 1.0, 2e-5);
            EXPECT_LT(std::abs(err), 0.05) << "tau " << tau << ", phi " << ref.phi;
        }
}

// Noble and Torczynski's tau-1 cell at every tau: at tau 1 their B and the
// bulk's rates; elsewhere the Darcy friction D = B/(1 - B/2) and the
// effective tau+ - 1/2 scale as t = tau - 1/2, the effective tau- - 1/2 as
// 1/t, so the cell's Lambda is the one it has at tau 1. Above tau 1 the
// weight exceeds 1 near eps = 1 (the solid term overshoots u_s, then the
// fluid part's rates are negative) and stays below 2, where the cell's
// momentum relaxes by the factor 1 - B, inside (-1, 1)
TEST(ImmersedBoundary, NobleTorczynskiTau1Cell)
{
    const double magic = trtMagicDefault;
    auto friction = [](double B) { return B/(1.0 - 0.5*B); };
    struct Effective
    {
        double tauPlus, tauMinus;
    };
    auto effective = [&](double eps, double tau) {
        const double B = nobleTorczynskiTau1Weight(eps, tau);
        const RelaxationRates r = nobleTorczynskiTau1Rates(eps, tau, magic);
        return Effective{1.0/((1.0 - B)*r.omega), 1.0/((1.0 - B)*r.omegaMinus + 2.0*B)};
    };
    for (const double eps : {0.0, 0.1, 0.5, 0.9, 0.999})
    {
        EXPECT_NEAR(nobleTorczynskiTau1Weight(eps, 1.0), noblePartialWeight(eps, 1.0), 1e-15);
        const RelaxationRates one = nobleTorczynskiTau1Rates(eps, 1.0, magic);
        EXPECT_NEAR(one.omega, 1.0, 1e-12) << "eps " << eps;
        EXPECT_NEAR(one.omegaMinus, trtOmegaMinus(1.0, magic), 1e-12) << "eps " << eps;
        const Effective e1 = effective(eps, 1.0);
        for (const double tau : {0.51, 0.6, 0.8, 1.5, 3.0})
        {
            const double t = tau - 0.5;
            EXPECT_NEAR(friction(nobleTorczynskiTau1Weight(eps, tau))/t,
                        friction(noblePartialWeight(eps, 1.0))/0.5, 1e-12)
                << "eps " << eps << ", tau " << tau;
            const Effective e = effective(eps, tau);
            EXPECT_NEAR((e.tauPlus - 0.5)/t, (e1.tauPlus - 0.5)/0.5, 1e-9*(e1.tauPlus/t));
            EXPECT_NEAR((e.tauPlus - 0.5)*(e.tauMinus - 0.5),
                        (e1.tauPlus - 0.5)*(e1.tauMinus - 0.5), 1e-9)
                << "eps " << eps << ", tau " << tau << ": the cell's Lambda";
        }
        EXPECT_LT(nobleTorczynskiTau1Weight(eps, 100.0), 2.0);
    }
    // Fully covered: D = 4 t, B = 4 t/(1 + 2 t): 1/3 at tau 0.6, 1 at tau 1,
    // 4/3 at tau 1.5; eps 0.9 at tau 1.5: B1 = 3/4, D = 12/5, B = 12/11
    EXPECT_NEAR(nobleTorczynskiTau1Weight(1.0, 0.6), 1.0/3.0, 1e-15);
    EXPECT_NEAR(nobleTorczynskiTau1Weight(1.0, 1.0), 1.0, 1e-15);
    EXPECT_NEAR(nobleTorczynskiTau1Weight(1.0, 1.5), 4.0/3.0, 1e-15);
    EXPECT_NEAR(nobleTorczynskiTau1Weight(0.9, 1.5), 12.0/11.0, 1e-15);
    EXPECT_DOUBLE_EQ(partialWeight(PartialWeighting::nobleTorczynskiTau1, 0.3, 0.7),
                     nobleTorczynskiTau1Weight(0.3, 0.7));
}

// With Noble and Torczynski's tau-1 cell at every tau, the TRT array drag
// moves by 0.3 and 2.0 points from tau 1 to 0.6 (measured: -12.7, -13.0%
// at phi 0.064; -23.7, -25.7% at phi 0.216) and by 0.4 and 2.3 points to tau
// 1.5 (-13.4, -27.9%; with the weight capped at 1 it was 1.0 and 3.1),
// against 4.6, 9.1 and 5.1, 8.7 points with Noble and Torczynski's
// weighting. tau 1 is theirs exactly. 8 cells per diameter, bounce-back
// operator
TEST(ImmersedBoundary, ZickHomsyDragTrtNobleTorczynskiTau1IsTauInvariant)
{
    std::printf("Zick & Homsy drag, TRT, bounce-back, Noble-Torczynski tau-1 cells, 8 cells per "
                "diameter:\n  tau   phi    K_ZH    K_LBM   error   steps\n");
    for (const int zh : {1, 3})
    {
        const ZickHomsy& ref = zickHomsy[zh];
        double error[3] = {};
        int k = 0;
        for (const double tau : {0.6, 1.0, 1.5})
        {
            const DragResult r = measureK(ref.phi, ref.K, 8, SolidCollision::bounceBackNonEquilibrium,
                                          tau, CollisionKind::trt,
                                          PartialWeighting::nobleTorczynskiTau1);
            error[k++] = r.K/ref.K - 1.0;
            std::printf("  %.1f  %.3f  %6.3f  %6.3f  %+7.4f  %6ld\n", tau, ref.phi, ref.K, r.K,
                        error[k - 1], r.steps);
            EXPECT_NEAR(r.balance, 1.0, 1e-3);
            EXPECT_NEAR(r.flux, 1.0, 2e-5);
        }
        const DragResult nt = measureK(ref.phi, ref.K, 8, SolidCollision::bounceBackNonEquilibrium,
                                       1.0, CollisionKind::trt, PartialWeighting::nobleTorczynski);
        EXPECT_NEAR(error[1], nt.K/ref.K - 1.0, 1e-9) << "tau 1 is Noble and Torczynski's";
        EXPECT_NEAR(error[0], error[1], 0.03) << "phi " << ref.phi;
        EXPECT_NEAR(error[2], error[1], 0.03) << "phi " << ref.phi;
    }
}

// Noble and Torczynski's weighting from tau+ under TRT: the drag is low, and
// lower as tau rises (the reason for the other weighting); tau 1, phi 0.216
TEST(ImmersedBoundary, ZickHomsyDragTrtNobleTorczynskiIsLow)
{
    const ZickHomsy& ref = zickHomsy[3];
    const DragResult r = measureK(ref.phi, ref.K, 8, SolidCollision::bounceBackNonEquilibrium, 1.0,
                                  CollisionKind::trt, PartialWeighting::nobleTorczynski);
    const double err = r.K/ref.K - 1.0;
    std::printf("Zick & Homsy, TRT, Noble-Torczynski weighting, tau 1, phi 0.216: error %+.4f\n",
                err);
    EXPECT_LT(err, -0.1);
    EXPECT_GT(err, -0.5);
}

// The study: every tau x phi (8 cells per diameter) for BGK and TRT, both
// weightings, both solid operators, into the CSV named by FINES_ZICK_HOMSY_CSV
// (benchmarks/lbm/runZickHomsyStudy.sh runs it; minutes on one core)
TEST(ImmersedBoundary, DISABLED_ZickHomsyStudy)
{
    const char* path = std::getenv("FINES_ZICK_HOMSY_CSV");
    ASSERT_NE(path, nullptr) << "set FINES_ZICK_HOMSY_CSV to the CSV to write";
    std::FILE* out = std::fopen(path, "w");
    ASSERT_NE(out, nullptr) << path;
    std::fprintf(out, "collision,solidCollision,weighting,tau,phi,cellsPerDiameter,L,K_ZickHomsy,"
                      "K,error,steps\n");
    for (const CollisionKind ck : {CollisionKind::bgk, CollisionKind::trt})
        for (const SolidCollision op :
             {SolidCollision::bounceBackNonEquilibrium, SolidCollision::superposition})
            for (const PartialWeighting w :
                 {PartialWeighting::nobleTorczynski, PartialWeighting::fixedPermeability})
                for (const double tau : {0.6, 1.0, 1.5})
                    for (const ZickHomsy& ref : zickHomsy)
                    {
                        const DragResult r = measureK(ref.phi, ref.K, 8, op, tau, ck, w);
                        std::fprintf(out, "%s,%s,%s,%g,%.3f,8,%d,%g,%.6f,%.6f,%ld\n",
                                     ck == CollisionKind::trt ? "trt" : "bgk", name(op), name(w),
                                     tau, ref.phi, r.L, ref.K, r.K, r.K/ref.K - 1.0, r.steps);
                        std::fflush(out);
                    }
    std::fclose(out);
}

// The committed study: TRT with the fixed-permeability weighting and the
// bounce-back operator over tau 0.6-1.5 at phi 0.027-0.216 within 5%, and
// within the goal of 3% at tau 0.6; Noble and Torczynski's weighting low by
// more than 5% there; every row present
TEST(ImmersedBoundary, ZickHomsyStudyMeetsItsTolerances)
{
    const std::vector<std::string> records = csvRecords(FINES_ZICK_HOMSY_STUDY_CSV);
    ASSERT_FALSE(records.empty()) << FINES_ZICK_HOMSY_STUDY_CSV;
    std::vector<StudyRow> rows;
    for (const std::string& line : records)
    {
        std::istringstream f(line);
        StudyRow r;
        int cpd = 0, L = 0;
        double Kref = 0.0, K = 0.0;
        f >> r.collision >> r.op >> r.weighting >> r.tau >> r.phi >> cpd >> L >> Kref >> K >> r.error;
        ASSERT_TRUE(f) << line;
        rows.push_back(r);
    }
    EXPECT_EQ(rows.size(), 2u*2u*2u*3u*5u);
    int checked = 0;
    for (const StudyRow& r : rows)
    {
        if (r.collision != "trt" || r.op != "bounceBackNonEquilibrium" || r.phi > 0.3) continue;
        if (r.weighting == "fixedPermeability")
        {
            EXPECT_LT(std::abs(r.error), r.tau < 0.7 ? 0.03 : 0.05)
                << "tau " << r.tau << ", phi " << r.phi;
            ++checked;
        }
        else EXPECT_LT(r.error, -0.05) << "tau " << r.tau << ", phi " << r.phi;
    }
    EXPECT_EQ(checked, 12);
}

namespace
{

//- The placements and solid radii of the placement study
constexpr double placementShifts[] = {0.0, 0.25, 0.5};
struct PlacementSetting
{
    PartialWeighting weighting;
    double radiusOffset;
};
constexpr PlacementSetting placementSettings[] = {
    {PartialWeighting::fixedPermeability, 0.0},
    {PartialWeighting::nobleTorczynskiTau1, 0.0},
    {PartialWeighting::nobleTorczynskiTau1, 0.25}};

} // namespace

// The array's sphere moved against the lattice: the centre on a node, a
// quarter cell and half a cell along the diagonal, for TRT with the
// bounce-back operator, the fixed-permeability weighting and Noble and
// Torczynski's tau-1 cells (also with the cells' coverage a quarter cell
// wider than the sphere), tau 0.6-1.5, phi 0.027-0.216, into the CSV named
// by FINES_ZICK_HOMSY_PLACEMENT_CSV (benchmarks/lbm/runZickHomsyStudy.sh;
// two minutes on one core)
TEST(ImmersedBoundary, DISABLED_ZickHomsyPlacementStudy)
{
    const char* path = std::getenv("FINES_ZICK_HOMSY_PLACEMENT_CSV");
    ASSERT_NE(path, nullptr) << "set FINES_ZICK_HOMSY_PLACEMENT_CSV to the CSV to write";
    std::FILE* out = std::fopen(path, "w");
    ASSERT_NE(out, nullptr) << path;
    std::fprintf(out, "weighting,radiusOffset,tau,phi,shift,L,K_ZickHomsy,K,error,lateral,steps\n");
    for (const PlacementSetting& setting : placementSettings)
        for (const double tau : {0.6, 1.0, 1.5})
            for (const ZickHomsy& ref : zickHomsy)
            {
                if (ref.phi > 0.3) continue;
                for (const double shift : placementShifts)
                {
                    const DragResult r = measureK(
                        ref.phi, ref.K, 8, SolidCollision::bounceBackNonEquilibrium, tau,
                        CollisionKind::trt, setting.weighting, shift, setting.radiusOffset);
                    std::fprintf(out, "%s,%g,%g,%.3f,%g,%d,%g,%.6f,%.6f,%.2e,%ld\n",
                                 name(setting.weighting), setting.radiusOffset, tau, ref.phi,
                                 shift, r.L, ref.K, r.K, r.K/ref.K - 1.0, r.lateral, r.steps);
                    std::fflush(out);
                }
            }
    std::fclose(out);
}

// The committed placement study (benchmarks/lbm/zickHomsyPlacement.csv):
// - fixed permeability: within the goal of 3% at tau 0.6 wherever the
//   sphere sits (its cells' coverage moves by less than a point), but up to
//   5.2% off at tau 1 and 9.3% at 1.5: B = 1 from eps = 1/(1 + s(tau - 1/2))
//   (0.56 at tau 1, 0.38 at 1.5) turns the cells past that coverage solid, a
//   staircase that moves with the placement;
// - Noble and Torczynski's tau-1 cells: within 0.4 points over the
//   placements at every tau, low by 10-28% (a small sphere); their coverage
//   a quarter cell wider than the sphere: within 3.7% at tau 0.6 and 1 and
//   2.4% at 1.5 up to phi 0.125 (phi 0.216 at tau 1.5: -6.3%)
TEST(ImmersedBoundary, ZickHomsyPlacementStudyMeetsItsTolerances)
{
    const std::vector<std::string> records = csvRecords(FINES_ZICK_HOMSY_PLACEMENT_CSV);
    ASSERT_FALSE(records.empty()) << FINES_ZICK_HOMSY_PLACEMENT_CSV;
    struct Row
    {
        std::string weighting;
        double offset = 0.0, tau = 0.0, phi = 0.0, shift = 0.0, error = 0.0;
    };
    std::vector<Row> rows;
    for (const std::string& line : records)
    {
        std::istringstream f(line);
        Row r;
        int L = 0;
        double Kref = 0.0, K = 0.0;
        f >> r.weighting >> r.offset >> r.tau >> r.phi >> r.shift >> L >> Kref >> K >> r.error;
        ASSERT_TRUE(f) << line;
        rows.push_back(r);
    }
    ASSERT_EQ(rows.size(), std::size(placementSettings)*3u*4u*std::size(placementShifts));
    // The largest and smallest error over the placements of each setting, tau and phi
    std::map<std::tuple<std::string, double, double, double>, std::pair<double, double>> range;
    for (const Row& r : rows)
    {
        const auto it =
            range.try_emplace({r.weighting, r.offset, r.tau, r.phi}, r.error, r.error).first;
        it->second = {std::min(it->second.first, r.error), std::max(it->second.second, r.error)};
    }
    for (const auto& [key, minMax] : range)
    {
        const auto& [weighting, offset, tau, phi] = key;
        const auto [low, high] = minMax;
        const std::string where = weighting + " +" + std::to_string(offset) + " tau " +
                                  std::to_string(tau) + " phi " + std::to_string(phi);
        if (weighting == "fixedPermeability")
        {
            const double bound = tau < 0.7 ? 0.03 : (tau < 1.2 ? 0.06 : 0.10);
            EXPECT_LT(std::max(-low, high), bound) << where;
            if (tau < 0.7)
            {
                EXPECT_LT(high - low, 0.01) << where;
            }
        }
        else if (offset == 0.0)
        {
            EXPECT_LT(high, -0.05) << where;
            EXPECT_LT(high - low, 0.01) << where;
        }
        else
        {
            EXPECT_LT(std::max(-low, high), tau < 1.2 || phi < 0.2 ? 0.04 : 0.07) << where;
        }
    }
    EXPECT_EQ(range.size(), std::size(placementSettings)*3u*4u);
}
