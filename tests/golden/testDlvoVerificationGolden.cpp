// Golden reference of the DEM trajectory of the dlvoVerification tutorial's
// scenes (tutorials/dlvoVerification/scenes/*.json: one free particle beside
// one to four fixed ones, contact and DLVO): the scene read and built as
// demRun does (readScene, buildSystem, its time step), run to endFraction of
// its end time, with every particle's position, velocity, angular velocity
// and DLVO and contact force at a few times. References:
// tests/reference/dlvoVerification.<case>.json.
#include "goldenTest.h"

#include "dem/scene.h"

#include <cmath>

using namespace fines;
using namespace fines::dem;
using fines::golden::Reference;

namespace
{

//- The part of each scene's run kept: the approach under DLVO, before any
//  contact (at the capture into contact the trajectory turns sensitive: a
//  start moved by 1e-15 relative changes the velocity after the bounce by
//  1e-4), well under a second a case
constexpr double endFraction = 0.25;
constexpr int samples = 5;

std::vector<Vector3> unwrapped(const DemSystem& system)
{
    std::vector<Vector3> x;
    for (std::size_t i = 0; i < system.particles().size(); ++i)
    {
        x.push_back(system.unwrappedPosition(i));
    }
    return x;
}

void addState(Reference& reference, const DemSystem& system, const std::string& at)
{
    const Particles& p = system.particles();
    // A single free particle in a conservative field: the trajectory is not
    // chaotic before it reaches a contact (endFraction), and round-off grows
    // slowly: a start moved by 1e-15 relative stays within these. Positions
    // to 1e-10 relative (5e-16 m in the 10 um box, 1e-9 of the distance
    // travelled); velocities and forces to 1e-9, with a floor of 1e-11 of
    // the largest component for the components that vanish by symmetry.
    reference.addVectors("position", at, "m", unwrapped(system), 1e-10, 0.0, 1e-17);
    reference.addVectors("velocity", at, "m/s", p.velocity, 1e-9, 1e-11);
    reference.addVectors("angularVelocity", at, "rad/s", p.angularVelocity, 1e-9, 1e-11, 1e-300);
    reference.addVectors("dlvoForce", at, "N", p.dlvoForce, 1e-9, 1e-11, 1e-300);
    reference.addVectors("contactForce", at, "N", p.contactForce, 1e-9, 1e-11, 1e-300);
}

void checkCase(const std::string& name)
{
    const std::string file = std::string(FINES_SOURCE_DIR) + "/tutorials/dlvoVerification/scenes/"
                             + name + ".json";
    Scene scene = readScene(file);
    DemSystem system = buildSystem(scene);
    const double dt = scene.run.timeStep;
    const long steps = std::lround(endFraction*scene.run.endTime/dt);

    Reference reference(golden::referencePath("dlvoVerification." + name + ".json"),
                        "DEM trajectory of the dlvoVerification scene " + name
                            + " (demRun's readScene, buildSystem and step) over "
                            + std::to_string(steps) + " steps, the state at " + std::to_string(samples)
                            + " times",
                        "tests/golden/testDlvoVerificationGolden.cpp (ctest golden.DlvoVerification."
                            + name + ")");
    reference.scene() = {{"file", "tutorials/dlvoVerification/scenes/" + name + ".json"},
                         {"steps", steps},
                         {"document", scene.document}};

    system.prepare();
    addState(reference, system, "step 0");
    for (int k = 1; k <= samples; ++k)
    {
        const long until = steps*k/samples;
        while (system.stepCount() < until) system.step(dt);
        addState(reference, system, "step " + std::to_string(until));
    }
    golden::expectMatchesReference(reference);
}

} // namespace

TEST(DlvoVerification, twoParticleAttractive) { checkCase("twoParticleAttractive"); }
TEST(DlvoVerification, twoParticleRepulsive) { checkCase("twoParticleRepulsive"); }
TEST(DlvoVerification, threeParticle) { checkCase("threeParticle"); }
TEST(DlvoVerification, fourParticle) { checkCase("fourParticle"); }
TEST(DlvoVerification, fiveParticle) { checkCase("fiveParticle"); }
TEST(DlvoVerification, threeParticleRepulsive) { checkCase("threeParticleRepulsive"); }
TEST(DlvoVerification, fourParticleRepulsive) { checkCase("fourParticleRepulsive"); }
