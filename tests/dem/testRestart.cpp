// DemSystem::writeState / readState: a restored system continues bit-for-bit
// as the uninterrupted one (N steps against N/2, save, load into a fresh
// system, N/2), and a state that does not belong to the system is refused
// with a message that says why.
#include "dem/demSystem.h"

#include "colloid/constants.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

using namespace fines::dem;

namespace
{

constexpr double radius = 1e-6;

// Everything a state has to carry: contacts with tangential history and
// dashpots, DLVO attraction, lubrication, gravity, walls across z, periodic
// x and y (images), rotation, fixed particles, and an external force that a
// coupling sets from the state before each step (Stokes drag towards a flow)
struct RestartScene
{
    Box box;
    ForceLaws laws;

    RestartScene()
    {
        box.hi = Vector3(10e-6, 10e-6, 8e-6);
        box.boundary = {Boundary::periodic, Boundary::periodic, Boundary::wall};
        laws.contact = ContactLaw{5e-2, 2.0/7.0*5e-2, 0.4, 0.5};
        DlvoLaw dlvo;
        dlvo.parameters.hamaker = 1e-20;
        dlvo.parameters.inverseDebyeLength = 1.0/1e-9;
        dlvo.parameters.permittivity = fines::colloid::constants::vacuumPermittivity*78.5;
        dlvo.parameters.cutoff = 0.01*radius;
        dlvo.particlePotential = -0.01;
        dlvo.wallPotential = -0.01;
        dlvo.range = 0.2*radius;
        laws.dlvo = dlvo;
        LubricationLaw lub;
        // A thin lubricant and a centrifuge's gravity: the step stays near
        // eq (14)'s and the particles settle onto the fixed layer and are
        // dragged along it within a few thousand steps
        lub.parameters = {1e-5, 0.01*radius, 0.1*radius};
        laws.lubrication = lub;
        laws.gravity = GravityLaw{Vector3(0, 0, -9.81e4), 1000};
    }

    DemSystem system(bool withParticles = true) const
    {
        DemSystem s(box, laws, false, 0.25*radius);
        if (withParticles) addParticles(s);
        return s;
    }

    // A lattice of spheres 2.3 r apart with random radii and velocities; the
    // bottom layer fixed
    static void addParticles(DemSystem& s)
    {
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        long id = 100;
        for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
        {
            const Vector3 x((i + 0.5)*2.5e-6, (j + 0.5)*2.5e-6, 1.05e-6 + k*2.3e-6);
            s.addParticle({id++, radius*(0.9 + 0.05*u(rng)), 2650, x,
                           Vector3(u(rng), u(rng), u(rng))*0.02,
                           Vector3(u(rng), u(rng), u(rng))*1e4, k == 0});
        }
    }
};

// What a coupling does before each step
void setExternalForces(DemSystem& s)
{
    Particles& P = s.particles();
    const Vector3 flow(0.05, 0.01, 0.0);
    const double mu = 1e-3;
    for (std::size_t p = 0; p < P.size(); ++p)
    {
        const double c = 6.0*fines::colloid::constants::pi*mu*P.radius[p];
        P.externalForce[p] = c*(flow - P.velocity[p]);
        P.externalTorque[p] = -8.0*fines::colloid::constants::pi*mu*std::pow(P.radius[p], 3)
                            *P.angularVelocity[p];
    }
}

void advance(DemSystem& s, int steps, double dt)
{
    for (int k = 0; k < steps; ++k)
    {
        setExternalForces(s);
        s.step(dt);
    }
}

std::string stateOf(const DemSystem& s)
{
    std::ostringstream out(std::ios::binary);
    s.writeState(out);
    return out.str();
}

double stepOf(const DemSystem& s)
{
    return 0.5*s.timeStepBound(0.2);
}

void expectIdentical(const DemSystem& a, const DemSystem& b)
{
    ASSERT_EQ(a.particles().size(), b.particles().size());
    EXPECT_EQ(a.time(), b.time());
    EXPECT_EQ(a.stepCount(), b.stepCount());
    EXPECT_EQ(a.neighbours().builds(), b.neighbours().builds());
    const Particles& P = a.particles();
    const Particles& Q = b.particles();
    for (std::size_t p = 0; p < P.size(); ++p)
    {
        EXPECT_EQ(P.position[p], Q.position[p]) << "particle " << p;
        EXPECT_EQ(P.velocity[p], Q.velocity[p]) << "particle " << p;
        EXPECT_EQ(P.angularVelocity[p], Q.angularVelocity[p]) << "particle " << p;
        EXPECT_EQ(P.image[p], Q.image[p]) << "particle " << p;
        EXPECT_EQ(P.contactForce[p], Q.contactForce[p]) << "particle " << p;
        EXPECT_EQ(P.lubricationForce[p], Q.lubricationForce[p]) << "particle " << p;
        EXPECT_EQ(P.dlvoForce[p], Q.dlvoForce[p]) << "particle " << p;
        EXPECT_EQ(a.totalForce(p), b.totalForce(p)) << "particle " << p;
    }
    EXPECT_EQ(a.energyLedger().excess(), b.energyLedger().excess());
    // and everything else the state holds
    EXPECT_TRUE(stateOf(a) == stateOf(b)) << "the written states differ";
}

} // namespace

TEST(Restart, ContinuesBitForBit)
{
    const RestartScene setup;
    DemSystem whole = setup.system();
    const double dt = stepOf(whole);
    const int steps = 4000;

    DemSystem firstHalf = setup.system();
    advance(firstHalf, steps/2, dt);

    // The state at the save is a rich one: contacts with tangential history,
    // particles that crossed the periodic boundaries
    int sticking = 0, wrapped = 0;
    for (const NeighbourPair& pair : firstHalf.neighbours().pairs())
    {
        sticking += pair.tangentialDisplacement.squaredNorm() > 0.0;
    }
    for (const auto& image : firstHalf.particles().image) wrapped += image.cwiseAbs().sum() > 0;
    EXPECT_GT(sticking, 5) << "the test needs contacts with history at the save";
    EXPECT_GT(wrapped, 3) << "the test needs particles that wrapped before the save";
    const long buildsAtSave = firstHalf.neighbours().builds();

    std::stringstream file(std::ios::in | std::ios::out | std::ios::binary);
    firstHalf.writeState(file);

    // Restored into a system built from the same setup, particles included
    DemSystem restored = setup.system();
    restored.readState(file);
    advance(restored, steps - steps/2, dt);
    EXPECT_GT(restored.neighbours().builds(), buildsAtSave + 2)
        << "the list must be rebuilt after the restart for the test to see histories carried";

    advance(whole, steps, dt);
    expectIdentical(whole, restored);

    // and into one without particles
    file.clear();
    file.seekg(0);
    DemSystem empty = setup.system(false);
    empty.readState(file);
    advance(empty, steps - steps/2, dt);
    expectIdentical(whole, empty);
}

// With the implicit lubrication (its gaps are listed anew from the restored
// positions), and a state of the explicit one is refused
TEST(Restart, ImplicitLubricationContinuesBitForBit)
{
    RestartScene setup;
    setup.laws.lubrication->implicit = true;
    DemSystem whole = setup.system();
    const double dt = stepOf(whole);
    const int steps = 2000;
    DemSystem firstHalf = setup.system();
    advance(firstHalf, steps/2, dt);
    std::istringstream in(stateOf(firstHalf), std::ios::binary);
    DemSystem restored = setup.system(false);
    restored.readState(in);
    advance(restored, steps - steps/2, dt);
    advance(whole, steps, dt);
    expectIdentical(whole, restored);

    const RestartScene explicitSetup;
    DemSystem implicitSystem = setup.system();
    std::istringstream explicitState(stateOf(explicitSetup.system()), std::ios::binary);
    try
    {
        implicitSystem.readState(explicitState);
        ADD_FAILURE() << "an explicit lubrication's state was accepted";
    }
    catch (const std::runtime_error& e)
    {
        EXPECT_NE(std::string(e.what()).find("where this system has laws.lubrication.implicit"),
                  std::string::npos) << e.what();
    }
}

// A state saved before the first step (no neighbour list yet) restores too
TEST(Restart, StateBeforeTheFirstStep)
{
    const RestartScene setup;
    DemSystem a = setup.system();
    DemSystem b = setup.system(false);
    std::istringstream in(stateOf(a), std::ios::binary);
    b.readState(in);
    const double dt = stepOf(a);
    advance(a, 50, dt);
    advance(b, 50, dt);
    expectIdentical(a, b);
}

namespace
{

std::string readError(DemSystem& into, const std::string& bytes)
{
    std::istringstream in(bytes, std::ios::binary);
    try
    {
        into.readState(in, "checkpoint.bin");
    }
    catch (const std::runtime_error& e)
    {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST(Restart, RefusesAForeignState)
{
    const RestartScene setup;
    DemSystem saved = setup.system();
    advance(saved, 20, stepOf(saved));
    const std::string state = stateOf(saved);
    const std::vector<Vector3> before = setup.system().particles().position;

    DemSystem target = setup.system();
    std::string what = readError(target, "not a state at all, just text");
    EXPECT_NE(what.find("checkpoint.bin: not a DEM state"), std::string::npos) << what;

    what = readError(target, state.substr(0, state.size()/2));
    EXPECT_NE(what.find("checkpoint.bin: the file ends"), std::string::npos) << what;
    EXPECT_NE(what.find("truncated"), std::string::npos) << what;
    EXPECT_EQ(target.particles().position, before) << "a failed read leaves the system as it was";
    EXPECT_EQ(target.time(), 0.0);

    std::string newer = state;
    newer[8] = 3;   // the version
    what = readError(target, newer);
    EXPECT_NE(what.find("version 3, this build reads version 2"), std::string::npos) << what;

    // Another contact stiffness: the item is named with both values
    RestartScene stiffer;
    stiffer.laws.contact->normalStiffness = 0.1;
    DemSystem other = stiffer.system();
    what = readError(other, state);
    EXPECT_NE(what.find("laws.contact.normalStiffness is 0.05 in the state and 0.1 here"),
              std::string::npos) << what;

    // Another law switched on
    RestartScene damped;
    damped.laws.lubrication.reset();
    DemSystem noLubrication = damped.system();
    what = readError(noLubrication, state);
    EXPECT_NE(what.find("laws.lubrication is 1 in the state and 0 here"), std::string::npos)
        << what;

    // Other particles
    DemSystem fewer(setup.box, setup.laws, false, 0.25*radius);
    fewer.addParticle({100, radius, 2650, Vector3(5e-6, 5e-6, 4e-6)});
    what = readError(fewer, state);
    EXPECT_NE(what.find("the state has 48 particles, this system 1"), std::string::npos) << what;

    // Same count, the ids of another scene
    const DemSystem reference = setup.system();
    DemSystem otherIds(setup.box, setup.laws, false, 0.25*radius);
    for (std::size_t p = 0; p < reference.particles().size(); ++p)
    {
        otherIds.addParticle({long(p), reference.particles().radius[p], 2650,
                              reference.particles().position[p]});
    }
    what = readError(otherIds, state);
    EXPECT_NE(what.find("particle 0 has id 100 in the state and 0 here"), std::string::npos)
        << what;
}
