// The implicit lubrication (dem/implicitLubrication.h): at steps far above
// the explicit dashpot's stability limit 2 m / c, a sphere driven towards a wall
// and two spheres driven together creep as the quasi-steady balance of the
// driving force with eq (23) says, t(h) = (6 pi mu a*^2 / F) (ln(h0/h) - (h0 -
// h)/h_N) in closed form; the corrected law's coupled sliding and turning at a
// wall reaches the velocities its own resistance matrix gives; momentum is
// kept, energy only falls; the step bound is eq (14)'s alone; a restart
// continues bit for bit.
#include "dem/demSystem.h"

#include "colloid/constants.h"
#include "colloid/lubrication.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace fines::dem;
using fines::colloid::constants::pi;

namespace
{

constexpr double a = 2e-6;
constexpr double rho = 2650.0;
constexpr double mu = 1e-3;
// Eq (23) as the detachment uses it: h_min 20 nm, h_N one cell of 8 per diameter
constexpr double hMin = 0.01 * a;
constexpr double hN = 0.5e-6;

LubricationLaw paperLaw(bool implicit)
{
    LubricationLaw law;
    law.parameters = {mu, hMin, hN};
    law.implicit = implicit;
    return law;
}

double mass() { return rho * 4.0 / 3.0 * pi * a * a * a; }

//- Eq (23)'s dashpot [kg/s] at gap h for the reduced radius aStar
double damping(double aStar, double h) { return 6.0 * pi * mu * aStar * aStar * (1.0 / h - 1.0 / hN); }

//- The quasi-steady time [s] to close a gap from h0 to h under force F
double creepTime(double aStar, double F, double h0, double h)
{
    return 6.0 * pi * mu * aStar * aStar / F * (std::log(h0 / h) - (h0 - h) / hN);
}

Box wallBelow()
{
    Box box;
    box.hi = Vector3(20e-6, 20e-6, 20e-6);
    box.boundary = {Boundary::periodic, Boundary::periodic, Boundary::wall};
    return box;
}

//- A sphere at gap h0 above the lower wall, pushed down by F [N]; the gap
//  after steps of dt
double gapAfter(bool implicit, double F, double h0, double dt, int steps)
{
    ForceLaws laws;
    laws.lubrication = paperLaw(implicit);
    DemSystem system(wallBelow(), laws, true, 0.25 * a);
    ParticleSpec sphere{1, a, rho, Vector3(10e-6, 10e-6, a + h0)};
    sphere.appliedForce = Vector3(0, 0, -F);
    system.addParticle(sphere);
    for (int k = 0; k < steps; ++k) system.step(dt);
    return system.particles().position[0].z() - a;
}

} // namespace

TEST(ImplicitLubrication, SphereCreepsTowardsAWallAsEquation23Balances)
{
    const double F = 1e-10, h0 = 0.2e-6;
    // 2e-6 s is 2.5 times 2 m / c at the start gap and 8 times at the end
    const double dt = 2e-6;
    const int steps = 400;
    ASSERT_GT(dt, 2.0 * mass() / damping(a, h0));
    const double h = gapAfter(true, F, h0, dt, steps);
    ASSERT_LT(h, 0.3 * h0) << "the sphere must close most of the gap";
    ASSERT_GT(dt, 2.0 * mass() / damping(a, h) * 5.0);
    // The quasi-steady creep of eq (23): 1% would catch a factor of two in
    // the dashpot or a lost force
    EXPECT_NEAR(creepTime(a, F, h0, h) / (dt * steps), 1.0, 0.01);
    // The explicit step at a tenth of the end gap's limit agrees
    const double hExplicit = gapAfter(false, F, h0, 2e-8, 100 * steps);
    EXPECT_NEAR(h / hExplicit, 1.0, 0.005);
}

TEST(ImplicitLubrication, ExplicitDashpotAtTheSameStepFails)
{
    // The same run with the explicit dashpot: the step is far above its
    // limit, and the run stops (energy ledger or the wall)
    EXPECT_THROW(gapAfter(false, 1e-10, 0.2e-6, 2e-6, 400), SimulationError);
}

TEST(ImplicitLubrication, TwoSpheresDrivenTogetherKeepTheirMomentum)
{
    Box box;
    box.hi = Vector3(40e-6, 20e-6, 20e-6);
    ForceLaws laws;
    laws.lubrication = paperLaw(true);
    DemSystem system(box, laws, true, 0.25 * a);
    const double F = 1e-10, h0 = 0.2e-6;
    ParticleSpec left{1, a, rho, Vector3(10e-6, 10e-6, 10e-6)};
    ParticleSpec right{2, a, rho, Vector3(10e-6 + 2 * a + h0, 10e-6, 10e-6)};
    left.appliedForce = Vector3(F, 0, 0);
    right.appliedForce = Vector3(-F, 0, 0);
    system.addParticle(left);
    system.addParticle(right);
    const double dt = 2e-6;
    const int steps = 120;
    ASSERT_GT(dt, 2.0 * mass() / 2.0 / damping(0.5 * a, h0))
        << "the step must exceed the pair's explicit limit (reduced mass m/2)";
    for (int k = 0; k < steps; ++k) system.step(dt);
    const Particles& P = system.particles();
    const double h = P.position[1].x() - P.position[0].x() - 2 * a;
    ASSERT_LT(h, 0.5 * h0);
    // Eq (23) with the reduced radius a/2: each sphere's force balances the
    // pair's dashpot at the approach speed
    EXPECT_NEAR(creepTime(0.5 * a, F, h0, h) / (dt * steps), 1.0, 0.01);
    EXPECT_LT((P.velocity[0] + P.velocity[1]).norm(), 1e-9 * P.velocity[0].norm());
    // The record is the force at the step's end: it balances the drive
    EXPECT_NEAR(P.lubricationForce[0].x() / -F, 1.0, 0.01);
}

TEST(ImplicitLubrication, CorrectedSlidingAndTurningReachTheLawsSteadyMotion)
{
    // The corrected law at a wall couples sliding with turning; a tangential
    // force on a sphere free to turn settles at R (u, omega) = (F, 0), R the
    // law's own resistance, evaluated here column by column
    LubricationLaw law;
    law.parameters = {mu, hMin, 2.0 / 3.0 * 0.5e-6};
    law.setCorrected({2.0 / 3.0, 0.5}, 0.5e-6);
    law.implicit = true;
    ForceLaws laws;
    laws.lubrication = law;
    DemSystem system(wallBelow(), laws, false, 0.25 * a);
    const double h = 0.02 * a, F = 1e-12;
    ParticleSpec sphere{1, a, rho, Vector3(10e-6, 10e-6, a + h)};
    sphere.appliedForce = Vector3(F, 0, 0);
    system.addParticle(sphere);

    const Vector3 n(0, 0, -1);
    const auto column = [&](const Vector3& u, const Vector3& w) {
        return fines::colloid::correctedLubricationSphereWall(law.corrected(), a, h, n, {u, w},
                                                              Vector3::Zero());
    };
    const auto byU = column(Vector3::UnitX(), Vector3::Zero());
    const auto byW = column(Vector3::Zero(), Vector3::UnitY());
    Eigen::Matrix2d R;
    R << -byU.force.x(), -byW.force.x(), -byU.torque.y(), -byW.torque.y();
    const Eigen::Vector2d expected = R.lu().solve(Eigen::Vector2d(F, 0.0));
    ASSERT_GT(expected(0), 0.0);
    ASSERT_NE(expected(1), 0.0) << "the test needs the coupling to turn the sphere";

    // Steps of 4 times m / c_t and 20 times I / c_r of this gap
    const double dt = 2e-5;
    ASSERT_GT(dt, 2.0 * mass() / R(0, 0));
    ASSERT_GT(dt, 2.0 * 0.4 * mass() * a * a / R(1, 1));
    for (int k = 0; k < 200; ++k) system.step(dt);
    const Particles& P = system.particles();
    EXPECT_NEAR(P.velocity[0].x() / expected(0), 1.0, 1e-6);
    EXPECT_NEAR(P.angularVelocity[0].y() / expected(1), 1.0, 1e-6);
    EXPECT_NEAR(P.position[0].z() - a, h, 1e-12);
    EXPECT_NEAR(P.lubricationForce[0].x() / -F, 1.0, 1e-6);
}

TEST(ImplicitLubrication, KineticEnergyOnlyFalls)
{
    // A sphere shot at the wall and stopped by the lubrication alone, at
    // steps of 40 times the explicit limit at the start gap
    ForceLaws laws;
    laws.lubrication = paperLaw(true);
    DemSystem system(wallBelow(), laws, true, 0.25 * a);
    const double h0 = 0.3e-6;
    system.addParticle({1, a, rho, Vector3(10e-6, 10e-6, a + h0), Vector3(0, 0, -1e-2)});
    const double dt = 40.0 * 2.0 * mass() / damping(a, h0);
    double energy = system.kineticEnergy();
    for (int k = 0; k < 100; ++k)
    {
        system.step(dt);
        // (until it underflows: each half kick divides the speed by about 80)
        ASSERT_TRUE(system.kineticEnergy() < energy || energy == 0.0) << "step " << k;
        energy = system.kineticEnergy();
    }
    // Eq (23)'s impulse stops it after m v0 / c, 8.9 nm here (c nearly
    // constant over so short a path). A step far above m / c overshoots
    // that length by up to twice (its first half kick leaves v0 m / (c dt/2),
    // drifted over dt): nanometres, inertia the Stokes scenes do not need
    const double stop = mass() * 1e-2 / damping(a, h0);
    const double travel = h0 - (system.particles().position[0].z() - a);
    EXPECT_GT(travel / stop, 0.95);
    EXPECT_LT(travel / stop, 2.05);
}

TEST(ImplicitLubrication, SettlesOntoAContactAtEquation14sStep)
{
    // The step bound is eq (14)'s alone, five times the explicit lubrication's
    // here; pressed onto the wall through the lubrication, the sphere comes to
    // rest on its contact spring, the ledger's check passing all the way
    ForceLaws laws;
    laws.lubrication = paperLaw(true);
    laws.contact = ContactLaw{5e-2, 2.0 / 7.0 * 5e-2, 0.4, 0.5};
    DemSystem system(wallBelow(), laws, true, 0.25 * a);
    const double F = 1e-9;
    ParticleSpec sphere{1, a, rho, Vector3(10e-6, 10e-6, a + 0.1e-6)};
    sphere.appliedForce = Vector3(0, 0, -F);
    system.addParticle(sphere);
    EXPECT_EQ(system.lubricationStepBound(), std::numeric_limits<double>::infinity());
    EXPECT_EQ(system.timeStepBound(0.1), system.contactStepBound(0.1));
    EXPECT_NE(system.stepBoundText(0.1).find("eq (14)"), std::string::npos);
    const double dt = system.timeStepBound(0.1);
    ASSERT_GT(dt, 4.0 * mass() / damping(a, hMin));
    // Closing 0.1 um takes creepTime(a, F, 0.1 um, h_min) = 1.1e-4 s, the
    // spring's creep under the dashpot c(h_min) / k_n = 7.2e-5 s
    const int steps = int(std::ceil(1.2e-3 / dt));
    for (int k = 0; k < steps; ++k) system.step(dt);
    const Particles& P = system.particles();
    EXPECT_NEAR((a - P.position[0].z()) / (F / 5e-2), 1.0, 0.01) << "the contact's overlap F / k_n";
    EXPECT_LT(std::abs(P.velocity[0].z()), 1e-6);
}
