// Normal lubrication force, eq (23) of the project paper.
#include "colloid/constants.h"
#include "colloid/lubrication.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fines::colloid;

namespace
{
constexpr double mu = 1e-3;     // water, Pa s
constexpr double a = 2e-6;
constexpr double pi = constants::pi;

LubricationParameters farRange()
{
    // h_N far away and no inner cut-off: the bare leading-order lubrication law
    return {mu, 0.0, 1e3};
}
}

TEST(Lubrication, EqualSpheresMatchReynoldsLubrication)
{
    // Two equal spheres approaching at gap h: F = 3/2 pi mu a^2 v / h
    // (Kim & Karrila 1991, ch. 9; the leading term of the squeeze-film force)
    for (double h : {1e-8, 1e-7, 4e-7})
    {
        const double v = 1e-4;
        const double expected = 1.5*pi*mu*a*a*v/h;
        EXPECT_NEAR(lubricationForceSphereSphere(farRange(), a, a, h, v), expected,
                    1e-6*expected);
    }
}

TEST(Lubrication, SpherePlateMatchesBrenner)
{
    // A sphere approaching a plane: F = 6 pi mu a^2 v / h (Brenner 1961,
    // Cox & Brenner 1967, leading order in h/a)
    const double h = 5e-8;
    const double v = 2e-5;
    const double expected = 6.0*pi*mu*a*a*v/h;
    EXPECT_NEAR(lubricationForceSpherePlate(farRange(), a, h, v), expected,
                1e-6*expected);
}

TEST(Lubrication, ZeroAtAndBeyondOuterRange)
{
    const LubricationParameters p{mu, 0.01*a, 0.25*a};
    for (double h : {p.outerRange, 1.0001*p.outerRange, 3.0*p.outerRange})
    {
        EXPECT_EQ(lubricationForceSphereSphere(p, a, a, h, 1e-3), 0.0);
        EXPECT_EQ(lubricationForceSpherePlate(p, a, h, 1e-3), 0.0);
    }
    // and continuous there: it vanishes as h -> h_N from below
    const double justInside = lubricationForceSphereSphere(p, a, a, 0.999999*p.outerRange, 1e-3);
    const double deepInside = lubricationForceSphereSphere(p, a, a, 0.5*p.outerRange, 1e-3);
    EXPECT_GT(justInside, 0.0);
    EXPECT_LT(justInside, 1e-5*deepInside);
}

TEST(Lubrication, InnerCutoffKeepsItFinite)
{
    const LubricationParameters p{mu, 0.01*a, 0.25*a};
    const double atCutoff = lubricationForceSphereSphere(p, a, a, p.innerCutoff, 1e-3);
    EXPECT_TRUE(std::isfinite(atCutoff));
    for (double h : {0.5*p.innerCutoff, 0.0, -0.01*a})
    {
        EXPECT_EQ(lubricationForceSphereSphere(p, a, a, h, 1e-3), atCutoff);
    }
    const double expected = 6.0*pi*mu*std::pow(a*a/(2*a), 2)
                           *(1.0/p.innerCutoff - 1.0/p.outerRange)*1e-3;
    EXPECT_NEAR(atCutoff, expected, 1e-12*expected);
}

TEST(Lubrication, ResistsApproachAndSeparation)
{
    const LubricationParameters p{mu, 0.01*a, 0.25*a};
    EXPECT_GT(lubricationForceSphereSphere(p, a, a, 0.1*a, 1e-3), 0.0);
    EXPECT_LT(lubricationForceSphereSphere(p, a, a, 0.1*a, -1e-3), 0.0);
    EXPECT_EQ(lubricationForceSphereSphere(p, a, a, 0.1*a, 0.0), 0.0);
}

TEST(Lubrication, UnequalSpheresUseReducedRadius)
{
    // Reduced radius a1 a2 / (a1 + a2); against a plate it becomes a1
    const LubricationParameters p = farRange();
    const double h = 1e-7, v = 1e-4;
    const double a2 = 3.0*a;
    const double reduced = a*a2/(a + a2);
    EXPECT_NEAR(lubricationForceSphereSphere(p, a, a2, h, v),
                6.0*pi*mu*reduced*reduced*(1.0/h - 1.0/p.outerRange)*v,
                1e-12*6.0*pi*mu*reduced*reduced/h*v);
    EXPECT_NEAR(lubricationForceSphereSphere(p, a, 1e8*a, h, v),
                lubricationForceSpherePlate(p, a, h, v),
                1e-6*lubricationForceSpherePlate(p, a, h, v));
}

// ---- The corrected lubrication, resolved part removed (src/colloid/lubrication.h)
//
// Reference values: Goldman, Cox & Brenner (1967, Chem. Eng. Sci. 22, 637),
// the leading terms in the gap h of a sphere of radius a beside a plane wall:
//   translating at U parallel to the wall:  F = -6 pi mu a U (8/15 ln(a/h) + ...),
//                                           |T| = 8 pi mu a^2 U (1/10 ln(a/h) + ...)
//   rotating at omega about an axis parallel to the wall:
//                                           |F| = 6 pi mu a^2 omega (2/15 ln(a/h) + ...),
//                                           T = -8 pi mu a^3 omega (2/5 ln(a/h) + ...)
// and the approach, Brenner (1961): F = -6 pi mu a^2 v / h. The directions of the
// cross terms follow from the gap's shear (the wall drags the sphere's facing
// surface back: translation turns the sphere the way it would roll, a sphere
// rolling that way is pushed forward), which makes the resistance matrix
// symmetric (Lorentz reciprocity) and the dissipation positive; tested below.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <limits>
#include <random>

namespace
{
using Eigen::Vector3d;

// The corrected law in water with inner cut-off h_min and the cut-offs h_c
// of its normal and tangential parts
CorrectedLubricationParameters lawWith(double innerCutoff, double normalCutoff,
                                       double tangentialCutoff)
{
    CorrectedLubricationParameters p;
    p.viscosity = mu;
    p.innerCutoff = innerCutoff;
    p.normalCutoff = normalCutoff;
    p.tangentialCutoff = tangentialCutoff;
    return p;
}

// h_min far below every gap used, cut-offs 0.2 a (normal) and 0.1 a (tangential)
CorrectedLubricationParameters correctedLaw() { return lawWith(1e-6 * a, 0.2 * a, 0.1 * a); }

// The wall below the sphere: n from the sphere to the wall is -z
const Vector3d down(0.0, 0.0, -1.0);

ForceTorque wall(double h, const Vector3d& u, const Vector3d& omega,
                 const Vector3d& wallVelocity = Vector3d::Zero())
{
    return correctedLubricationSphereWall(correctedLaw(), a, h, down, {u, omega}, wallVelocity);
}

// d(quantity)/d(ln h), from gaps h and 2 h (the log terms are exactly linear in ln h)
template<class F>
double perLnH(F f, double h)
{
    return (f(2.0 * h) - f(h)) / std::log(2.0);
}
} // namespace

TEST(CorrectedLubrication, WallApproachIsBrennerLessItsValueAtTheCutoff)
{
    const CorrectedLubricationParameters p = correctedLaw();
    const double v = 1e-4; // towards the wall
    for (double h : {1e-3 * a, 1e-2 * a, 0.1 * a})
    {
        const ForceTorque f = wall(h, v * down, Vector3d::Zero());
        const double expected = 6.0 * pi * mu * a * a * v * (1.0 / h - 1.0 / p.normalCutoff);
        EXPECT_NEAR(f.force.z(), expected, 1e-12 * expected) << "repulsive, +z, at h " << h;
        EXPECT_NEAR(f.force.x(), 0.0, 1e-20);
        EXPECT_EQ(f.torque, Vector3d::Zero());
    }
}

TEST(CorrectedLubrication, WallTranslationMatchesGoldmanCoxBrenner)
{
    const double U = 1e-4;
    const Vector3d u(U, 0.0, 0.0);
    const auto force = [&](double h) { return wall(h, u, Vector3d::Zero()).force.x(); };
    const auto torque = [&](double h) { return wall(h, u, Vector3d::Zero()).torque.y(); };
    for (double h : {1e-3 * a, 1e-2 * a})
    {
        // F = -6 pi mu a U 8/15 ln(h_c/h): dF/d ln h = +6 pi mu a U 8/15, F opposes U
        const double fCoefficient = 6.0 * pi * mu * a * U * 8.0 / 15.0;
        EXPECT_NEAR(perLnH(force, h), fCoefficient, 1e-9 * fCoefficient);
        EXPECT_LT(force(h), 0.0);
        // T_y = 8 pi mu a^2 U 1/10 ln(h_c/h): the rolling sense (+y for +x above the wall)
        const double tCoefficient = 8.0 * pi * mu * a * a * U / 10.0;
        EXPECT_NEAR(perLnH(torque, h), -tCoefficient, 1e-9 * tCoefficient);
        EXPECT_GT(torque(h), 0.0);
        const ForceTorque f = wall(h, u, Vector3d::Zero());
        EXPECT_NEAR(f.force.z(), 0.0, 1e-12 * std::abs(f.force.x())) << "no normal part";
    }
}

TEST(CorrectedLubrication, WallRotationMatchesGoldmanCoxBrenner)
{
    const double w = 50.0;
    const Vector3d omega(0.0, w, 0.0); // the rolling sense for +x
    const auto force = [&](double h) { return wall(h, Vector3d::Zero(), omega).force.x(); };
    const auto torque = [&](double h) { return wall(h, Vector3d::Zero(), omega).torque.y(); };
    for (double h : {1e-3 * a, 1e-2 * a})
    {
        // |F| = 6 pi mu a^2 omega 2/15 ln(h_c/h), along +x: the wall pushes the
        // facing surface (moving at -x) forward
        const double fCoefficient = 6.0 * pi * mu * a * a * w * 2.0 / 15.0;
        EXPECT_NEAR(perLnH(force, h), -fCoefficient, 1e-9 * fCoefficient);
        EXPECT_GT(force(h), 0.0);
        // T = -8 pi mu a^3 omega 2/5 ln(h_c/h): against the spin
        const double tCoefficient = 8.0 * pi * mu * a * a * a * w * 2.0 / 5.0;
        EXPECT_NEAR(perLnH(torque, h), tCoefficient, 1e-9 * tCoefficient);
        EXPECT_LT(torque(h), 0.0);
    }
    // A spin about the normal has no log term: no force or torque
    const ForceTorque spinAboutNormal = wall(1e-2 * a, Vector3d::Zero(), Vector3d(0, 0, w));
    EXPECT_EQ(spinAboutNormal.force.norm() + spinAboutNormal.torque.norm(), 0.0);
}

TEST(CorrectedLubrication, WallResistanceIsSymmetric)
{
    // Lorentz reciprocity: the force per unit spin equals the torque per unit speed
    const double h = 3e-3 * a;
    const double forcePerSpin = wall(h, Vector3d::Zero(), Vector3d(0, 1, 0)).force.x();
    const double torquePerSpeed = wall(h, Vector3d(1, 0, 0), Vector3d::Zero()).torque.y();
    EXPECT_NEAR(forcePerSpin, torquePerSpeed, 1e-12 * std::abs(torquePerSpeed));
    EXPECT_GT(forcePerSpin, 0.0);
}

TEST(CorrectedLubrication, MovingWallSeesTheRelativeVelocity)
{
    // A sphere at rest beside a wall sliding at +x feels the force of the
    // sphere sliding at -x beside a resting wall: dragged along with the wall
    const double h = 1e-2 * a;
    const Vector3d uw(2e-4, 0.0, 0.0);
    const ForceTorque moving = wall(h, Vector3d::Zero(), Vector3d::Zero(), uw);
    const ForceTorque resting = wall(h, -uw, Vector3d::Zero());
    EXPECT_TRUE(moving.force.isApprox(resting.force, 1e-14));
    EXPECT_TRUE(moving.torque.isApprox(resting.torque, 1e-14));
    EXPECT_GT(moving.force.x(), 0.0);
}

TEST(CorrectedLubrication, ZeroAtAndBeyondTheCutoffsAndOffAtZeroCutoff)
{
    const CorrectedLubricationParameters p = correctedLaw();
    const Vector3d u(1e-4, 2e-4, -3e-4), omega(10.0, -20.0, 5.0);
    for (double h : {p.normalCutoff, 1.5 * p.normalCutoff})
    {
        const ForceTorque f = wall(h, u, omega);
        EXPECT_EQ(f.force.norm() + f.torque.norm(), 0.0) << "h " << h;
    }
    // Between the two cut-offs only the normal part acts
    const ForceTorque between = wall(0.5 * (p.normalCutoff + p.tangentialCutoff), u, omega);
    EXPECT_EQ(between.force.x(), 0.0);
    EXPECT_EQ(between.torque.norm(), 0.0);
    EXPECT_GT(between.force.z(), 0.0);
    // Continuous at the tangential cut-off: it vanishes as h -> h_c
    const double justInside = wall(0.999999 * p.tangentialCutoff, u, omega).torque.norm();
    EXPECT_LT(justInside, 1e-5 * wall(0.1 * p.tangentialCutoff, u, omega).torque.norm());
    // Cut-off 0 switches a part off
    CorrectedLubricationParameters off = p;
    off.tangentialCutoff = 0.0;
    const ForceTorque normalOnly =
        correctedLubricationSphereWall(off, a, 1e-2 * a, down, {u, omega}, Vector3d::Zero());
    EXPECT_EQ(normalOnly.torque.norm() + std::abs(normalOnly.force.x()), 0.0);
    off.normalCutoff = 0.0;
    EXPECT_EQ(
        correctedLubricationSphereWall(off, a, 1e-2 * a, down, {u, omega}, Vector3d::Zero())
            .force.norm(),
        0.0);
}

TEST(CorrectedLubrication, ClampedAtTheInnerCutoffOverlapIncluded)
{
    CorrectedLubricationParameters p = correctedLaw();
    p.innerCutoff = 1e-3 * a;
    const Vector3d u(1e-4, 0.0, -2e-4), omega(0.0, 30.0, 0.0);
    const ForceTorque atCutoff =
        correctedLubricationSphereWall(p, a, p.innerCutoff, down, {u, omega}, Vector3d::Zero());
    EXPECT_TRUE(atCutoff.force.allFinite() && atCutoff.torque.allFinite());
    for (double h : {0.5 * p.innerCutoff, 0.0, -0.01 * a})
    {
        const ForceTorque f =
            correctedLubricationSphereWall(p, a, h, down, {u, omega}, Vector3d::Zero());
        EXPECT_EQ(f.force, atCutoff.force) << "h " << h;
        EXPECT_EQ(f.torque, atCutoff.torque) << "h " << h;
    }
}

namespace
{
struct Pair
{
    double a1, a2, h;
    Vector3d n12;
    SphereMotion m1, m2;
    ForceTorque on1() const
    {
        return correctedLubricationSphereSphere(correctedLaw(), a1, a2, h, n12, m1, m2);
    }
    ForceTorque on2() const
    {
        return correctedLubricationSphereSphere(correctedLaw(), a2, a1, h, -n12, m2, m1);
    }
};

Pair randomPair(std::mt19937& rng)
{
    std::uniform_real_distribution<double> unit(-1.0, 1.0), ratio(0.3, 3.0), gap(-7.0, -2.4);
    const auto vec = [&](double scale) -> Vector3d {
        return Vector3d(unit(rng), unit(rng), unit(rng)) * scale;
    };
    Pair p;
    p.a1 = a;
    p.a2 = ratio(rng) * a;
    p.h = std::exp(gap(rng)) * a; // 1e-3 a to 0.09 a: inside both cut-offs
    p.n12 = vec(1.0).normalized();
    p.m1 = {vec(1e-4), vec(1e-4 / a)};
    p.m2 = {vec(1e-4), vec(1e-4 / a)};
    return p;
}
} // namespace

TEST(CorrectedLubrication, DissipatesForRandomMotions)
{
    std::mt19937 rng(14);
    for (int k = 0; k < 2000; ++k)
    {
        const Pair p = randomPair(rng);
        const ForceTorque f1 = p.on1(), f2 = p.on2();
        const double power = -(f1.force.dot(p.m1.velocity) + f1.torque.dot(p.m1.angularVelocity)
                               + f2.force.dot(p.m2.velocity)
                               + f2.torque.dot(p.m2.angularVelocity));
        EXPECT_GE(power, 0.0) << "pair " << k;
        // and against a wall, the wall moving
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        const Vector3d uw = Vector3d(unit(rng), unit(rng), 0.0) * 1e-4;
        const Vector3d n = Vector3d(0, 0, -1);
        const ForceTorque w = correctedLubricationSphereWall(correctedLaw(), a, p.h, n, p.m1, uw);
        const double wallPower = -(w.force.dot(p.m1.velocity - uw)
                                   + w.torque.dot(p.m1.angularVelocity));
        EXPECT_GE(wallPower, 0.0) << "wall " << k;
    }
}

TEST(CorrectedLubrication, SphereSphereBecomesTheWallAsA2GrowsWithout)
{
    // kappa -> infinity, sphere 2 at rest: the wall's law, to O(1/kappa)
    std::mt19937 rng(7);
    for (int k = 0; k < 20; ++k)
    {
        Pair p = randomPair(rng);
        p.a2 = 1e7 * a;
        p.m2 = {};
        const ForceTorque pair = p.on1();
        const ForceTorque w = correctedLubricationSphereWall(correctedLaw(), a, p.h, p.n12, p.m1,
                                                             Vector3d::Zero());
        EXPECT_TRUE(pair.force.isApprox(w.force, 1e-5)) << pair.force.transpose() << " | "
                                                          << w.force.transpose();
        EXPECT_TRUE(pair.torque.isApprox(w.torque, 1e-5));
    }
}

TEST(CorrectedLubrication, EqualSpheresApproachAsReynolds)
{
    // Two equal spheres approaching at v: F = 3/2 pi mu a^2 v (1/h - 1/h_c)
    const double v = 1e-4, h = 1e-2 * a;
    const Vector3d n(1.0, 0.0, 0.0);
    const Pair p{a, a, h, n, {Vector3d(0.5 * v, 0, 0), Vector3d::Zero()},
                 {Vector3d(-0.5 * v, 0, 0), Vector3d::Zero()}};
    const double expected = 1.5 * pi * mu * a * a * v * (1.0 / h - 1.0 / correctedLaw().normalCutoff);
    EXPECT_NEAR(p.on1().force.x(), -expected, 1e-12 * expected) << "pushed apart";
}

TEST(CorrectedLubrication, SphereSphereNewtonAndAngularMomentum)
{
    // Equal and opposite forces; the torques balance the couple of the forces
    // about the gap, lever arms a1 and a2 (the lubrication limit: with the
    // centres a1 + a2 + h apart the couple leaves h n12 x F1 to the fluid)
    std::mt19937 rng(3);
    for (int k = 0; k < 200; ++k)
    {
        const Pair p = randomPair(rng);
        const ForceTorque f1 = p.on1(), f2 = p.on2();
        const double scale = f1.force.norm();
        EXPECT_LT((f1.force + f2.force).norm(), 1e-12 * scale) << "pair " << k;
        const Vector3d x1 = Vector3d::Zero(), x2 = (p.a1 + p.a2) * p.n12;
        const Vector3d contact = p.a1 * p.n12;
        const Vector3d L = f1.torque + f2.torque + (x1 - contact).cross(f1.force)
                           + (x2 - contact).cross(f2.force);
        EXPECT_LT(L.norm(), 1e-10 * (f1.torque.norm() + f2.torque.norm() + p.a1 * scale))
            << "pair " << k;
    }
}

TEST(CorrectedLubrication, StepBoundCoefficientsAreTheLawsAtTheInnerCutoff)
{
    CorrectedLubricationParameters p = correctedLaw();
    p.innerCutoff = 1e-3 * a;
    const CorrectedLubricationCoefficients c =
        correctedLubricationCoefficients(p, a, std::numeric_limits<double>::infinity());
    const double h = p.innerCutoff;
    EXPECT_NEAR(c.normal, std::abs(wall(h, down, Vector3d::Zero()).force.z()), 1e-12 * c.normal);
    EXPECT_NEAR(c.tangential,
                std::abs(correctedLubricationSphereWall(p, a, h, down,
                                                        {Vector3d(1, 0, 0), Vector3d::Zero()},
                                                        Vector3d::Zero())
                             .force.x()),
                1e-12 * c.tangential);
    EXPECT_NEAR(c.rotational,
                std::abs(correctedLubricationSphereWall(p, a, h, down,
                                                        {Vector3d::Zero(), Vector3d(0, 1, 0)},
                                                        Vector3d::Zero())
                             .torque.y()),
                1e-12 * c.rotational);
    // a pair of equal spheres: the reduced radius a/2 in the normal part
    const CorrectedLubricationCoefficients pair = correctedLubricationCoefficients(p, a, a);
    EXPECT_NEAR(pair.normal, 6.0 * pi * mu * 0.25 * a * a * (1.0 / h - 1.0 / p.normalCutoff),
                1e-12 * pair.normal);
}

// ---- The widened-gap form of the normal part: the resolved flow carries the
// approach resistance of the gap widened by g per sphere surface, so the law
// adds Brenner's leading term at h less that at h + n g (n = 1 at a wall, 2
// between two spheres), less their difference at h_c

namespace
{
CorrectedLubricationParameters widenedGapLaw()
{
    CorrectedLubricationParameters p = correctedLaw();
    p.normalCutoff = 2.0 * a;
    p.normalGapOffset = 0.05 * a;
    return p;
}

double widened(double h, double g, double hc)
{
    return (1.0 / h - 1.0 / (h + g)) - (1.0 / hc - 1.0 / (hc + g));
}
} // namespace

TEST(CorrectedLubrication, WidenedGapWallApproachIsBrennerAtHLessAtHPlusG)
{
    const CorrectedLubricationParameters p = widenedGapLaw();
    const double v = 1e-4, g = p.normalGapOffset, hc = p.normalCutoff;
    for (double h : {1e-3 * a, 1e-2 * a, 0.1 * a, 0.5 * a, 1.5 * a})
    {
        const ForceTorque f =
            correctedLubricationSphereWall(p, a, h, down, {v * down, Vector3d::Zero()},
                                           Vector3d::Zero());
        const double expected = 6.0 * pi * mu * a * a * v * widened(h, g, hc);
        EXPECT_NEAR(f.force.z(), expected, 1e-12 * expected) << "repulsive, +z, at h " << h;
    }
    // At 0.5 a the widened gap still adds 17% of the Stokes drag (2 - 1/0.55
    // - (1/2 - 1/2.05) in eps), where the cut-off form at 0.2 a adds nothing:
    // the resolved range's deficit
    const double far = correctedLubricationSphereWall(p, a, 0.5 * a, down,
                                                      {v * down, Vector3d::Zero()},
                                                      Vector3d::Zero())
                           .force.z();
    EXPECT_NEAR(far / (6.0 * pi * mu * a * v), 0.1696, 1e-3);
    // and near contact it is Brenner's 1/eps less a constant of order 1/eps_g
    const double h = 1e-3 * a;
    const double near = correctedLubricationSphereWall(p, a, h, down, {v * down, Vector3d::Zero()},
                                                       Vector3d::Zero())
                            .force.z();
    EXPECT_NEAR(near / (6.0 * pi * mu * a * v), a / h - a / g, 1.0);
}

TEST(CorrectedLubrication, WidenedGapBetweenSpheresCountsBothSurfaces)
{
    // Two equal spheres: the reduced radius a/2 and the gap widened by 2 g
    const CorrectedLubricationParameters p = widenedGapLaw();
    const double v = 1e-4, g = p.normalGapOffset, hc = p.normalCutoff;
    const Vector3d n(1.0, 0.0, 0.0);
    for (double h : {1e-2 * a, 0.3 * a})
    {
        const ForceTorque f = correctedLubricationSphereSphere(
            p, a, a, h, n, {Vector3d(0.5 * v, 0, 0), Vector3d::Zero()},
            {Vector3d(-0.5 * v, 0, 0), Vector3d::Zero()});
        const double expected = 1.5 * pi * mu * a * a * v * widened(h, 2.0 * g, hc);
        EXPECT_NEAR(f.force.x(), -expected, 1e-12 * expected) << "pushed apart at h " << h;
        const double oneSurface = 1.5 * pi * mu * a * a * v * widened(h, g, hc);
        EXPECT_GT(std::abs(f.force.x() - (-oneSurface)), 0.05 * oneSurface)
            << "one surface's widening would be another law";
    }
}

TEST(CorrectedLubrication, WidenedGapIsContinuousAtItsCutoffAndTheCutoffFormAsGGrows)
{
    CorrectedLubricationParameters p = widenedGapLaw();
    const auto normal = [&](double h) {
        return correctedLubricationSphereWall(p, a, h, down, {down, Vector3d::Zero()},
                                              Vector3d::Zero())
            .force.z();
    };
    const double hc = p.normalCutoff;
    EXPECT_EQ(normal(hc), 0.0);
    EXPECT_NEAR(normal(hc * (1.0 - 1e-9)), 0.0, 1e-9 * normal(0.5 * hc));
    EXPECT_GT(normal(0.99 * hc), 0.0) << "repulsive on approach all the way to h_c";
    // g much larger than h_c: 1/(h + g) - 1/(h_c + g) vanishes, the cut-off form
    const double h = 0.01 * a;
    p.normalGapOffset = 1e6 * a;
    const double large = normal(h);
    p.normalGapOffset = 0.0;
    EXPECT_NEAR(large, normal(h), 1e-5 * normal(h));
    // the step bound's coefficient is the widened law's at h_min
    p.normalGapOffset = 0.05 * a;
    p.innerCutoff = 1e-3 * a;
    const CorrectedLubricationCoefficients c =
        correctedLubricationCoefficients(p, a, std::numeric_limits<double>::infinity());
    EXPECT_NEAR(c.normal, normal(p.innerCutoff), 1e-12 * c.normal);
}

// ---- The pair's own tangential cut-off (pairTangentialCutoff)

TEST(CorrectedLubrication, PairTangentialCutoffActsBetweenSpheresOnly)
{
    // Two equal spheres sliding past each other at relative speed U: the
    // leading term of Jeffrey & Onishi's (1984) Y^A_11 is (1/6) ln(1/xi), so
    // F1 = 6 pi mu a (1/6) ln(h_c/h) U = pi mu a ln(h_c/h) U along U, with
    // h_c the pair's cut-off; the wall keeps tangentialCutoff
    CorrectedLubricationParameters p = correctedLaw();
    p.pairTangentialCutoff = 2.0 * p.tangentialCutoff;
    const double U = 1e-4, h = 1e-2 * a;
    const Vector3d n(1.0, 0.0, 0.0), u(0.0, U, 0.0);
    const auto sliding = [&](const CorrectedLubricationParameters& q, double gap) {
        return correctedLubricationSphereSphere(q, a, a, gap, n, {Vector3d::Zero(), Vector3d::Zero()},
                                                {u, Vector3d::Zero()})
            .force.y();
    };
    const double expected = pi * mu * a * std::log(*p.pairTangentialCutoff / h) * U;
    EXPECT_NEAR(sliding(p, h), expected, 1e-12 * expected) << "dragged along by sphere 2";
    const double withWallsCutoff = pi * mu * a * std::log(p.tangentialCutoff / h) * U;
    EXPECT_GT(sliding(p, h) - withWallsCutoff, 0.2 * withWallsCutoff)
        << "the pair's cut-off, not the wall's";
    EXPECT_NEAR(sliding(correctedLaw(), h), withWallsCutoff, 1e-12 * withWallsCutoff)
        << "unset: tangentialCutoff";
    EXPECT_GT(sliding(p, 1.5 * p.tangentialCutoff), 0.0) << "acts beyond the wall's cut-off";
    EXPECT_EQ(sliding(p, *p.pairTangentialCutoff), 0.0) << "zero at its own cut-off";
    // the wall: Goldman, Cox & Brenner's 8/15 with tangentialCutoff
    const double wallForce =
        correctedLubricationSphereWall(p, a, h, down, {u, Vector3d::Zero()}, Vector3d::Zero())
            .force.y();
    const double wallExpected = -6.0 * pi * mu * a * (8.0 / 15.0) * std::log(p.tangentialCutoff / h) * U;
    EXPECT_NEAR(wallForce, wallExpected, 1e-12 * std::abs(wallExpected));
    // the step bound's tangential coefficient between spheres is the pair's
    p.innerCutoff = h;
    const CorrectedLubricationCoefficients c = correctedLubricationCoefficients(p, a, a);
    EXPECT_NEAR(c.tangential, expected / U, 1e-12 * expected / U);
}

// ---- The pocket term between two spheres (pocketDeficit, pocketRange)

namespace
{
// The normal part off, so that the pocket term stands alone
CorrectedLubricationParameters pocketLaw()
{
    CorrectedLubricationParameters p = lawWith(1e-3 * a, 0.0, 0.0);
    p.pocketDeficit = 4.0 * a;
    p.pocketRange = 0.5 * a;
    return p;
}

// The force on sphere 1 of two equal spheres pulled apart along x at relative speed v
double pocketForce(const CorrectedLubricationParameters& p, double h, double v = 1e-4)
{
    const Vector3d n(1.0, 0.0, 0.0);
    return correctedLubricationSphereSphere(p, a, a, h, n, {Vector3d::Zero(), Vector3d::Zero()},
                                            {Vector3d(v, 0, 0), Vector3d::Zero()})
        .force.x();
}
} // namespace

TEST(CorrectedLubrication, PocketTermIsTheCellLengthTimesTheInverseRootGap)
{
    // F1 = 6 pi mu a (1/4) (l/a) (sqrt(a/h) - sqrt(a/h_r)) v along n12 for two equal spheres
    // separating at v: sphere 1 is drawn after sphere 2
    const CorrectedLubricationParameters p = pocketLaw();
    const double v = 1e-4;
    for (double h : {1e-2 * a, 0.05 * a, 0.3 * a})
    {
        const double expected = 1.5 * pi * mu * a * v * (p.pocketDeficit / a)
                                * (std::sqrt(a / h) - std::sqrt(a / p.pocketRange));
        EXPECT_NEAR(pocketForce(p, h, v), expected, 1e-12 * expected) << "h " << h;
    }
    // four times the gap, half the singular part
    const double rootRange = std::sqrt(a / p.pocketRange);
    EXPECT_NEAR((pocketForce(p, 4e-2 * a) / (1.5 * pi * mu * a * v * 4.0) + rootRange),
                0.5 * (pocketForce(p, 1e-2 * a) / (1.5 * pi * mu * a * v * 4.0) + rootRange),
                1e-12);
    // proportional to its length: twice l, twice the force; off at l = 0
    CorrectedLubricationParameters twice = p;
    twice.pocketDeficit *= 2.0;
    EXPECT_NEAR(pocketForce(twice, 0.05 * a), 2.0 * pocketForce(p, 0.05 * a),
                1e-12 * pocketForce(p, 0.05 * a));
    twice.pocketDeficit = 0.0;
    EXPECT_EQ(pocketForce(twice, 0.05 * a), 0.0);
}

TEST(CorrectedLubrication, PocketTermIsZeroAtItsRangeAndAtAWall)
{
    const CorrectedLubricationParameters p = pocketLaw();
    const double hr = p.pocketRange;
    EXPECT_EQ(pocketForce(p, hr), 0.0);
    EXPECT_EQ(pocketForce(p, 2.0 * hr), 0.0);
    EXPECT_NEAR(pocketForce(p, hr * (1.0 - 1e-9)), 0.0, 1e-8 * pocketForce(p, 0.5 * hr));
    EXPECT_GT(pocketForce(p, 0.99 * hr), 0.0) << "resists the separation up to its range";
    // a pocket is spheres: a sphere at a wall does not get it
    const ForceTorque w = correctedLubricationSphereWall(
        p, a, 0.01 * a, down, {Vector3d(0, 0, 1e-4), Vector3d::Zero()}, Vector3d::Zero());
    EXPECT_EQ(w.force.norm(), 0.0);
    // beside the normal part: the two add
    CorrectedLubricationParameters both = p;
    both.normalCutoff = 0.2 * a;
    CorrectedLubricationParameters normalOnly = both;
    normalOnly.pocketDeficit = 0.0;
    const double h = 0.02 * a;
    EXPECT_NEAR(pocketForce(both, h), pocketForce(normalOnly, h) + pocketForce(p, h),
                1e-12 * pocketForce(both, h));
}

TEST(CorrectedLubrication, PocketTermHeldAtTheInnerCutoffAndInTheStepBound)
{
    const CorrectedLubricationParameters p = pocketLaw();
    const double hMin = p.innerCutoff, v = 1e-4;
    EXPECT_EQ(pocketForce(p, 0.5 * hMin), pocketForce(p, hMin));
    EXPECT_EQ(pocketForce(p, -hMin), pocketForce(p, hMin)) << "overlap keeps the value at h_min";
    // the step bound's normal coefficient is the pair's resistance at h_min: F1 / v
    const CorrectedLubricationCoefficients c = correctedLubricationCoefficients(p, a, a);
    EXPECT_NEAR(c.normal, pocketForce(p, hMin, v) / v, 1e-12 * c.normal);
    const CorrectedLubricationCoefficients atWall =
        correctedLubricationCoefficients(p, a, std::numeric_limits<double>::infinity());
    EXPECT_EQ(atWall.normal, 0.0);
}
