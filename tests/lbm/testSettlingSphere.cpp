// The LBM-DEM coupling (lbm/coupledSystem.h): the bookkeeping of a coupled
// step, and a sphere settling freely in a periodic box against the terminal
// velocity that Zick and Homsy's (1982) simple cubic array predicts.
#include "lbm/coupledSystem.h"
#include "lbm/fluidLattice.h"
#include "lbm/immersedBoundary.h"
#include "lbm/units.h"

#include "dem/demSystem.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

using namespace fines::lbm;
namespace dem = fines::dem;

namespace
{

constexpr double pi = 3.14159265358979323846;

LatticeUnits testUnits(double tau)
{
    return LatticeUnits::fromRelaxationTime(1e-6, 1e-6, tau, 1000.0);
}

Domain periodicBox(int n)
{
    Domain d;
    d.nx = d.ny = d.nz = n;
    return d;
}

dem::Box demBox(int n, const LatticeUnits& units)
{
    dem::Box b;
    b.lo = Eigen::Vector3d::Zero();
    b.hi = Eigen::Vector3d::Constant(n * units.dx);
    return b; // periodic on all axes
}

} // namespace

// One coupled step: the IB forces and torques (SI) land in externalForce /
// externalTorque of every particle, the fixed one included; eq (14) picks the
// smallest n with dt/n <= lambda sqrt(m/k_n); a user's n is used as given;
// time and step count follow the fluid's dt.
TEST(CoupledSystem, StepBookkeepingAndSubSteps)
{
    const LatticeUnits units = testUnits(1.0);
    const int L = 20;
    FluidLattice lattice(periodicBox(L), units.tau);
    lattice.initialiseUniform(1.0, {1e-3, 0.0, 0.0}); // a flow past the spheres
    ImmersedBoundary ib(lattice, units);

    dem::ForceLaws laws;
    dem::ContactLaw contact;
    contact.normalStiffness = 10.0; // N/m: eq (14) asks for about 11 sub-steps
    contact.tangentialStiffness = 10.0;
    laws.contact = contact;
    dem::DemSystem system(demBox(L, units), laws, false, 0.2 * units.dx);
    dem::ParticleSpec free, fixed;
    free.id = 1;
    free.radius = fixed.radius = 3.0 * units.dx;
    free.density = fixed.density = 2000.0;
    free.position = Eigen::Vector3d(5.0, 10.0, 10.0) * units.dx;
    fixed.id = 2;
    fixed.fixed = true;
    fixed.position = Eigen::Vector3d(14.0, 10.0, 10.0) * units.dx;
    system.addParticle(free);
    system.addParticle(fixed);

    const double lambda = 0.1;
    const double bound = system.timeStepBound(lambda);
    const int expected = int(std::ceil(units.dt / bound));
    ASSERT_GT(expected, 1) << "the case should need sub-steps";
    CoupledSystem coupled(lattice, ib, system, units, {0, lambda});
    EXPECT_EQ(coupled.subStepsFor(), expected);
    EXPECT_LE(units.dt / coupled.subStepsFor(), bound);
    EXPECT_GT(units.dt / (coupled.subStepsFor() - 1), bound);
    coupled.run(3);
    EXPECT_EQ(coupled.stepCount(), 3);
    EXPECT_EQ(coupled.lastSubSteps(), expected);
    EXPECT_DOUBLE_EQ(coupled.time(), 3 * units.dt);
    EXPECT_EQ(system.stepCount(), 3L * expected);
    EXPECT_NEAR(system.time(), 3 * units.dt, 1e-12 * units.dt);
    for (std::size_t p = 0; p < 2; ++p)
    {
        EXPECT_EQ(system.particles().externalForce[p], ib.forces()[p]);
        EXPECT_EQ(system.particles().externalTorque[p], ib.torques()[p]);
        EXPECT_GT(ib.forces()[p].x(), 0.0) << "dragged along the flow, particle " << p;
    }
    EXPECT_EQ(system.particles().velocity[1], Eigen::Vector3d::Zero()); // fixed stays

    CoupledSystem given(lattice, ib, system, units, {4, lambda});
    given.step();
    EXPECT_EQ(given.lastSubSteps(), 4);
    EXPECT_EQ(system.stepCount(), 3L * expected + 4);

    EXPECT_THROW(CoupledSystem(lattice, ib, system, units, {-1, lambda}),
                 std::invalid_argument);
    EXPECT_THROW(CoupledSystem(lattice, ib, system, testUnits(0.6)),
                 std::invalid_argument);
}

// eq (14) asking for more sub-steps than an int holds (a contact far too stiff
// for the particle's mass: lambda sqrt(m / k_n) about 1e-24 s against a fluid
// step of about 1e-7 s) is a std::range_error of the step, which counts no
// step, rather than a wrapped count: lbmDem refuses such a scene at start-up
// and stops a run that meets it as a failure, from the last good state
TEST(CoupledSystem, SubStepsPastAnIntAreARangeError)
{
    const LatticeUnits units = testUnits(1.0);
    const int L = 10;
    FluidLattice lattice(periodicBox(L), units.tau);
    lattice.initialiseUniform(1.0, {0.0, 0.0, 0.0});
    ImmersedBoundary ib(lattice, units);
    dem::ForceLaws laws;
    dem::ContactLaw contact;
    contact.normalStiffness = 1e30;
    contact.tangentialStiffness = 1e30;
    laws.contact = contact;
    dem::DemSystem system(demBox(L, units), laws, false, 0.2 * units.dx);
    dem::ParticleSpec free;
    free.id = 1;
    free.radius = 2.0 * units.dx;
    free.density = 2000.0;
    free.position = Eigen::Vector3d::Constant(5.0) * units.dx;
    system.addParticle(free);
    CoupledSystem coupled(lattice, ib, system, units, {0, 0.1});
    EXPECT_THROW(coupled.subStepsFor(), std::range_error);
    EXPECT_THROW(coupled.step(), std::range_error);
    EXPECT_EQ(coupled.stepCount(), 0);
    EXPECT_EQ(system.stepCount(), 0);
}

// A free sphere released from rest in quiescent fluid in a periodic box.
//
// The sphere and its periodic images form a simple cubic array of solid
// fraction phi. Gravity acts on the sphere only, as the DEM's gravity law; to
// keep the total momentum of the box from growing, the fluid gets a uniform
// body force that balances it (Ladd 1994, J. Fluid Mech. 271, 285): the
// force density -W/L^3, W = (rho_p - rho_f) V g the sphere's buoyant weight.
// That body force is the mean (periodic) pressure gradient of a sedimenting
// suspension, G = W/L^3, which acts on the whole box, the sphere's volume
// included: the sphere feels it as an extra buoyancy G V = phi W, so its net
// driving force is W (1 - phi) = (rho_p - rho_susp) V g with rho_susp =
// rho_f + phi (rho_p - rho_f) the suspension's density. On the lattice the body
// force on a partially saturated cell is weighted by (1 - B_n) (eq (20)), so
// the fluid receives -W (1 - phi_B), phi_B = sum_n B_n / L^3, and the sphere's
// gravity law uses fluidDensity = rho_f + phi_B (rho_p - rho_f). As the sphere
// crosses the lattice sum_n B_n changes a little (0.4% over the run), so after
// each step the fluid's force density is reset to -W (1 - phi_B,0) / (L^3 -
// sum_n B_n): the total momentum (lattice plus sphere, less the F/2 per cell
// of Guo's velocity) then stays below 1e-5 of m_p V_p (checked; without the
// reset it drifts to 5% of m_p V_p over 12000 steps, U_rel unchanged). In the
// sphere's frame the system is the Zick and Homsy test of
// testImmersedBoundary.cpp with pressure gradient G = W/L^3 (that test drives
// the fluid the same way and measures K = G L^3/(6 pi mu a U)).
//
// Which velocity is superficial: Zick and Homsy's U is the volumetric flux
// through the array, solid included, in the frame of the fixed spheres. In the
// lab frame the flux is q = (1/L^3) (integral of the fluid velocity + V_p
// times the sphere's volume); on the lattice it is the mean velocity over all
// cells (the cells inside the sphere move with it), as in the Zick and Homsy
// test. In the sphere's frame the flux is q - V_p, so at steady state
//     W = G L^3 = 6 pi mu a K(phi) U_rel,   U_rel = V_p - q.
// The total momentum is zero, so q = -(rho_p/rho_f) phi V_p (the backflow),
// not zero: U_rel, not V_p, is what K predicts. (In the frame of zero
// volumetric flux the sphere's velocity is U_rel: the settling velocity.)
//
// Case: 8 cells per diameter, phi = 0.064 (L = 16, the radius set to give phi
// exactly, K = 2.810), tau = 0.55 (where the IB drag is within 4% of Zick and
// Homsy's, testImmersedBoundary.cpp), rho_p/rho_f = 2, g set for
// U_rel = 1e-4 dx/dt (Re = 2 a U / nu = 0.048). Particle relaxation time
// rho_p d^2/(18 mu) = 420 steps. Run until U_rel changes by less than 1e-5 of
// itself per 200 steps, three times in a row. Acceptance 5%. The paper's
// tau = 1 is reported, not asserted.
namespace
{

struct SettlingResult
{
    double Urel = 0.0;     // measured, lattice units
    double Upred = 0.0;    // Zick & Homsy
    double Vp = 0.0;       // sphere velocity (lattice units)
    double q = 0.0;        // volumetric flux (lattice units)
    double momentum = 0.0; // |total momentum| / (m_p V_p)
    double Re = 0.0;
    double relaxation = 0.0; // rho_p d^2 / (18 mu), steps
    double gSI = 0.0;
    long steps = 0;
    double seconds = 0.0;
};

SettlingResult settle(double tau)
{
    const auto start = std::chrono::steady_clock::now();
    const double phi = 0.064, K = 2.810, densityRatio = 2.0, target = 1e-4;
    const LatticeUnits units = testUnits(tau);
    const int L = 16;
    const double L3 = double(L) * L * L;
    const double a = L * std::cbrt(3.0 * phi / (4.0 * pi)); // cells
    const double volume = 4.0 / 3.0 * pi * a * a * a;       // cells^3
    const double mu = units.latticeViscosity();             // lattice density 1
    const double W = 6.0 * pi * mu * a * K * target;        // lattice force
    const double gLattice = W / ((densityRatio - 1.0) * volume);

    FluidLattice lattice(periodicBox(L), units.tau);
    lattice.initialiseUniform(1.0, {0.0, 0.0, 0.0});
    ImmersedBoundary ib(lattice, units);
    dem::ParticleSpec spec;
    spec.id = 1;
    spec.radius = a * units.dx;
    spec.density = densityRatio * units.rho;
    spec.position = Eigen::Vector3d::Constant(0.5 * L * units.dx);
    ImmersedSphere s;
    s.centre = spec.position;
    s.radius = spec.radius;
    ib.update({s});
    const double phiB = ib.totalWeight() / L3;

    // Fluid: the force density -W/L^3 (lattice units), against gravity (-z)
    double fluidForce = W / L3;
    lattice.setForceDensity({0.0, 0.0, fluidForce});
    dem::ForceLaws laws;
    dem::GravityLaw gravity;
    gravity.acceleration = Eigen::Vector3d(0.0, 0.0, -units.accelerationToSI(gLattice));
    gravity.fluidDensity = units.rho * (1.0 + phiB * (densityRatio - 1.0));
    laws.gravity = gravity;
    dem::DemSystem system(demBox(L, units), laws, false, 0.2 * units.dx);
    system.addParticle(spec);
    CoupledSystem coupled(lattice, ib, system, units);

    SettlingResult r;
    r.Upred = target;
    r.gSI = -gravity.acceleration.z();
    r.relaxation = densityRatio * 4.0 * a * a / (18.0 * mu);
    const double mp = densityRatio * volume; // lattice mass
    auto measure = [&](double& Vp, double& q, double& P)
    {
        Vp = units.velocityToLattice(system.particles().velocity[0].z());
        const MacroscopicFields f = lattice.fields();
        double j = 0.0, m = 0.0;
        for (std::size_t n = 0; n < f.rho.size(); ++n)
        {
            j += f.rho[n] * f.u[n][2];
            m += f.rho[n];
        }
        q = j / m;
        P = j - 0.5 * L3 * fluidForce + mp * Vp; // fields() adds F/2 per cell (Guo)
        return Vp - q;
    };
    const int chunk = 200;
    double U = 0.0, previous = 0.0, Vp = 0.0, q = 0.0, P = 0.0;
    int quiet = 0;
    while (coupled.stepCount() < 40000 && quiet < 3)
    {
        for (int k = 0; k < chunk; ++k)
        {
            coupled.step();
            // Balance the sphere's net gravity exactly for the next step
            fluidForce = W * (1.0 - phiB) / (L3 - ib.totalWeight());
            lattice.setForceDensity({0.0, 0.0, fluidForce});
        }
        U = -measure(Vp, q, P);
        quiet = std::abs(U - previous) < 1e-5 * std::abs(U) ? quiet + 1 : 0;
        previous = U;
    }
    r.Urel = U;
    r.Vp = -Vp;
    r.q = -q;
    r.momentum = std::abs(P) / (mp * std::abs(Vp));
    r.Re = 2.0 * a * U / units.latticeViscosity();
    r.steps = long(coupled.stepCount());
    r.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(coupled.lastSubSteps(), 1); // no contact law: no bound
    EXPECT_NEAR(coupled.time(), r.steps * units.dt, 1e-9 * r.steps * units.dt);
    return r;
}

void report(const char* key, double tau, const SettlingResult& r)
{
    const double err = r.Urel / r.Upred - 1.0;
    std::printf(
        "settling sphere, tau = %g, 8 cells per diameter, phi = 0.064: U_rel = %.5e "
        "(V_p %.5e, flux q %.5e) dx/dt, Zick & Homsy %.5e, error %+.4f; Re %.3f, "
        "relaxation %.0f steps, g = %.3e m/s^2, momentum %.1e of m_p V_p, %ld steps, "
        "%.1f s\n",
        tau, r.Urel, r.Vp, r.q, r.Upred, err, r.Re, r.relaxation, r.gSI, r.momentum,
        r.steps, r.seconds);
    ::testing::Test::RecordProperty(std::string(key) + "_Urel_over_ZickHomsy",
                                    std::to_string(r.Urel / r.Upred));
}

} // namespace

TEST(CoupledSystem, SettlingSphereTerminalVelocity)
{
    const SettlingResult r = settle(0.55);
    report("tau0.55", 0.55, r);
    EXPECT_LT(r.Re, 0.1);
    EXPECT_LT(r.steps, 40000) << "no steady state";
    EXPECT_GT(r.steps, 10.0 * r.relaxation);
    // No momentum source: the total stays zero (so q = -(rho_p/rho_f) phi V_p)
    EXPECT_LT(r.momentum, 1e-4);
    EXPECT_NEAR(r.Urel / r.Upred, 1.0, 0.05);
}

// The paper's tau = 1: reported only (the IB drag there is low by 11-29% at 8
// cells per diameter, so the sphere settles too fast)
TEST(CoupledSystem, SettlingSpherePaperTau)
{
    const SettlingResult r = settle(1.0);
    report("tau1", 1.0, r);
    EXPECT_LT(r.steps, 40000) << "no steady state";
    EXPECT_GT(r.Urel, 0.0);
}

// The driving pressure gradient on the particles' volume (CouplingOptions::
// drivingForceDensity): a fixed sphere in a periodic box, the fluid driven by
// a body force g. In a real pressure gradient -grad p = rho g the force per
// sphere of the periodic array is rho g L^3 (Zick and Homsy's force balance);
// the IB force alone is the share of the fluid, rho g (L^3 - sum B_n), so the
// coupled force must be IB + rho g V_p and reach rho g L^3 at steady state
// (within the 1% by which sum B_n differs from V_p at 8 cells per diameter).
TEST(CoupledSystem, DrivingPressureGradientActsOnParticleVolume)
{
    const LatticeUnits units = testUnits(1.0);
    const int L = 16;
    FluidLattice lattice(periodicBox(L), units.tau);
    const double g = 50.0; // m/s^2
    lattice.setAcceleration({units.accelerationToLattice(g), 0.0, 0.0});
    lattice.initialiseUniform(1.0, {0.0, 0.0, 0.0});
    ImmersedBoundary ib(lattice, units);

    dem::DemSystem system(demBox(L, units), dem::ForceLaws{}, false, 0.2 * units.dx);
    dem::ParticleSpec sphere;
    sphere.radius = 4.0 * units.dx;
    sphere.density = 2650.0;
    sphere.fixed = true;
    sphere.position = Eigen::Vector3d::Constant(0.5 * L * units.dx);
    system.addParticle(sphere);

    CouplingOptions options;
    options.drivingForceDensity = Eigen::Vector3d(units.rho * g, 0.0, 0.0);
    CoupledSystem coupled(lattice, ib, system, units, options);
    const double volume = 4.0 / 3.0 * pi * std::pow(sphere.radius, 3);
    double previous = 0.0;
    for (int chunk = 0; chunk < 200; ++chunk)
    {
        coupled.run(100);
        const double F = system.particles().externalForce[0].x();
        if (std::abs(F - previous) < 1e-6 * std::abs(F)) break;
        previous = F;
    }
    const Eigen::Vector3d& F = system.particles().externalForce[0];
    EXPECT_NEAR(F.x(), ib.forces()[0].x() + units.rho * g * volume, 1e-12 * F.x());
    const double boxForce = units.rho * g * std::pow(L * units.dx, 3);
    EXPECT_NEAR(F.x() / boxForce, 1.0, 0.01)
        << "IB share " << ib.forces()[0].x() / boxForce << ", volume share "
        << units.rho * g * volume / boxForce;
    EXPECT_LT(std::abs(F.y()), 1e-6 * F.x());
}
