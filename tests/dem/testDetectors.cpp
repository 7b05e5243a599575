// The run-time detectors of DemSystem::step (DemChecks): energy growing
// without a source (a contact spring or lubrication dashpot stepped above its
// stability limit), a contact overlap above its bound, a particle leaving
// through a wall, and that sources of energy (external, gravity, DLVO) do not
// set the ledger off. Each failure is provoked and its message checked.
#include "dem/demSystem.h"
#include "dem/particleTimeSeries.h"

#include "colloid/constants.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace fines::dem;

namespace
{

constexpr double r = 1e-6;
constexpr double kn = 0.5;   // the tutorials' k_n [N/m]

Box wideBox()
{
    Box box;
    box.hi = Vector3(2e-5, 2e-5, 2e-5);
    box.boundary = {Boundary::periodic, Boundary::periodic, Boundary::wall};
    return box;
}

ForceLaws contactOnly(double restitution)
{
    ForceLaws laws;
    laws.contact = ContactLaw{kn, 2.0/7.0*kn, 0.3, restitution};
    return laws;
}

// Free particle id 7 resting on fixed particle id 3 (just touching, along z),
// pushed down by a constant external force (a coupling's): at equilibrium
// the overlap is F / k_n
struct Stack
{
    DemSystem system;
    double mass;

    Stack(const ForceLaws& laws, double force)
        : system(wideBox(), laws, false, 0.25*r)
    {
        const Vector3 c(1e-5, 1e-5, 5e-6);
        system.addParticle({3, r, 2650, c, Vector3::Zero(), Vector3::Zero(), true});
        system.addParticle({7, r, 2650, c + Vector3(0, 0, 2.0*r)});
        system.particles().externalForce[1] = Vector3(0, 0, -force);
        mass = system.particles().mass[1];
    }

    //- sqrt(m / k_n) [s]: eq (14)'s step is lambda times it
    double period() const { return std::sqrt(mass/kn); }

    std::string run(int steps, double dt)
    {
        try
        {
            for (int s = 0; s < steps; ++s) system.step(dt);
        }
        catch (const SimulationError& e)
        {
            return e.what();
        }
        return "";
    }
};

bool has(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

} // namespace

// Velocity Verlet on a particle-on-a-fixed-particle spring is stable for
// omega dt < 2, omega = sqrt(k_n / m): at dt = 2.5 sqrt(m / k_n) each step
// multiplies the oscillation by 4, and the ledger names it long before the
// state is non-finite or the overlap bound is reached
TEST(Detectors, EnergyGrowingAboveTheStepBound)
{
    const double load = 1e-3*r*kn;   // equilibrium overlap 0.1% of r
    Stack unstable(contactOnly(1.0), load);
    const std::string what = unstable.run(200, 2.5*unstable.period());
    EXPECT_TRUE(has(what, "energy grew without a source at t = ")) << what;
    EXPECT_TRUE(has(what, "(step ")) << what;
    EXPECT_TRUE(has(what, "The most energetic particle is id 7 at (")) << what;
    EXPECT_TRUE(has(what, "lambda = 2.5 times sqrt(min m / k_n)")) << what;
    EXPECT_TRUE(has(what, "DemChecks::energyTolerance")) << what;
    EXPECT_FALSE(has(what, "non-finite")) << what;
    EXPECT_LT(unstable.system.stepCount(), 20) << "fourfold growth per step is caught early";
    const double overlap = 2.0*r - (unstable.system.particles().position[1]
                                    - unstable.system.particles().position[0]).norm();
    EXPECT_LT(overlap, 0.05*r) << "caught before the overlap bound";

    // At eq (14)'s lambda = 0.2 the same stack oscillates for ever (no
    // dashpot) without a word, and the ledger balances to the per cent
    Stack stable(contactOnly(1.0), load);
    EXPECT_EQ(stable.run(20000, 0.2*stable.period()), "");
    const auto& ledger = stable.system.energyLedger();
    EXPECT_GT(ledger.sourceWork, 0.0);
    EXPECT_LT(std::abs(ledger.excess()), 0.01*ledger.scale());

    // The check can be switched off: the same unstable run then ends
    // non-finite (or leaves the box)
    Stack unchecked(contactOnly(1.0), load);
    DemChecks off;
    off.energy = false;
    off.maxOverlapFraction = 0.0;
    unchecked.system.setChecks(off);
    const std::string late = unchecked.run(2000, 2.5*unchecked.period());
    EXPECT_TRUE(has(late, "non-finite") || has(late, "left the domain")) << late;
}

// Lubrication, eq (23), at h < h_min is a dashpot c; the explicit step is
// stable below 2 m_eff / c. At 3 m_eff / c the approach reverses and grows:
// the ledger names it (lubrication dissipates, so any growth is from nowhere)
TEST(Detectors, EnergyGrowingAboveTheLubricationBound)
{
    ForceLaws laws;
    LubricationLaw lub;
    lub.parameters = {1e-3, 2e-8, 5e-7};
    laws.lubrication = lub;
    const double pi = fines::colloid::constants::pi;
    const auto run = [&](double stepOverMeffC) {
        Box wide;
        wide.hi = Vector3(1e-4, 1e-4, 1e-4);
        DemSystem pair(wide, laws, false, 5e-7);
        pair.addParticle({0, 2e-6, 2650, {5e-5, 5e-5, 5e-5}, {1e-6, 0, 0}});
        pair.addParticle({1, 2e-6, 2650, {5.401e-5, 5e-5, 5e-5}, {-1e-6, 0, 0}});
        const double meff = 0.5*pair.particles().mass[0];
        const double c = 6.0*pi*1e-3*1e-12*(1.0/2e-8 - 1.0/5e-7);
        try
        {
            for (int s = 0; s < 20; ++s) pair.step(stepOverMeffC*meff/c);
        }
        catch (const SimulationError& e)
        {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::string what = run(3.0);
    EXPECT_TRUE(has(what, "energy grew without a source")) << what;
    EXPECT_TRUE(has(what, "times the lubrication bound")) << what;
    EXPECT_EQ(run(1.0), "");
}

// A soft contact under a load it cannot carry: the overlap at equilibrium
// would be 30% of the radius. Stepped well inside eq (14) (lambda 0.02, with
// a dashpot), the energy is fine; the overlap bound of 5% names the pair.
TEST(Detectors, OverlapAboveTheBound)
{
    Stack soft(contactOnly(0.5), 0.3*r*kn);
    const std::string what = soft.run(10000, 0.02*soft.period());
    EXPECT_TRUE(has(what, "contact overlap above the bound at t = ")) << what;
    EXPECT_TRUE(has(what, "particles id 3 at (1e-05 1e-05 5e-06) m and id 7")) << what;
    EXPECT_TRUE(has(what, "% of the smaller radius 1e-06 m, above the limit of 5%")) << what;
    EXPECT_TRUE(has(what, "k_n = 0.5 N/m")) << what;
    EXPECT_TRUE(has(what, "lambda = 0.02 ")) << what;
    const double overlap = 2.0*r - (soft.system.particles().position[1]
                                    - soft.system.particles().position[0]).norm();
    EXPECT_GT(overlap, 0.05*r);
    EXPECT_LT(overlap, 0.0525*r) << "named at the step it passed the bound";

    // At 2.5% of the radius the same stack is quiet, and the bound is settable
    Stack carried(contactOnly(0.5), 0.025*r*kn);
    EXPECT_EQ(carried.run(10000, 0.02*carried.period()), "");
    Stack strict(contactOnly(0.5), 0.025*r*kn);
    DemChecks checks;
    checks.maxOverlapFraction = 0.02;
    strict.system.setChecks(checks);
    EXPECT_TRUE(has(strict.run(10000, 0.02*strict.period()), "above the limit of 2%"));
}

TEST(Detectors, OverlapWithAWall)
{
    // Pushed into the lower z wall by twenty times what k_n carries at 5% of r
    DemSystem system(wideBox(), contactOnly(0.5), false, 0.25*r);
    system.addParticle({12, r, 2650, Vector3(1e-5, 1e-5, r)});
    system.particles().externalForce[0] = Vector3(0, 0, -1.0*r*kn);
    const double dt = 0.1*std::sqrt(system.particles().mass[0]/kn);
    std::string what;
    try
    {
        for (int s = 0; s < 2000; ++s) system.step(dt);
    }
    catch (const SimulationError& e)
    {
        what = e.what();
    }
    EXPECT_TRUE(has(what, "particle id 12 at (")) << what;
    EXPECT_TRUE(has(what, "overlaps the lower z wall (z = 0 m) by ")) << what;
    EXPECT_TRUE(has(what, "% of the radius 1e-06 m, above the limit of 5%")) << what;
}

// Work supplied from outside is no alarm: a particle accelerated from rest by
// a large external force gains it all as kinetic energy, exactly
TEST(Detectors, ExternalWorkIsASource)
{
    DemSystem system(wideBox(), contactOnly(0.5), false, 0.25*r);
    system.addParticle({1, r, 2650, Vector3(1e-5, 1e-5, 1e-5)});
    system.particles().externalForce[0] = Vector3(1e-9, 0, 0);
    system.particles().externalTorque[0] = Vector3(0, 0, 1e-15);
    for (int s = 0; s < 1000; ++s) system.step(1e-8);
    const auto& ledger = system.energyLedger();
    EXPECT_GT(ledger.energy, 0.0);
    EXPECT_NEAR(ledger.sourceWork, system.kineticEnergy(), 1e-9*ledger.energy);
    EXPECT_NEAR(ledger.excess(), 0.0, 1e-9*ledger.energy);
}

// DLVO attraction (the paper's 0.1% brine: no barrier) and gravity pull a
// particle from 50 nm into contact with a fixed one and with the bed, with
// lubrication: all the kinetic energy it ever has came from DLVO and gravity;
// counted as sources, the ledger stays quiet, not counted it would fire
TEST(Detectors, DlvoAndGravityAreSources)
{
    ForceLaws laws = contactOnly(0.5);
    DlvoLaw dlvo;
    dlvo.parameters.hamaker = 2.02e-21;
    dlvo.parameters.inverseDebyeLength = 1.0/6.05e-10;
    dlvo.parameters.permittivity = fines::colloid::constants::vacuumPermittivity*78.5;
    dlvo.parameters.cutoff = 0.01*r;
    dlvo.particlePotential = -0.03;
    dlvo.wallPotential = -0.03;
    dlvo.range = 2.0*r;
    laws.dlvo = dlvo;
    // A thin liquid, so that the approach takes a few thousand steps
    LubricationLaw lub;
    lub.parameters = {1e-6, 0.01*r, 0.5*r};
    laws.lubrication = lub;
    laws.gravity = GravityLaw{Vector3(0, 0, -9.81), 1000};
    DemSystem system(wideBox(), laws, false, 0.25*r);
    const Vector3 c(1e-5, 1e-5, r + 10e-9);
    system.addParticle({1, r, 2650, c, Vector3::Zero(), Vector3::Zero(), true});
    system.addParticle({2, r, 2650, c + Vector3(2.0*r + 50e-9, 0, 0)});
    system.addParticle({3, 0.8*r, 2650, c + Vector3(0.3*r, 0.2*r, 2.0*r)});
    const double dt = system.timeStepBound(0.1);
    for (int s = 0; s < 20000; ++s) system.step(dt);
    const auto& ledger = system.energyLedger();
    const double h = (system.particles().position[1] - system.particles().position[0]).norm()
                   - 2.0*r;
    EXPECT_LT(h, 0.0) << "DLVO pulled particle 2 into contact";
    EXPECT_GT(ledger.sourceWork, 0.0);
    EXPECT_GT(ledger.sourceWork, 10.0*std::abs(ledger.startEnergy))
        << "the energy came from the sources, not from the start";
    EXPECT_LT(ledger.excess(), 0.0) << "the contact dashpot and lubrication dissipated";
}

// A fixed particle never moves, even under a non-finite force (a fluid that
// blew up): its state stays finite for the other detectors to name the cause
TEST(Detectors, FixedParticleIgnoresNonFiniteForce)
{
    DemSystem system(wideBox(), contactOnly(0.5), false, 0.25*r);
    const Vector3 x(1e-5, 1e-5, 5e-6);
    system.addParticle({4, r, 2650, x, Vector3::Zero(), Vector3::Zero(), true});
    system.particles().externalForce[0] = Vector3(std::nan(""), 0, 0);
    system.particles().externalTorque[0] = Vector3(0, std::nan(""), 0);
    for (int s = 0; s < 3; ++s) system.step(1e-9);
    EXPECT_EQ(system.particles().position[0], x);
    EXPECT_EQ(system.particles().velocity[0], Vector3::Zero());
    EXPECT_EQ(system.particles().angularVelocity[0], Vector3::Zero());
}

TEST(Detectors, LeavingNamesTheWallAndItsPosition)
{
    Box box = wideBox();
    ForceLaws laws;   // nothing stops it
    DemSystem system(box, laws, false, 0.25*r);
    system.addParticle({9, r, 2650, Vector3(1e-5, 1e-5, 1.905e-5), Vector3(0, 0, 1.0)});
    std::string what;
    try
    {
        for (int s = 0; s < 100; ++s) system.step(1e-7);
    }
    catch (const SimulationError& e)
    {
        what = e.what();
    }
    EXPECT_TRUE(has(what, "particle id 9 left the domain through the upper z wall "
                          "at t = 1e-06 s (step 10): position (")) << what;
    EXPECT_TRUE(has(what, "; the wall is at z = 2e-05 m")) << what;
}

// ParticleTimeSeriesWriter(path, continueAfter): a restarted run continues
// the series; the rows after the restart time and a cut-off line go
TEST(ParticleTimeSeries, ContinuesAfterARestart)
{
    std::filesystem::create_directories(FINES_TEST_OUTPUT_DIR);
    const std::string path = std::string(FINES_TEST_OUTPUT_DIR) + "/continued.csv";
    Box box;
    ForceLaws laws;
    DemSystem system(box, laws, false, 0.01);
    system.addParticle({5, 0.01, 2500, {0.5, 0.5, 0.5}, {0.1, 0, 0}});
    {
        ParticleTimeSeriesWriter writer(path);
        for (int k = 0; k < 3; ++k)
        {
            writer.write(system);
            system.step(0.5);
        }
    }
    { std::ofstream(path, std::ios::app) << "1.5,5,0,0.01,0.5"; }   // stopped mid-row
    const auto lines = [&] {
        std::ifstream in(path);
        std::vector<std::string> all;
        for (std::string line; std::getline(in, line);) all.push_back(line);
        return all;
    };
    ASSERT_EQ(lines().size(), 5u);

    // The restart at t = 0.5: rows 0 and 0.5 stay, 1 and the cut one go
    {
        ParticleTimeSeriesWriter writer(path, 0.5);
        writer.write(system);   // t = 1.5
    }
    const auto kept = lines();
    ASSERT_EQ(kept.size(), 4u);
    EXPECT_EQ(kept[0], ParticleTimeSeriesWriter::header());
    EXPECT_EQ(kept[1].rfind("0,5,", 0), 0u) << kept[1];
    EXPECT_EQ(kept[2].rfind("0.5,5,", 0), 0u) << kept[2];
    EXPECT_EQ(kept[3].rfind("1.5,5,", 0), 0u) << kept[3];

    // A missing file starts afresh
    std::filesystem::remove(path);
    { ParticleTimeSeriesWriter(path, 0.5).write(system); }
    EXPECT_EQ(lines().size(), 2u);

    // Another format is refused, naming the file
    { std::ofstream(path) << "t,x\n0,1\n"; }
    try
    {
        ParticleTimeSeriesWriter writer(path, 0.5);
        FAIL() << "a foreign file was continued";
    }
    catch (const std::runtime_error& e)
    {
        EXPECT_TRUE(has(e.what(), "cannot continue the particle time series '" + path
                                  + "': its first line is not the header")) << e.what();
    }
}
