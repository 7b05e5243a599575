// Scene files: a valid scene builds the system it describes; every bad input
// gets an error naming the file and the key or the particle.
#include "dem/scene.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>

using namespace fines::dem;
using nlohmann::json;

namespace
{

json validScene()
{
    return json::parse(R"({
        "description": "two fines in a periodic box",
        "box": {"lo": [0, 0, 0], "hi": [1e-5, 1e-5, 1e-5],
                "boundaries": ["periodic", "wall", "periodic"]},
        "material": {"density": 2650, "normalStiffness": 0.5, "friction": 0.3,
                     "restitution": 0.9},
        "forces": {
            "contact": true,
            "dlvo": {"hamaker": 2.02e-21, "debyeLength": 6.05e-10, "particlePotential": -0.03},
            "lubrication": {"viscosity": 1e-3, "outerRange": 5e-7},
            "gravity": {"acceleration": [0, -9.81, 0], "fluidDensity": 1000},
            "damping": {"translational": 1e-12}
        },
        "particles": [
            {"id": 1, "radius": 2e-6, "position": [3e-6, 5e-6, 5e-6], "fixed": true},
            {"id": 2, "radius": 2e-6, "position": [7.1e-6, 5e-6, 5e-6], "velocity": [0, 1e-3, 0]}
        ],
        "time": {"step": 5e-9, "end": 1e-6},
        "output": {"interval": 1e-7}
    })");
}

std::string writeScene(const json& scene, const std::string& name)
{
    const std::string dir = std::string(FINES_TEST_OUTPUT_DIR) + "/scenes";
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/" + name + ".json";
    std::ofstream(path) << scene.dump(2);
    return path;
}

// The error a changed scene gets, read and built
std::string errorOf(const std::function<void(json&)>& change, const std::string& name)
{
    json scene = validScene();
    change(scene);
    const std::string path = writeScene(scene, name);
    try
    {
        buildSystem(readScene(path));
    }
    catch (const SceneError& e)
    {
        return e.what();
    }
    return "";
}

} // namespace

TEST(Scene, WallVelocityGoesToItsWall)
{
    json s = validScene();
    s["box"]["wallVelocity"]["y"]["hi"] = {1e-3, 0, -2e-4};
    const Scene scene = readScene(writeScene(s, "movingWall"));
    // index 2 axis + side: the upper y wall is 3, the lower one stays at rest
    EXPECT_EQ(scene.box.wallVelocity[3], Eigen::Vector3d(1e-3, 0, -2e-4));
    EXPECT_TRUE(scene.box.wallVelocity[2].isZero(0.0));
}

TEST(Scene, ValidSceneBuildsItsSystem)
{
    const Scene scene = readScene(writeScene(validScene(), "valid"));
    EXPECT_EQ(scene.box.boundary[1], Boundary::wall);
    ASSERT_TRUE(scene.laws.contact && scene.laws.dlvo && scene.laws.lubrication
                && scene.laws.gravity);
    EXPECT_DOUBLE_EQ(scene.laws.contact->normalStiffness, 0.5);
    // defaults: k_t = 2/7 k_n, cut-offs 1% of the smallest radius, DLVO range = radius
    EXPECT_DOUBLE_EQ(scene.laws.contact->tangentialStiffness, 0.5*2.0/7.0);
    EXPECT_DOUBLE_EQ(scene.laws.dlvo->parameters.cutoff, 2e-8);
    EXPECT_DOUBLE_EQ(scene.laws.dlvo->wallPotential, -0.03);
    // walls at rest unless box.wallVelocity says otherwise
    for (const Eigen::Vector3d& u : scene.box.wallVelocity) EXPECT_TRUE(u.isZero(0.0));
    EXPECT_DOUBLE_EQ(scene.laws.dlvo->range, 2e-6);
    EXPECT_DOUBLE_EQ(scene.laws.lubrication->parameters.innerCutoff, 2e-8);
    EXPECT_DOUBLE_EQ(scene.laws.translationalDamping, 1e-12);
    EXPECT_DOUBLE_EQ(scene.run.outputInterval, 1e-7);
    const DemSystem system = buildSystem(scene);
    ASSERT_EQ(system.particles().size(), 2u);
    EXPECT_EQ(system.particles().id[1], 2);
    EXPECT_TRUE(system.particles().fixed[0]);
    EXPECT_NEAR(system.particles().mass[1], 2650*4.0/3.0*M_PI*8e-18, 1e-25);
}

TEST(Scene, SalinityGivesDebyeLengthByEquation7b)
{
    json scene = validScene();
    scene["forces"]["dlvo"].erase("debyeLength");
    scene["forces"]["dlvo"]["salinity"] = 110.0/58.44;
    const Scene s = readScene(writeScene(scene, "salinity"));
    EXPECT_NEAR(1.0/s.laws.dlvo->parameters.inverseDebyeLength, 7.06e-9, 0.01*7.06e-9);
}

TEST(Scene, SwitchedOffLawsAreAbsent)
{
    json scene = validScene();
    scene["forces"] = json::parse(R"({"contact": false, "dlvo": false})");
    const Scene s = readScene(writeScene(scene, "off"));
    EXPECT_FALSE(s.laws.contact || s.laws.dlvo || s.laws.lubrication || s.laws.gravity);
}

struct BadScene
{
    std::string name;
    std::function<void(json&)> change;
    std::string mentions;
};

class SceneRejects : public ::testing::TestWithParam<BadScene>
{};

void PrintTo(const BadScene& b, std::ostream* os) { *os << b.name; }

TEST_P(SceneRejects, NamingTheKeyOrParticle)
{
    const std::string error = errorOf(GetParam().change, GetParam().name);
    ASSERT_FALSE(error.empty()) << "accepted";
    EXPECT_NE(error.find(GetParam().name + ".json: "), std::string::npos) << error;
    EXPECT_NE(error.find(GetParam().mentions), std::string::npos) << error;
}

INSTANTIATE_TEST_SUITE_P(
    BadScenes, SceneRejects,
    ::testing::Values(
        BadScene{"missingBox", [](json& s) { s.erase("box"); }, "box: missing"},
        BadScene{"missingHamaker", [](json& s) { s["forces"]["dlvo"].erase("hamaker"); },
                 "forces.dlvo.hamaker: missing"},
        BadScene{"hamakerText", [](json& s) { s["forces"]["dlvo"]["hamaker"] = "big"; },
                 "forces.dlvo.hamaker: expected a number (Hamaker constant A132 [J]), got the text \"big\""},
        BadScene{"bothDebye", [](json& s) { s["forces"]["dlvo"]["salinity"] = 50; },
                 "forces.dlvo: give debyeLength or salinity, not both"},
        BadScene{"zeroInnerCutoff",
                 [](json& s) { s["forces"]["lubrication"]["innerCutoff"] = 0.0; },
                 "forces.lubrication.innerCutoff"},
        BadScene{"misspeltKey", [](json& s) { s["forces"]["lubrication"]["outerrange"] = 1e-7; },
                 "forces.lubrication.outerrange: unknown key"},
        BadScene{"unknownSection", [](json& s) { s["forcse"] = json::object(); },
                 "forcse: unknown key"},
        BadScene{"badBoundary", [](json& s) { s["box"]["boundaries"][2] = "open"; },
                 "box.boundaries: entry z must be \"periodic\" or \"wall\""},
        BadScene{"wallVelocityOnPeriodicAxis",
                 [](json& s) { s["box"]["wallVelocity"]["x"]["lo"] = {0, 1e-3, 0}; },
                 "box.wallVelocity.x: the x axis is periodic"},
        BadScene{"wallVelocityNormalToWall",
                 [](json& s) { s["box"]["wallVelocity"]["y"]["hi"] = {1e-3, 2e-4, 0}; },
                 "box.wallVelocity.y.hi: a wall moves in its own plane: the y component "
                 "(normal to the wall) must be 0, got 0.0002 m/s"},
        BadScene{"wallVelocityUnknownSide",
                 [](json& s) { s["box"]["wallVelocity"]["y"]["top"] = {1e-3, 0, 0}; },
                 "box.wallVelocity.y.top: unknown key"},
        BadScene{"wallVelocityTooShort",
                 [](json& s) { s["box"]["wallVelocity"]["y"]["lo"] = {1e-3, 0}; },
                 "box.wallVelocity.y.lo: expected three numbers"},
        BadScene{"badEdlModel", [](json& s) { s["forces"]["dlvo"]["edlModel"] = "dlvo"; },
                 "forces.dlvo.edlModel: expected one of zhang, hhf"},
        BadScene{"zeroRadius", [](json& s) { s["particles"][1]["radius"] = 0; },
                 "particles[1].radius: expected a positive number (radius [m]), got 0"},
        BadScene{"negativeDensity", [](json& s) { s["particles"][0]["density"] = -1; },
                 "particles[0].density: expected a positive number"},
        BadScene{"positionTooShort", [](json& s) { s["particles"][0]["position"] = {1e-6, 2e-6}; },
                 "particles[0].position: expected three numbers"},
        BadScene{"outsideBox", [](json& s) { s["particles"][1]["position"][0] = 1.2e-5; },
                 "particles[1] (id 2): centre outside the box along x"},
        BadScene{"throughWall", [](json& s) { s["particles"][1]["position"][1] = 1e-6; },
                 "particles[1] (id 2): sphere outside the box along y"},
        BadScene{"overlap", [](json& s) { s["particles"][1]["position"][0] = 6.5e-6; },
                 "particles[0] (id 1) and particles[1] (id 2) overlap by"},
        BadScene{"overlapAcrossPeriodicBoundary",
                 [](json& s) {
                     s["particles"][0]["position"][0] = 0.5e-6;
                     s["particles"][1]["position"][0] = 7.0e-6;
                 },
                 "overlap by"},
        BadScene{"stepAboveBound",
                 [](json& s) {
                     s["forces"].erase("lubrication");
                     s["time"]["step"] = 1e-6;
                 },
                 "time.step: the DEM time step 1e-06 s exceeds the bound of eq (14)"},
        // Lubrication at h_min = 2e-8 m is a dashpot of 1.85e-6 kg/s on these
        // 8.9e-14 kg spheres: 12 of them and the wall bound the step to
        // m / sum c = 6.1e-9 s, below eq (14)'s 4.2e-8 s
        BadScene{"stepAboveLubricationBound", [](json& s) { s["time"]["step"] = 1e-8; },
                 "time.step: the DEM time step 1e-08 s exceeds the lubrication bound, "
                 "min m / sum c(h_min) = 6.13426e-09 s"},
        BadScene{"restitutionAboveOne", [](json& s) { s["material"]["restitution"] = 1.5; },
                 "material.restitution: expected a number in (0, 1]"},
        BadScene{"noParticles", [](json& s) { s["particles"] = json::array(); },
                 "particles: the scene has no particles"},
        BadScene{"contactWithoutStiffness", [](json& s) { s["material"].erase("normalStiffness"); },
                 "material.normalStiffness: missing"},
        BadScene{"checksMisspelt", [](json& s) { s["checks"] = {{"maxOverlap", 0.2}}; },
                 "checks.maxOverlap: unknown key"},
        BadScene{"checksNegativeTolerance", [](json& s) { s["checks"] = {{"energyTolerance", -1}}; },
                 "checks.energyTolerance: expected a positive number"},
        BadScene{"checksEnergyText", [](json& s) { s["checks"] = {{"energy", "off"}}; },
                 "checks.energy: expected true or false"},
        BadScene{"unknownLubricationIntegration",
                 [](json& s) { s["forces"]["lubrication"]["integration"] = "exact"; },
                 "forces.lubrication.integration: expected one of explicit, implicit, got \"exact\""},
        BadScene{"unknownLubricationModel",
                 [](json& s) { s["forces"]["lubrication"]["model"] = "resolved"; },
                 "forces.lubrication.model: expected one of paper, corrected, got \"resolved\""},
        BadScene{"correctedWithoutCell",
                 [](json& s) {
                     s["forces"]["lubrication"] = {{"model", "corrected"}, {"viscosity", 1e-3}};
                 },
                 "forces.lubrication.model: \"corrected\" gives its cut-offs in cells: the "
                 "scene needs fluid.spacing or forces.lubrication.cellSize [m]"},
        BadScene{"correctedNegativeCutoff",
                 [](json& s) {
                     s["forces"]["lubrication"] = {{"model", "corrected"}, {"viscosity", 1e-3},
                                                   {"cellSize", 5e-7}, {"normalCutoff", -0.5}};
                 },
                 "forces.lubrication.normalCutoff: expected a number not below zero"},
        BadScene{"correctedNegativeGapOffset",
                 [](json& s) {
                     s["forces"]["lubrication"] = {{"model", "corrected"}, {"viscosity", 1e-3},
                                                   {"cellSize", 5e-7}, {"normalGapOffset", -0.4}};
                 },
                 "forces.lubrication.normalGapOffset: expected a number not below zero"},
        BadScene{"correctedNegativePairTangentialCutoff",
                 [](json& s) {
                     s["forces"]["lubrication"] = {{"model", "corrected"}, {"viscosity", 1e-3},
                                                   {"cellSize", 5e-7},
                                                   {"pairTangentialCutoff", -0.3}};
                 },
                 "forces.lubrication.pairTangentialCutoff: expected a number not below zero"},
        BadScene{"correctedGapOffsetWithoutRange",
                 [](json& s) {
                     s["forces"]["lubrication"] = {{"model", "corrected"}, {"viscosity", 1e-3},
                                                   {"cellSize", 5e-7}, {"normalCutoff", 0},
                                                   {"normalGapOffset", 0.4}};
                 },
                 "forces.lubrication.normalGapOffset: the widened-gap form acts below "
                 "normalCutoff, its range; normalCutoff is 0 (the normal part off)"},
        BadScene{"correctedPocketRangeWithoutPocket",
                 [](json& s) {
                     s["forces"]["lubrication"] = {{"model", "corrected"}, {"viscosity", 1e-3},
                                                   {"cellSize", 5e-7}, {"pocketRange", 8}};
                 },
                 "forces.lubrication.pocketRange: the range of the pocket term, which "
                 "pocketDeficit > 0 switches on"},
        BadScene{"correctedPocketWithoutRange",
                 [](json& s) {
                     s["forces"]["lubrication"] = {{"model", "corrected"}, {"viscosity", 1e-3},
                                                   {"cellSize", 5e-7}, {"pocketDeficit", 17.3}};
                 },
                 "forces.lubrication.pocketRange"},
        BadScene{"correctedWithOuterRange",
                 [](json& s) {
                     s["forces"]["lubrication"]["model"] = "corrected";
                     s["forces"]["lubrication"]["cellSize"] = 5e-7;
                 },
                 "forces.lubrication.outerRange: unknown key"},
        BadScene{"paperWithCutoffInCells",
                 [](json& s) { s["forces"]["lubrication"]["tangentialCutoff"] = 0.5; },
                 "forces.lubrication.tangentialCutoff: unknown key"}),
    [](const ::testing::TestParamInfo<BadScene>& param) { return param.param.name; });

// forces.lubrication.model "corrected": cut-offs in cells of cellSize or of
// fluid.spacing, the defaults waLBerla's 2/3 and 1/2 cell
TEST(Scene, CorrectedLubricationReadsItsCutoffsInCells)
{
    json scene = validScene();
    scene["forces"]["lubrication"] = {{"model", "corrected"}, {"viscosity", 1e-3},
                                      {"innerCutoff", 1e-8}, {"cellSize", 5e-7},
                                      {"tangentialCutoff", 0.25}};
    // below the corrected law's step bound, 3.0e-9 s on these spheres
    scene["time"]["step"] = 1e-9;
    const Scene s = readScene(writeScene(scene, "correctedCellSize"));
    ASSERT_TRUE(s.laws.lubrication);
    const LubricationLaw& l = *s.laws.lubrication;
    EXPECT_EQ(l.model, LubricationLaw::Model::corrected);
    EXPECT_EQ(l.cells.normalCutoff, 2.0 / 3.0);
    EXPECT_EQ(l.cells.tangentialCutoff, 0.25);
    EXPECT_EQ(l.cellSize, 5e-7);
    EXPECT_DOUBLE_EQ(l.corrected().normalCutoff, 5e-7 * 2.0 / 3.0);
    EXPECT_DOUBLE_EQ(l.parameters.outerRange, 5e-7 * 2.0 / 3.0) << "its reach";
    EXPECT_EQ(l.parameters.innerCutoff, 1e-8);
    EXPECT_EQ(l.cells.normalGapOffset, 0.0) << "the cut-off form unless asked for";
    (void)buildSystem(s);

    // the widened-gap form: its widening in cells too, normalCutoff its range
    scene["forces"]["lubrication"]["normalGapOffset"] = 0.4;
    scene["forces"]["lubrication"]["normalCutoff"] = 8;
    const Scene w = readScene(writeScene(scene, "correctedWidenedGap"));
    EXPECT_EQ(w.laws.lubrication->cells.normalGapOffset, 0.4);
    EXPECT_DOUBLE_EQ(w.laws.lubrication->corrected().normalGapOffset, 0.4 * 5e-7);
    EXPECT_DOUBLE_EQ(w.laws.lubrication->parameters.outerRange, 8 * 5e-7) << "its reach";
    EXPECT_FALSE(w.laws.lubrication->cells.pairTangentialCutoff) << "unset: tangentialCutoff";
    EXPECT_DOUBLE_EQ(w.laws.lubrication->corrected().tangentialCutoffOf(2),
                     w.laws.lubrication->corrected().tangentialCutoff);

    // the pair's own tangential cut-off, in cells, part of the reach
    scene["forces"]["lubrication"]["pairTangentialCutoff"] = 12;
    const Scene t = readScene(writeScene(scene, "correctedPairTangential"));
    EXPECT_EQ(t.laws.lubrication->cells.pairTangentialCutoff, 12.0);
    EXPECT_DOUBLE_EQ(t.laws.lubrication->corrected().tangentialCutoffOf(2), 12 * 5e-7);
    EXPECT_DOUBLE_EQ(t.laws.lubrication->corrected().tangentialCutoffOf(1), 0.25 * 5e-7)
        << "the wall keeps tangentialCutoff";
    EXPECT_DOUBLE_EQ(t.laws.lubrication->parameters.outerRange, 12 * 5e-7) << "its reach";
    scene["forces"]["lubrication"].erase("pairTangentialCutoff");

    // the pocket term: its length and range in cells, its range part of the reach
    scene["forces"]["lubrication"]["pocketDeficit"] = 17.3;
    scene["forces"]["lubrication"]["pocketRange"] = 10;
    const Scene k = readScene(writeScene(scene, "correctedPocket"));
    EXPECT_EQ(k.laws.lubrication->cells.pocketDeficit, 17.3);
    EXPECT_DOUBLE_EQ(k.laws.lubrication->corrected().pocketDeficit, 17.3 * 5e-7);
    EXPECT_DOUBLE_EQ(k.laws.lubrication->corrected().pocketRange, 10 * 5e-7);
    EXPECT_DOUBLE_EQ(k.laws.lubrication->parameters.outerRange, 10 * 5e-7) << "its reach";
    scene["forces"]["lubrication"].erase("pocketDeficit");
    scene["forces"]["lubrication"].erase("pocketRange");

    scene["forces"]["lubrication"].erase("cellSize");
    scene["fluid"] = {{"spacing", 2.5e-7}};
    const Scene f = readScene(writeScene(scene, "correctedFluidSpacing"));
    EXPECT_EQ(f.laws.lubrication->cellSize, 2.5e-7);
    EXPECT_EQ(f.laws.lubrication->cells.tangentialCutoff, 0.25);

    // The integration: explicit without the key, implicit on request, for
    // either model; the implicit law has no step bound of its own, so the
    // step above the explicit bound is accepted
    EXPECT_FALSE(f.laws.lubrication->implicit);
    scene["forces"]["lubrication"]["integration"] = "implicit";
    EXPECT_TRUE(readScene(writeScene(scene, "correctedImplicit")).laws.lubrication->implicit);
    scene = validScene();
    scene["forces"]["lubrication"]["integration"] = "implicit";
    scene["time"]["step"] = 1e-8;
    EXPECT_TRUE(readScene(writeScene(scene, "paperImplicit")).laws.lubrication->implicit);

    // "paper" is eq (23), as without the key
    scene = validScene();
    scene["forces"]["lubrication"]["model"] = "paper";
    const Scene p = readScene(writeScene(scene, "paperModel"));
    EXPECT_EQ(p.laws.lubrication->model, LubricationLaw::Model::paper);
    EXPECT_EQ(p.laws.lubrication->parameters.outerRange, 5e-7);
}

// The "checks" section sets the thresholds of the run-time detectors
TEST(Scene, ChecksSetTheDetectors)
{
    json scene = validScene();
    EXPECT_EQ(buildSystem(readScene(writeScene(scene, "defaultChecks"))).checks().maxOverlapFraction,
              DemChecks{}.maxOverlapFraction);
    scene["checks"] = {{"energy", false}, {"energyTolerance", 0.3}, {"maxOverlapFraction", 0.05}};
    const DemSystem system = buildSystem(readScene(writeScene(scene, "checks")));
    EXPECT_FALSE(system.checks().energy);
    EXPECT_EQ(system.checks().energyTolerance, 0.3);
    EXPECT_EQ(system.checks().maxOverlapFraction, 0.05);
}

TEST(Scene, StepAboveBoundRunsWhenAllowed)
{
    json scene = validScene();
    scene["time"]["step"] = 1e-6;
    scene["time"]["allowStepAboveBound"] = true;
    EXPECT_NO_THROW(buildSystem(readScene(writeScene(scene, "allowed"))));
}

TEST(Scene, UnreadableFiles)
{
    EXPECT_THROW(readScene("/nonexistent/scene.json"), SceneError);
    const std::string dir = std::string(FINES_TEST_OUTPUT_DIR) + "/scenes";
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/broken.json") << "{ \"box\": [1, 2, ";
    try
    {
        readScene(dir + "/broken.json");
        FAIL();
    }
    catch (const SceneError& e)
    {
        EXPECT_NE(std::string(e.what()).find("broken.json: not valid JSON"), std::string::npos);
    }
}
