// Golden reference of the LBM-DEM coupling (lbm::CoupledSystem, the step of
// lbmDem): the scene tests/golden/scenes/bedAndFines.json (a fixed bed and two
// free fines on 16 x 24 x 16 cells, contact, DLVO, lubrication and gravity
// on, a body-force drive), built as lbmDem builds it, with every particle's
// hydrodynamic force and torque (eqs (21)-(22) plus the driving pressure
// gradient on its volume), its contact, DLVO and lubrication forces, contact
// torque, position and velocities after 1 and after 20 coupled steps.
// Reference: tests/reference/lbmDem.bedAndFines.json. Run on one OpenMP
// thread (the ctest sets OMP_NUM_THREADS=1): the immersed boundary sums its
// per-thread forces in thread order.
#include "goldenTest.h"

#include "dem/scene.h"
#include "lbm/coupledSystem.h"
#include "lbm/fluidSettings.h"

#include <cmath>

using namespace fines;
using namespace fines::dem;
using fines::golden::Reference;

namespace
{

const std::string sceneName = "tests/golden/scenes/bedAndFines.json";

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
    // One thread, the same sums in the same order: round-off is the only
    // freedom; 1e-9 relative and a floor of 1e-12 of the largest component
    // (the cancellations of opposite contributions over a sphere's cells)
    reference.addVectors("hydrodynamicForce", at, "N", p.externalForce, 1e-9, 1e-12);
    reference.addVectors("hydrodynamicTorque", at, "N m", p.externalTorque, 1e-9, 1e-12);
    reference.addVectors("contactForce", at, "N", p.contactForce, 1e-9, 1e-12, 1e-300);
    reference.addVectors("contactTorque", at, "N m", p.contactTorque, 1e-9, 1e-12, 1e-300);
    reference.addVectors("dlvoForce", at, "N", p.dlvoForce, 1e-9, 1e-12, 1e-300);
    reference.addVectors("lubricationForce", at, "N", p.lubricationForce, 1e-9, 1e-12, 1e-300);
    reference.addVectors("position", at, "m", unwrapped(system), 1e-12, 0.0, 1e-18);
    reference.addVectors("velocity", at, "m/s", p.velocity, 1e-9, 1e-12, 1e-300);
    reference.addVectors("angularVelocity", at, "rad/s", p.angularVelocity, 1e-9, 1e-12, 1e-300);
}

} // namespace

TEST(LbmDem, bedAndFines)
{
    const Scene scene = readScene(std::string(FINES_SOURCE_DIR) + "/" + sceneName);
    const lbm::FluidSettings settings = lbm::readFluid(scene);
    Scene demScene = scene;
    demScene.run.timeStep = 0.0;
    DemSystem system = buildSystem(demScene);

    const lbm::LatticeUnits& units = settings.units;
    lbm::FluidLattice lattice(settings.domain, units.tau);
    const Eigen::Vector3d& g = settings.driveValue;
    lattice.setAcceleration({units.accelerationToLattice(g[0]), units.accelerationToLattice(g[1]),
                             units.accelerationToLattice(g[2])});
    lattice.initialiseUniform(1.0, {0.0, 0.0, 0.0});
    lbm::ImmersedBoundary ib(lattice, units, settings.collision, scene.box.lo);
    lbm::CouplingOptions options;
    options.lambda = scene.run.lambda;
    options.drivingForceDensity = settings.drivingForceDensity();
    lbm::CoupledSystem coupled(lattice, ib, system, units, options);

    Reference reference(golden::referencePath("lbmDem.bedAndFines.json"),
                        "Per-particle forces, torques and states of lbm::CoupledSystem (lbmDem's step) "
                        "on the scene " + sceneName + " after 1 and after 20 coupled steps, one thread",
                        "tests/golden/testLbmDemGolden.cpp (ctest golden.LbmDem.bedAndFines)");
    reference.scene() = {{"file", sceneName},
                         {"document", scene.document},
                         {"timeStep_s", coupled.timeStep()},
                         {"subStepsOfFirstStep", coupled.subStepsFor()}};
    ASSERT_EQ(settings.drive, lbm::FluidSettings::Drive::bodyForce);

    coupled.step();
    addState(reference, system, "step 1");
    coupled.run(19);
    addState(reference, system, "step 20");
    golden::expectMatchesReference(reference);
}
