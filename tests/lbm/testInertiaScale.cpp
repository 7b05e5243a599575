// The inertia scale k (fluid.inertiaScale; dem::scaleInertia): every density
// times k and nu divided by k, mu kept. The lattice step of eq (19) grows by
// k, every force keeps its SI value: the drive on the fluid and on the
// particles, gravity less buoyancy (eq (10)); the masses and moments of
// inertia grow by k, the contact bound of eq (14) by sqrt(k), the lubrication
// dashpot's bound by k. lbmDem's end-to-end check of the steady answer is
// testLbmDemInertiaScale.sh.
#include "lbm/fluidSettings.h"

#include "dem/scene.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

using namespace fines::lbm;
namespace dem = fines::dem;

namespace
{

//- A channel 16 um across z (walls), periodic in x and y, one free 2 um
//  sphere; the fluid section's drive and inertia scale as given
std::string channelScene(const std::string& name, const nlohmann::json& drive, double k)
{
    nlohmann::json fluid = {{"density", 1000}, {"viscosity", 1e-6}, {"spacing", 1e-6},
                            {"tau", 0.8}, {"inertiaScale", k}};
    fluid.update(drive);
    const nlohmann::json scene = {
        {"box",
         {{"lo", {0, 0, 0}},
          {"hi", {1.6e-5, 1.6e-5, 1.6e-5}},
          {"boundaries", {"periodic", "periodic", "wall"}}}},
        {"material", {{"density", 2650}, {"normalStiffness", 0.5}}},
        {"forces",
         {{"gravity", {{"acceleration", {0, 0, -9.81}}, {"fluidDensity", 1000}}},
          {"lubrication", {{"viscosity", 1e-3}, {"innerCutoff", 2e-8}, {"outerRange", 5e-7}}}}},
        {"particles", {{{"radius", 1e-6}, {"position", {8e-6, 8e-6, 8e-6}}}}},
        {"time", {{"end", 1e-4}}},
        {"fluid", fluid}};
    const std::string dir = std::string(FINES_TEST_OUTPUT_DIR) + "/inertiaScale";
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/" + name + ".json";
    std::ofstream(path) << scene.dump(2);
    return path;
}

FluidSettings settingsOf(const std::string& path)
{
    return readFluid(dem::readScene(path));
}

} // namespace

TEST(InertiaScale, LatticeStepGrowsByKAndTheDriveKeepsItsForce)
{
    const double k = 4.0, g = 36.0;
    const nlohmann::json body = {{"bodyForce", {g, 0, 0}}};
    const FluidSettings one = settingsOf(channelScene("body1", body, 1.0));
    const FluidSettings four = settingsOf(channelScene("body4", body, k));
    EXPECT_DOUBLE_EQ(four.units.dt, k * one.units.dt);
    EXPECT_DOUBLE_EQ(four.units.nu, one.units.nu / k);
    EXPECT_DOUBLE_EQ(four.units.rho, k * one.units.rho);
    EXPECT_DOUBLE_EQ(four.physicalDensity(), 1000.0);
    // rho g with the scene's density, the fluid accelerated by g / k
    EXPECT_DOUBLE_EQ(four.drivingForceDensity().x(), 1000.0 * g);
    EXPECT_DOUBLE_EQ(one.drivingForceDensity().x(), 1000.0 * g);
    EXPECT_DOUBLE_EQ(four.fluidAcceleration().x(), g / k);
    EXPECT_DOUBLE_EQ(one.fluidAcceleration().x(), g);

    // Stokes flow: the same peak velocity, the lattice Mach number k times
    const dem::Scene scene = dem::readScene(channelScene("body4", body, k));
    const PeakVelocityEstimate peakOne = poiseuilleEstimate(scene, one);
    const PeakVelocityEstimate peakFour = poiseuilleEstimate(scene, four);
    ASSERT_TRUE(peakOne.valid && peakFour.valid);
    EXPECT_NEAR(peakFour.velocity, peakOne.velocity, 1e-12 * peakOne.velocity);
    EXPECT_NEAR(peakOne.velocity, g * 1.6e-5 * 1.6e-5 / (8.0 * 1e-6), 1e-12);
    EXPECT_NEAR(peakFour.mach, k * peakOne.mach, 1e-12 * peakFour.mach);

    // A pressure gradient is a force density already
    const nlohmann::json gradient = {{"pressureGradient", {-5e4, 0, 0}}};
    const FluidSettings p4 = settingsOf(channelScene("gradient4", gradient, k));
    EXPECT_DOUBLE_EQ(p4.drivingForceDensity().x(), 5e4);
    EXPECT_DOUBLE_EQ(p4.fluidAcceleration().x(), 5e4 / (k * 1000.0));
}

TEST(InertiaScale, ParticlesHeavierByKWithTheSameBuoyantWeight)
{
    const double k = 9.0;
    const nlohmann::json drive = {{"bodyForce", {36, 0, 0}}};
    dem::Scene one = dem::readScene(channelScene("dem1", drive, 1.0));
    dem::Scene nine = one;
    dem::scaleInertia(nine, k);
    EXPECT_DOUBLE_EQ(nine.particles[0].density, k * 2650.0);
    EXPECT_DOUBLE_EQ(nine.laws.gravity->fluidDensity, k * 1000.0);
    EXPECT_DOUBLE_EQ(nine.laws.gravity->acceleration.z(), -9.81 / k);

    one.run.timeStep = nine.run.timeStep = 0.0;
    dem::DemSystem a = dem::buildSystem(one);
    dem::DemSystem b = dem::buildSystem(nine);
    EXPECT_DOUBLE_EQ(b.particles().mass[0], k * a.particles().mass[0]);
    EXPECT_DOUBLE_EQ(b.particles().inertia[0], k * a.particles().inertia[0]);
    EXPECT_NEAR(b.contactStepBound(0.1), std::sqrt(k) * a.contactStepBound(0.1),
                1e-12 * b.contactStepBound(0.1));
    EXPECT_NEAR(b.lubricationStepBound(), k * a.lubricationStepBound(),
                1e-12 * b.lubricationStepBound());

    // From rest, far from the walls, gravity alone: one step gives the
    // momentum W dt, W = (rho_p - rho_f) V g whatever k
    const double dt = 1e-9;
    a.step(dt);
    b.step(dt);
    const double volume = 4.0 / 3.0 * M_PI * 1e-18;
    const double weight = (2650.0 - 1000.0) * volume * 9.81;
    EXPECT_NEAR(a.particles().mass[0] * a.particles().velocity[0].z(), -weight * dt,
                1e-9 * weight * dt);
    EXPECT_NEAR(b.particles().mass[0] * b.particles().velocity[0].z(), -weight * dt,
                1e-9 * weight * dt);
}

TEST(InertiaScale, BelowOneOrNotFiniteIsAnError)
{
    const nlohmann::json drive = {{"bodyForce", {36, 0, 0}}};
    for (const double k : {0.5, 0.0, -2.0})
    {
        const std::string path = channelScene("bad", drive, k);
        try
        {
            settingsOf(path);
            ADD_FAILURE() << "accepted k = " << k;
        }
        catch (const dem::SceneError& e)
        {
            EXPECT_NE(std::string(e.what()).find(
                          "bad.json: fluid.inertiaScale: must be a finite number >= 1"),
                      std::string::npos)
                << e.what();
        }
    }
}
