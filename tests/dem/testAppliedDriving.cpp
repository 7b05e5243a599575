// Per-particle driving (appliedForce, appliedTorque) and locks
// (lockTranslation, lockRotation): a free particle under a constant force
// accelerates at F/m (and spins up at T/I), a locked motion stays as it
// starts whatever the load, the ledger counts the applied work, and the keys
// survive the scene file and a restart.
#include "dem/demSystem.h"
#include "dem/scene.h"
#include "dem/sceneWriter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace fines::dem;

namespace
{

constexpr double pi = 3.14159265358979323846;
constexpr double radius = 1e-3, density = 2500;
const double mass = density * 4.0 / 3.0 * pi * radius * radius * radius;
const double inertia = 0.4 * mass * radius * radius;

// A periodic box without any force law: only the applied load acts
DemSystem emptyBox()
{
    Box box;
    box.lo = Vector3(0, 0, 0);
    box.hi = Vector3(0.1, 0.1, 0.1);
    box.boundary = {Boundary::periodic, Boundary::periodic, Boundary::periodic};
    return DemSystem(box, ForceLaws{}, false, 2e-4);
}

ParticleSpec driven(const Vector3& force, const Vector3& torque)
{
    ParticleSpec p;
    p.id = 1;
    p.radius = radius;
    p.density = density;
    p.position = Vector3(0.05, 0.05, 0.05);
    p.appliedForce = force;
    p.appliedTorque = torque;
    return p;
}

// The ledger's excess with the energy of now (the ledger measures it only
// every DemChecks::interval steps)
double ledgerExcess(const DemSystem& system)
{
    const DemSystem::EnergyLedger& l = system.energyLedger();
    return system.kineticEnergy() - l.startEnergy - l.sourceWork;
}

// A scene file of a 1 cm box (periodic but for the z walls), no contact law,
// with the given particle array
std::string sceneFile(const std::string& name, const std::string& particles)
{
    const std::string dir = std::string(FINES_TEST_OUTPUT_DIR) + "/appliedDriving";
    std::filesystem::create_directories(dir);
    const std::string file = dir + "/" + name;
    std::ofstream(file) << R"({"box": {"lo": [0, 0, 0], "hi": [1e-2, 1e-2, 1e-2],
        "boundaries": ["periodic", "periodic", "wall"]}, "material": {"density": 2500},
        "forces": {"contact": false}, "time": {"step": 1e-5, "end": 1e-3}, "particles": )"
                        << particles << "}";
    return file;
}

} // namespace

TEST(AppliedDriving, FreeParticleAcceleratesAtForceOverMass)
{
    DemSystem system = emptyBox();
    const Vector3 F(2e-4, -1e-4, 5e-5), T(1e-7, 0, -3e-7);
    system.addParticle(driven(F, T));
    const double dt = 1e-4;
    const int steps = 200;
    for (int k = 0; k < steps; ++k) system.step(dt);
    const double t = steps * dt;
    const Particles& P = system.particles();
    // Velocity Verlet is exact for a constant force
    const Vector3 v = F / mass * t, w = T / inertia * t;
    const Vector3 x = Vector3(0.05, 0.05, 0.05) + 0.5 * F / mass * t * t;
    EXPECT_LT((P.velocity[0] - v).norm(), 1e-12 * v.norm());
    EXPECT_LT((P.angularVelocity[0] - w).norm(), 1e-12 * w.norm());
    EXPECT_LT((system.unwrappedPosition(0) - x).norm(), 1e-12);
    // The ledger: the kinetic energy is the applied work
    const DemSystem::EnergyLedger& l = system.energyLedger();
    const double kinetic = 0.5 * mass * v.squaredNorm() + 0.5 * inertia * w.squaredNorm();
    EXPECT_NEAR(l.sourceWork, kinetic, 1e-9 * kinetic);
    EXPECT_NEAR(system.kineticEnergy(), kinetic, 1e-9 * kinetic);
}

TEST(AppliedDriving, LockedTranslationStaysPutUnderForce)
{
    DemSystem system = emptyBox();
    ParticleSpec p = driven(Vector3(1e-3, 2e-3, -1e-3), Vector3(0, 2e-7, 0));
    p.lockTranslation = true;
    system.addParticle(p);
    for (int k = 0; k < 100; ++k) system.step(1e-4);
    const Particles& P = system.particles();
    EXPECT_EQ(P.velocity[0], Vector3::Zero());
    EXPECT_EQ(system.unwrappedPosition(0), p.position);
    // Rotation stays free
    EXPECT_NEAR(P.angularVelocity[0].y(), 2e-7 / inertia * 100 * 1e-4, 1e-9);
    EXPECT_NEAR(ledgerExcess(system), 0.0, 1e-9 * system.kineticEnergy());
}

TEST(AppliedDriving, LockedTranslationIsTowedAtItsStartVelocity)
{
    // A locked translation keeps its start velocity whatever the force, as a
    // locked rotation keeps its angular velocity: the particle is towed
    // (the near-contact study's sliding pair holds its gap so), across the
    // periodic boundary too
    DemSystem system = emptyBox();
    ParticleSpec p = driven(Vector3(1e-3, 2e-3, -1e-3), Vector3::Zero());
    p.lockTranslation = true;
    p.velocity = Vector3(8.0, -1.0, 0.5); // x crosses the 0.1 m box
    system.addParticle(p);
    ParticleSpec fixed = driven(Vector3(1e-3, 0, 0), Vector3::Zero());
    fixed.id = 2;
    fixed.fixed = true;
    fixed.velocity = Vector3(1, 1, 1); // a fixed particle stays put
    fixed.position = Vector3(0.02, 0.02, 0.02);
    system.addParticle(fixed);
    const int steps = 100;
    const double dt = 1e-4, t = steps * dt;
    for (int k = 0; k < steps; ++k) system.step(dt);
    const Particles& P = system.particles();
    EXPECT_EQ(P.velocity[0], p.velocity);
    EXPECT_LT((system.unwrappedPosition(0) - (p.position + t * p.velocity)).norm(), 1e-14);
    EXPECT_EQ(P.velocity[1], Vector3::Zero());
    EXPECT_EQ(system.unwrappedPosition(1), fixed.position);
    EXPECT_NEAR(ledgerExcess(system), 0.0, 1e-9 * system.kineticEnergy());
}

TEST(AppliedDriving, LockedRotationKeepsItsAngularVelocity)
{
    DemSystem system = emptyBox();
    ParticleSpec p = driven(Vector3(0, 0, 1e-4), Vector3(1e-6, -2e-6, 3e-6));
    p.lockRotation = true;
    p.angularVelocity = Vector3(5, 0, -1);
    system.addParticle(p);
    for (int k = 0; k < 100; ++k) system.step(1e-4);
    const Particles& P = system.particles();
    EXPECT_EQ(P.angularVelocity[0], p.angularVelocity);
    // Translation stays free
    EXPECT_NEAR(P.velocity[0].z(), 1e-4 / mass * 100 * 1e-4, 1e-12);
    EXPECT_NEAR(ledgerExcess(system), 0.0, 1e-9 * system.kineticEnergy());
}

TEST(AppliedDriving, KeysSurviveTheSceneFile)
{
    const std::string file = sceneFile("scene.json", R"([
        {"radius": 1e-3, "position": [5e-3, 5e-3, 5e-3], "appliedForce": [1e-5, 0, -2e-5],
         "appliedTorque": [0, 3e-9, 0], "lockRotation": true, "angularVelocity": [0, 1, 0]},
        {"radius": 1e-3, "position": [2e-3, 2e-3, 2e-3], "lockTranslation": true}
    ])");
    const Scene scene = readScene(file);
    ASSERT_EQ(scene.particles.size(), 2u);
    EXPECT_EQ(scene.particles[0].appliedForce, Vector3(1e-5, 0, -2e-5));
    EXPECT_EQ(scene.particles[0].appliedTorque, Vector3(0, 3e-9, 0));
    EXPECT_TRUE(scene.particles[0].lockRotation);
    EXPECT_FALSE(scene.particles[0].lockTranslation);
    EXPECT_TRUE(scene.particles[1].lockTranslation);
    EXPECT_EQ(scene.particles[1].appliedForce, Vector3::Zero());
    const std::string back = file + ".back.json";
    writeScene(scene, back);
    const Scene again = readScene(back);
    EXPECT_EQ(sceneToJson(again).dump(), sceneToJson(scene).dump());
    EXPECT_TRUE(sceneToJson(scene).at("particles").at(0).contains("appliedForce"));
}

TEST(AppliedDriving, RestartKeepsTheDrivingAndTheLocks)
{
    const auto make = [] {
        DemSystem s = emptyBox();
        ParticleSpec free = driven(Vector3(1e-4, 0, 0), Vector3(0, 0, 1e-7));
        ParticleSpec locked = driven(Vector3(0, 1e-4, 0), Vector3(1e-7, 0, 0));
        locked.id = 2;
        locked.position = Vector3(0.02, 0.02, 0.02);
        locked.lockTranslation = true;
        locked.lockRotation = true;
        s.addParticle(free);
        s.addParticle(locked);
        return s;
    };
    DemSystem straight = make(), first = make();
    for (int k = 0; k < 100; ++k) straight.step(1e-4);
    for (int k = 0; k < 50; ++k) first.step(1e-4);
    std::stringstream state;
    first.writeState(state);
    DemSystem second = make();
    second.readState(state);
    for (int k = 0; k < 50; ++k) second.step(1e-4);
    for (std::size_t p = 0; p < 2; ++p)
    {
        EXPECT_EQ(second.particles().velocity[p], straight.particles().velocity[p]);
        EXPECT_EQ(second.particles().angularVelocity[p], straight.particles().angularVelocity[p]);
    }
    EXPECT_EQ(second.particles().velocity[1], Vector3::Zero());
    EXPECT_NE(second.particles().velocity[0], Vector3::Zero());
}

TEST(AppliedDriving, BadKeyIsAnError)
{
    const std::string file = sceneFile(
        "bad.json", R"([{"radius": 1e-3, "position": [5e-3, 5e-3, 5e-3], "appliedForce": 3}])");
    try
    {
        (void)readScene(file);
        FAIL() << "no error for a scalar appliedForce";
    }
    catch (const std::exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("appliedForce"), std::string::npos) << e.what();
    }
}
