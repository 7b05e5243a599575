// Whole-system properties: fixed particles stay, periodic wrapping conserves
// momentum, the time step bound of eq (14), and the particle time series.
#include "dem/demSystem.h"
#include "dem/particleTimeSeries.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

using namespace fines::dem;

namespace
{

ForceLaws elasticContact()
{
    ForceLaws laws;
    laws.contact = ContactLaw{1e3, 1e3*2.0/7.0, 0.4, 0.8};
    return laws;
}

// A loose gas of millimetre spheres with random velocities on a lattice.
// Soft on purpose (fast crossings of the periodic box): at up to 1.7 m/s on
// k_n = 1e3 N/m a head-on impact overlaps by 10% of the radius, so the
// overlap bound is raised to 20% here.
void addGas(DemSystem& system, int perAxis, double spacing, unsigned seed, double fixedShare)
{
    DemChecks checks;
    checks.maxOverlapFraction = 0.2;
    system.setChecks(checks);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    long id = 0;
    for (int i = 0; i < perAxis; ++i)
    for (int j = 0; j < perAxis; ++j)
    for (int k = 0; k < perAxis; ++k)
    {
        const bool fixed = (0.5*(u(rng) + 1.0)) < fixedShare;
        system.addParticle({id++, 1e-3, 2500,
                            Vector3((i + 0.5)*spacing, (j + 0.5)*spacing, (k + 0.5)*spacing),
                            Vector3(u(rng), u(rng), u(rng)), Vector3(u(rng), u(rng), u(rng))*10,
                            fixed});
    }
}

} // namespace

TEST(System, PeriodicWrappingConservesMomentum)
{
    Box box;
    box.hi = Vector3(0.02, 0.02, 0.02);
    DemSystem system(box, elasticContact(), false, 2e-4);
    addGas(system, 5, 0.004, 7, 0.0);
    const auto momentum = [&] {
        Vector3 P = Vector3::Zero();
        for (std::size_t p = 0; p < system.particles().size(); ++p)
            P += system.particles().mass[p]*system.particles().velocity[p];
        return P;
    };
    const Vector3 before = momentum();
    const double scale = system.particles().mass[0]*1.0;
    const double dt = 0.02*std::sqrt(system.particles().mass[0]/1e3);
    for (int s = 0; s < 4000; ++s) system.step(dt);
    EXPECT_LT((momentum() - before).norm(), 1e-12*scale*system.particles().size());

    // particles crossed the boundaries and were wrapped back in
    int wrapped = 0;
    for (std::size_t p = 0; p < system.particles().size(); ++p)
    {
        wrapped += system.particles().image[p].cwiseAbs().sum() > 0;
        const Vector3 x = system.wrappedPosition(p);
        EXPECT_TRUE((x.array() >= 0.0).all() && (x.array() < 0.02).all());
    }
    EXPECT_GT(wrapped, 10);
    EXPECT_GT(system.neighbours().builds(), 5);
}

TEST(System, FixedParticlesDoNotMove)
{
    Box box;
    box.hi = Vector3(0.02, 0.02, 0.02);
    ForceLaws laws = elasticContact();
    laws.gravity = GravityLaw{Vector3(0, 0, -9.81), 1000};
    DemSystem system(box, laws, false, 2e-4);
    addGas(system, 5, 0.004, 11, 0.4);
    const auto start = system.particles().position;
    int fixedCount = 0;
    const double dt = 0.02*std::sqrt(system.particles().mass[0]/1e3);
    for (int s = 0; s < 3000; ++s) system.step(dt);
    for (std::size_t p = 0; p < system.particles().size(); ++p)
    {
        if (!system.particles().fixed[p]) continue;
        ++fixedCount;
        EXPECT_EQ(system.particles().position[p], start[p]);
        EXPECT_EQ(system.particles().velocity[p], Vector3::Zero());
        EXPECT_EQ(system.particles().angularVelocity[p], Vector3::Zero());
    }
    EXPECT_GT(fixedCount, 20);
}

TEST(System, GravityWithBuoyancy)
{
    // Eq (10): a free sphere accelerates at (1 - rho_f / rho_p) g
    Box box;
    box.hi = Vector3(1, 1, 1);
    ForceLaws laws;
    laws.gravity = GravityLaw{Vector3(0, 0, -9.81), 1000};
    DemSystem system(box, laws, false, 0.01);
    system.addParticle({0, 0.01, 2650, {0.5, 0.5, 0.5}});
    for (int s = 0; s < 100; ++s) system.step(1e-4);
    EXPECT_NEAR(system.particles().velocity[0].z(), -(1 - 1000.0/2650)*9.81*0.01, 1e-12);
}

TEST(System, GlobalDampingDecaysVelocityExponentially)
{
    // Eq (11) with no force: m dv/dt = -c_t v, v = v0 exp(-c_t t / m)
    Box box;
    box.hi = Vector3(1, 1, 1);
    ForceLaws laws;
    laws.translationalDamping = 1e-3;
    DemSystem system(box, laws, true, 0.01);
    system.addParticle({0, 0.01, 2650, {0.5, 0.5, 0.5}, {0.01, 0, 0}});
    const double m = system.particles().mass[0];
    for (int s = 0; s < 1000; ++s) system.step(1e-3);
    const double expected = 0.01*std::exp(-1e-3*1.0/m);
    EXPECT_NEAR(system.particles().velocity[0].x(), expected, 1e-4*expected);
}

TEST(System, TimeStepBoundOfEquation14)
{
    Box box;
    box.hi = Vector3(1, 1, 1);
    DemSystem system(box, elasticContact(), false, 0.01);
    system.addParticle({0, 0.01, 2500, {0.3, 0.5, 0.5}});
    system.addParticle({1, 0.02, 2500, {0.6, 0.5, 0.5}});
    const double m = system.particles().mass[0];
    EXPECT_NEAR(system.timeStepBound(0.1), 0.1*std::sqrt(m/1e3), 1e-15);
}

// Lubrication at its inner cut-off is a dashpot c = 6 pi mu a*^2 (1/h_min -
// 1/h_N); the bound is m / sum c for 12 neighbours of the largest radius and
// a wall per wall axis, worked by hand here. And a dashpot above the explicit
// limit 2 m / c does blow up: a pair started approaching at h < h_min, with
// a step of 3 m_eff / c, reverses and grows its relative speed every step;
// at the bound it decays.
TEST(System, LubricationStepBound)
{
    Box box;
    box.hi = Vector3(2e-5, 2e-5, 2e-5);
    box.boundary[2] = Boundary::wall;
    ForceLaws laws;
    LubricationLaw lub;
    lub.parameters = {1e-3, 2e-8, 5e-7};
    laws.lubrication = lub;
    DemSystem system(box, laws, false, 5e-7);
    system.addParticle({0, 2e-6, 2650, {5e-6, 1e-5, 1e-5}});
    system.addParticle({1, 1e-6, 2650, {9.01e-6, 1e-5, 1e-5}});
    const double pi = 3.14159265358979323846;
    const double perArea = 6.0*pi*1e-3*(1.0/2e-8 - 1.0/5e-7);
    auto bound = [&](double r) {
        const double m = 2650.0*4.0/3.0*pi*r*r*r;
        const double a = r*2e-6/(r + 2e-6);
        return m/(perArea*(12.0*a*a + r*r));
    };
    EXPECT_NEAR(system.lubricationStepBound(), std::min(bound(2e-6), bound(1e-6)),
                1e-12*bound(1e-6));
    EXPECT_EQ(system.contactStepBound(0.1), std::numeric_limits<double>::infinity());
    EXPECT_EQ(system.timeStepBound(0.1), system.lubricationStepBound());
    EXPECT_NE(system.stepBoundText(0.1).find("lubrication bound"), std::string::npos);

    // Two equal spheres 10 nm apart (below h_min) approaching head-on; the
    // energy detector is off here to see the blow-up itself (testDetectors
    // has it on)
    auto relativeSpeedAfter = [&](double stepOverMeffC) {
        Box wide;
        wide.hi = Vector3(1e-4, 1e-4, 1e-4);
        DemSystem pair(wide, laws, false, 5e-7);
        DemChecks checks;
        checks.energy = false;
        pair.setChecks(checks);
        pair.addParticle({0, 2e-6, 2650, {5e-5, 5e-5, 5e-5}, {1e-6, 0, 0}});
        pair.addParticle({1, 2e-6, 2650, {5.401e-5, 5e-5, 5e-5}, {-1e-6, 0, 0}});
        const double meff = 0.5*pair.particles().mass[0];
        const double c = 6.0*pi*1e-3*1e-12*(1.0/2e-8 - 1.0/5e-7);
        for (int s = 0; s < 20; ++s) pair.step(stepOverMeffC*meff/c);
        return std::abs(pair.particles().velocity[0].x() - pair.particles().velocity[1].x());
    };
    EXPECT_GT(relativeSpeedAfter(3.0), 2e-6*100.0) << "above 2 m/c the dashpot must blow up";
    EXPECT_LT(relativeSpeedAfter(1.0), 2e-6) << "below it the approach must decay";
}

// A reach of 1e-12 m in a 1e-5 m box asked the linked-cell grid for 1e21
// cells (an int overflow and a crash); the grid is capped at a few cells per
// particle, and the pair is still found
TEST(System, TinyParticlesInALargeBox)
{
    Box box;
    box.hi = Vector3(1e-5, 1e-5, 1e-5);
    ForceLaws laws;
    ContactLaw contact;
    contact.normalStiffness = 1.0;
    contact.tangentialStiffness = 1.0;
    laws.contact = contact;
    DemSystem system(box, laws, false, 1e-13);
    DemChecks checks;   // the pair starts 10% of r into each other: the bound is raised
    checks.maxOverlapFraction = 0.2;
    system.setChecks(checks);
    system.addParticle({0, 1e-12, 2650, {5e-6, 5e-6, 5e-6}});
    system.addParticle({1, 1e-12, 2650, {5e-6 + 1.9e-12, 5e-6, 5e-6}});
    system.prepare();
    system.step(system.timeStepBound(0.1));
    EXPECT_NEAR(system.particles().contactForce[0].x(), -1e-13, 2e-15)
        << "the pair, overlapping by 1e-13 m (less 1% moved in the step), repels by k_n "
           "times that";
}

TEST(System, DetectsParticleLeavingThroughAWall)
{
    Box box;
    box.hi = Vector3(1, 1, 1);
    box.boundary = {Boundary::periodic, Boundary::wall, Boundary::periodic};
    ForceLaws laws;   // no contact: nothing stops it
    DemSystem system(box, laws, false, 0.01);
    system.addParticle({42, 0.01, 2500, {0.5, 0.98, 0.5}, {0, 1.0, 0}});
    try
    {
        for (int s = 0; s < 100; ++s) system.step(1e-3);
        FAIL() << "the particle left unnoticed";
    }
    catch (const SimulationError& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("particle id 42 left the domain through the upper y wall"),
                  std::string::npos) << what;
        EXPECT_NE(what.find("t = "), std::string::npos) << what;
    }
}

TEST(System, DetectsNonFiniteState)
{
    Box box;
    box.hi = Vector3(1, 1, 1);
    ForceLaws laws;
    DemSystem system(box, laws, false, 0.01);
    system.addParticle({7, 0.01, 2500, {0.5, 0.5, 0.5}});
    system.particles().externalForce[0] = Vector3(std::nan(""), 0, 0);
    EXPECT_THROW(system.step(1e-3), SimulationError);
}

TEST(ParticleTimeSeries, HeaderAndRows)
{
    Box box;
    box.hi = Vector3(1, 1, 1);
    ForceLaws laws;
    DemSystem system(box, laws, false, 0.01);
    system.addParticle({5, 0.01, 2500, {0.5, 0.5, 0.5}, {0.1, 0.2, 0.3}});
    system.addParticle({6, 0.02, 2500, {0.2, 0.5, 0.5}, Vector3::Zero(), Vector3::Zero(), true});
    std::filesystem::create_directories(FINES_TEST_OUTPUT_DIR);
    const std::string path = std::string(FINES_TEST_OUTPUT_DIR) + "/series.csv";
    {
        ParticleTimeSeriesWriter writer(path);
        writer.write(system);
        system.step(1e-3);
        writer.write(system);
    }
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line,
              "time_s,id,fixed,radius_m,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,"
              "wz_rad_s,fhx_N,fhy_N,fhz_N,fdlvox_N,fdlvoy_N,fdlvoz_N,flubx_N,fluby_N,flubz_N,"
              "fcx_N,fcy_N,fcz_N,thx_N_m,thy_N_m,thz_N_m,ix,iy,iz");
    std::vector<std::string> rows;
    while (std::getline(in, line)) rows.push_back(line);
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_EQ(rows[0].rfind("0,5,0,0.01,0.5,0.5,0.5,0.1,0.2,0.3,", 0), 0u) << rows[0];
    EXPECT_EQ(rows[3].rfind("0.001,6,1,0.02,0.2,", 0), 0u) << rows[3];
    EXPECT_THROW(ParticleTimeSeriesWriter("/nonexistent/folder/x.csv"), std::runtime_error);
}
