// The corrected lubrication (src/colloid/lubrication.h) as the DEM applies it:
// the law's forces and torques reach the particles, with the signs that make
// sliding spheres decelerate and spinning spheres slow down, against resting
// and moving walls; rotation locked; the step bound; the restart check.
#include "dem/demSystem.h"

#include "colloid/lubrication.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

using namespace fines::dem;
using namespace fines::colloid;

namespace
{

constexpr double r = 2e-6;
constexpr double rho = 2650.0;
// 8 cells per diameter: cut-offs 2/3 cell (0.33 um) normal and 1/2 cell tangential
constexpr double cell = 0.5e-6;
constexpr double gap = 0.02 * r;

LubricationLaw correctedLaw()
{
    LubricationLaw law;
    law.parameters = {1e-3, 0.01 * r, 2.0 / 3.0 * cell};
    law.model = LubricationLaw::Model::corrected;
    law.cells.normalCutoff = 2.0 / 3.0;
    law.cells.tangentialCutoff = 0.5;
    law.cellSize = cell;
    return law;
}

ForceLaws lubricationOnly()
{
    ForceLaws laws;
    laws.lubrication = correctedLaw();
    return laws;
}

Box channel()
{
    Box box;
    box.hi = Vector3(20e-6, 20e-6, 20e-6);
    box.boundary = {Boundary::periodic, Boundary::periodic, Boundary::wall};
    return box;
}

//- Steps of a tenth of the system's bound
void run(DemSystem& system, int steps)
{
    const double dt = 0.1 * system.timeStepBound(0.1);
    ASSERT_TRUE(std::isfinite(dt));
    for (int k = 0; k < steps; ++k) system.step(dt);
}

} // namespace

TEST(CorrectedLubricationDem, SlidingSpheresGetTheLawAndDecelerate)
{
    DemSystem system(channel(), lubricationOnly(), false, 0.2 * r);
    const double v = 1e-4;
    const Vector3 c1(5e-6, 10e-6, 10e-6), n(1, 0, 0);
    system.addParticle({1, r, rho, c1, {0, v, 0}});
    system.addParticle({2, 1.5 * r, rho, c1 + (2.5 * r + gap) * n, {0, -v, 0}});
    system.prepare();
    const ForceTorque expected = correctedLubricationSphereSphere(
        correctedLaw().corrected(), r, 1.5 * r, gap, n, {{0, v, 0}, Vector3::Zero()},
        {{0, -v, 0}, Vector3::Zero()});
    const auto& f = system.particles().lubricationForce;
    ASSERT_LT(expected.force.y(), 0.0) << "opposes the sliding of 1 (+y) past 2 (-y)";
    EXPECT_NEAR((f[0] - expected.force).norm(), 0.0, 1e-12 * expected.force.norm());
    EXPECT_NEAR((f[1] + f[0]).norm(), 0.0, 1e-12 * expected.force.norm());

    run(system, 200);
    const auto& P = system.particles();
    const double sliding = (P.velocity[0] - P.velocity[1]).y();
    EXPECT_GT(sliding, 0.0);
    EXPECT_LT(sliding, 0.99 * 2.0 * v) << "the sliding decelerates";
    // Each gap surface is dragged back: both spheres turn about -z
    EXPECT_LT(P.angularVelocity[0].z(), 0.0);
    EXPECT_LT(P.angularVelocity[1].z(), 0.0);
    // momentum is kept: equal and opposite forces (masses 1 : 3.375)
    const double m1 = P.mass[0], m2 = P.mass[1];
    EXPECT_NEAR(m1 * P.velocity[0].y() + m2 * P.velocity[1].y(), (m1 - m2) * v,
                1e-9 * m2 * v);
}

TEST(CorrectedLubricationDem, SpinningSphereAtAWallSlowsAndIsPushedForward)
{
    DemSystem system(channel(), lubricationOnly(), false, 0.2 * r);
    const double w = 100.0; // about +y: the rolling sense for +x on the floor
    system.addParticle({1, r, rho, {10e-6, 10e-6, r + gap}, Vector3::Zero(), {0, w, 0}});
    system.prepare();
    const ForceTorque expected = correctedLubricationSphereWall(
        correctedLaw().corrected(), r, gap, {0, 0, -1}, {Vector3::Zero(), {0, w, 0}},
        Vector3::Zero());
    EXPECT_NEAR((system.particles().lubricationForce[0] - expected.force).norm(), 0.0,
                1e-12 * expected.force.norm());
    EXPECT_GT(expected.force.x(), 0.0);
    run(system, 200);
    const auto& P = system.particles();
    EXPECT_GT(P.angularVelocity[0].y(), 0.0);
    EXPECT_LT(P.angularVelocity[0].y(), 0.99 * w) << "the spin slows";
    EXPECT_GT(P.velocity[0].x(), 0.0) << "the floor pushes the facing surface forward";
}

TEST(CorrectedLubricationDem, MovingWallDragsARestingSphereAlong)
{
    Box box = channel();
    box.wallVelocity[4] = Vector3(1e-4, 0, 0); // the floor slides at +x
    DemSystem system(box, lubricationOnly(), false, 0.2 * r);
    system.addParticle({1, r, rho, {10e-6, 10e-6, r + gap}});
    system.prepare();
    EXPECT_GT(system.particles().lubricationForce[0].x(), 0.0);
    run(system, 200);
    const auto& P = system.particles();
    EXPECT_GT(P.velocity[0].x(), 0.0);
    EXPECT_LT(P.velocity[0].x(), 1e-4);
    // the floor drags the facing surface forward: it turns about -y
    EXPECT_LT(P.angularVelocity[0].y(), 0.0);
}

TEST(CorrectedLubricationDem, LockedRotationKeepsTheForceAndDropsTheTorque)
{
    DemSystem system(channel(), lubricationOnly(), true, 0.2 * r);
    const double v = 1e-4;
    system.addParticle({1, r, rho, {10e-6, 10e-6, r + gap}, {v, 0, 0}, {0, 100.0, 0}});
    run(system, 200);
    const auto& P = system.particles();
    EXPECT_EQ(P.angularVelocity[0], Vector3::Zero());
    EXPECT_GT(P.velocity[0].x(), 0.0);
    EXPECT_LT(P.velocity[0].x(), 0.99 * v) << "the sliding decelerates";
}

TEST(CorrectedLubricationDem, StepBoundTakesTheStiffestDashpot)
{
    // The normal part off: the tangential dashpots at h_min set the bound,
    // the spin's tighter than the translation's unless rotation is locked
    ForceLaws laws = lubricationOnly();
    laws.lubrication->cells.normalCutoff = 0.0;
    const CorrectedLubricationParameters c = laws.lubrication->corrected();
    const double mass = rho * 4.0 / 3.0 * 3.141592653589793 * r * r * r;
    const CorrectedLubricationCoefficients pair = correctedLubricationCoefficients(c, r, r);
    const CorrectedLubricationCoefficients wall =
        correctedLubricationCoefficients(c, r, std::numeric_limits<double>::infinity());
    ASSERT_EQ(pair.normal + wall.normal, 0.0);
    const double translation = mass / (12.0 * pair.tangential + wall.tangential);
    const double spin = 0.4 * mass * r * r / (12.0 * pair.rotational + wall.rotational);
    ASSERT_LT(spin, translation);
    for (const bool locked : {false, true})
    {
        DemSystem system(channel(), laws, locked, 0.2 * r);
        system.addParticle({1, r, rho, {10e-6, 10e-6, 10e-6}});
        const double expected = locked ? translation : spin;
        EXPECT_NEAR(system.lubricationStepBound(), expected, 1e-12 * expected)
            << "locked " << locked;
    }
    // With the normal part on, its dashpot at h_min is the stiffest here
    DemSystem normal(channel(), lubricationOnly(), true, 0.2 * r);
    normal.addParticle({1, r, rho, {10e-6, 10e-6, 10e-6}});
    const CorrectedLubricationParameters on = correctedLaw().corrected();
    const double c12 = correctedLubricationCoefficients(on, r, r).normal;
    const double cWall =
        correctedLubricationCoefficients(on, r, std::numeric_limits<double>::infinity()).normal;
    EXPECT_NEAR(normal.lubricationStepBound(), mass / (12.0 * c12 + cWall),
                1e-12 * mass / (12.0 * c12 + cWall));
}

TEST(CorrectedLubricationDem, RestartNamesTheLubricationModel)
{
    DemSystem corrected(channel(), lubricationOnly(), false, 0.2 * r);
    corrected.addParticle({1, r, rho, {10e-6, 10e-6, 10e-6}});
    std::stringstream state;
    corrected.writeState(state);

    ForceLaws paperLaws;
    paperLaws.lubrication = LubricationLaw{correctedLaw().parameters};
    DemSystem paper(channel(), paperLaws, false, 0.2 * r);
    paper.addParticle({1, r, rho, {10e-6, 10e-6, 10e-6}});
    try
    {
        paper.readState(state);
        FAIL() << "a corrected model's state read into eq (23)'s system";
    }
    catch (const std::runtime_error& e)
    {
        EXPECT_NE(std::string(e.what()).find("laws.lubrication.model"), std::string::npos)
            << e.what();
    }
}
