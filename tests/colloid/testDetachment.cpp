// Detachment forces and dimensionless numbers, eqs (9), (10), (24)-(28).
#include "colloid/constants.h"
#include "colloid/detachment.h"
#include "colloid/vanDerWaals.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fines::colloid;

namespace
{
constexpr double pi = constants::pi;
}

TEST(Detachment, PaperBondNumber)
{
    // Paper 3.6: the 8.08e-13 N contact attraction of two 2 um fines against
    // gravity of one (rho_p = 2650, rho_f = 1000 kg/m^3) gives Bo = 1.49
    const double r = 2e-6;
    const double attraction = vanDerWaalsForceSphereSphere(2.02e-21, r, r, 0.01*r);
    const double weight = buoyantWeight(r, 2650.0 - 1000.0, constants::standardGravity);
    EXPECT_NEAR(bondNumber(attraction, weight), 1.49, 0.03*1.49);
}

TEST(Detachment, PaperPecletNumber)
{
    // Eq (26): mu = 1e-3 Pa s, v_max = 17.3 um/s across a 10 um channel,
    // r = 2 um, T = 293 K gives Pe = 130
    const double gammaDot = channelShearRate(17.3e-6, 10e-6);
    EXPECT_DOUBLE_EQ(gammaDot, 17.3e-6/5e-6);
    EXPECT_NEAR(pecletNumber(1e-3, gammaDot, 2e-6, 293.0), 130.0, 0.02*130.0);
}

TEST(Detachment, HeleShawDragAndLift)
{
    // Eq (9) at hand-computed values: omega = 60, chi = 1190, water, 2 um
    // fines at 1 mm/s in a 10 um channel
    const double mu = 1e-3, rho = 1000.0, r = 2e-6, v = 1e-3, H = 10e-6;
    // omega pi mu r^2 v / H = 60 pi 1e-3 4e-12 1e-3 / 1e-5 = 7.5398e-11 N
    EXPECT_NEAR(heleShawDrag(60.0, mu, r, v, H), 7.5398223686e-11, 1e-9*7.54e-11);
    // chi r^3 sqrt(rho mu v^3 / H^3) = 1190 8e-18 sqrt(1e-6 / 1e-15) = 9.52e-12 N
    EXPECT_NEAR(heleShawLift(1190.0, rho, mu, r, v, H), 9.52e-12, 1e-9*9.52e-12);
    // drag grows linearly, lift as v^(3/2)
    EXPECT_NEAR(heleShawDrag(60.0, mu, r, 4*v, H)/heleShawDrag(60.0, mu, r, v, H), 4.0,
                1e-12);
    EXPECT_NEAR(heleShawLift(250.0, rho, mu, r, 4*v, H)/heleShawLift(250.0, rho, mu, r, v, H),
                8.0, 1e-12);
}

TEST(Detachment, WallShearLiftOfLeightonAndAcrivos)
{
    // 0.576 rho gammaDot^2 r^4 = 0.576 1000 (5000)^2 (2e-6)^4 = 2.304e-13 N
    EXPECT_NEAR(wallShearLift(1000.0, 5000.0, 2e-6), 2.304e-13, 1e-9 * 2.304e-13);
    // linear in the density (an inertia scale k multiplies it by k), as the
    // square of the shear rate and the fourth power of the radius
    EXPECT_NEAR(wallShearLift(4000.0, 5000.0, 2e-6) / wallShearLift(1000.0, 5000.0, 2e-6), 4.0,
                1e-12);
    EXPECT_NEAR(wallShearLift(1000.0, 1e4, 2e-6) / wallShearLift(1000.0, 5000.0, 2e-6), 4.0,
                1e-12);
    EXPECT_NEAR(wallShearLift(1000.0, 5000.0, 4e-6) / wallShearLift(1000.0, 5000.0, 2e-6), 16.0,
                1e-12);
}

TEST(Detachment, BuoyantWeight)
{
    // 4/3 pi (2 um)^3 1650 kg/m^3 9.81 m/s^2 = 5.424e-13 N
    EXPECT_NEAR(buoyantWeight(2e-6, 1650.0, 9.81), 5.4237e-13, 1e-4*5.4237e-13);
}

TEST(Detachment, StokesDragCoefficients)
{
    // Water (mu = 1e-3 Pa s), a 2 um fine: 6 pi mu r = 3.7699e-8 kg/s and
    // 8 pi mu r^3 = 2.0106e-19 kg m^2/s (by hand); a 1 mm/s slip gives 37.7 pN
    EXPECT_NEAR(stokesDragCoefficient(1e-3, 2e-6), 3.7699e-8, 1e-4*3.7699e-8);
    EXPECT_NEAR(stokesRotationalDragCoefficient(1e-3, 2e-6), 2.0106e-19, 1e-4*2.0106e-19);
}

TEST(Detachment, DislodgementNumber)
{
    // Eq (27): mu r^2 u / (H F_N) = 1e-3 * 4e-12 * 1e-3 / (1e-5 * 1e-12) = 0.4
    EXPECT_NEAR(dislodgementNumber(1e-3, 2e-6, 1e-3, 1e-5, 1e-12), 0.4, 1e-12);
}

TEST(Detachment, ErosionRate)
{
    // Eq (28): 1.6223e-14 kg over the 32 x 16 um plane of paper 4.3 in 0.0333 s
    EXPECT_NEAR(erosionRate(1.6223e-14, 32e-6*16e-6, 0.0333), 9.515e-4, 1e-3*9.515e-4);
}
