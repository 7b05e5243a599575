// Scene writer: a scene with every force law on, read, written and read back,
// is the same scene field by field; the comparison itself catches a change of
// one unit in the last place.
#include "dem/scene.h"
#include "dem/sceneWriter.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace fines::dem;
using nlohmann::json;

namespace
{

const char* fullScene = R"({
    "description": "every key the reader knows",
    "box": {"lo": [-1e-6, 0, 0.5e-6], "hi": [1.9e-5, 1e-5, 1.05e-5],
            "boundaries": ["periodic", "wall", "periodic"],
            "wallVelocity": {"y": {"hi": [1.3e-3, 0, -2.1e-4]}}},
    "material": {"density": 2650, "normalStiffness": 0.5, "tangentialStiffness": 0.13,
                 "friction": 0.3, "restitution": 0.9},
    "forces": {
        "contact": true,
        "dlvo": {"hamaker": 2.02e-21, "salinity": 51.3, "valence": 2,
                 "relativePermittivity": 80.1, "edlModel": "hhf",
                 "particlePotential": -0.03, "wallPotential": -0.021,
                 "cutoff": 3e-8, "range": 1.7e-6},
        "lubrication": {"viscosity": 1.002e-3, "innerCutoff": 2.1e-8, "outerRange": 5e-7},
        "gravity": {"acceleration": [0.1, -9.81, 0.3], "fluidDensity": 998.2},
        "damping": {"translational": 1e-12, "rotational": 3e-25}
    },
    "particles": [
        {"id": 7, "radius": 2e-6, "position": [3e-6, 2e-6, 5e-6], "fixed": true},
        {"id": 3, "radius": 1.3e-6, "density": 2100, "position": [7.1e-6, 5e-6, 5.3e-6],
         "velocity": [1e-3, -2e-4, 3e-5], "angularVelocity": [10, -20, 30.5]},
        {"radius": 0.7e-6, "position": [1.3e-5, 6e-6, 0.9e-5]}
    ],
    "lockRotation": true,
    "neighbourSkin": 3.3e-7,
    "time": {"step": 1.1e-8, "end": 1e-6, "lambda": 0.07, "allowStepAboveBound": true},
    "output": {"interval": 1e-7, "directory": "out", "progressInterval": 2.5},
    "fluid": {"density": 1000, "viscosity": 1e-6, "spacing": 5e-7, "tau": 1.0,
              "bodyForce": [3600, 0, 0]}
})";

// One folder per test: ctest runs the tests side by side, and they reuse names
std::string outputDir()
{
    const std::string dir = std::string(FINES_TEST_OUTPUT_DIR) + "/sceneWriter/"
        + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::create_directories(dir);
    return dir;
}

std::string writeText(const std::string& text, const std::string& name)
{
    const std::string path = outputDir() + "/" + name;
    std::ofstream(path) << text;
    return path;
}

// Every difference between two scenes, one line each; empty when equal. Values
// are compared exactly: the writer must reproduce them bit for bit.
std::string differences(const Scene& a, const Scene& b)
{
    std::ostringstream d;
    auto num = [&d](const std::string& what, double x, double y)
    {
        if (!(x == y)) d << what << ": " << x << " != " << y << '\n';
    };
    auto vec = [&num](const std::string& what, const Eigen::Vector3d& x,
                      const Eigen::Vector3d& y)
    {
        for (int k = 0; k < 3; ++k)
            num(what + "[" + std::to_string(k) + "]", x[k], y[k]);
    };
    auto flag = [&d](const std::string& what, bool x, bool y)
    {
        if (x != y) d << what << ": " << x << " != " << y << '\n';
    };

    vec("box.lo", a.box.lo, b.box.lo);
    vec("box.hi", a.box.hi, b.box.hi);
    for (int k = 0; k < 3; ++k)
    {
        flag("box.boundaries[" + std::to_string(k) + "]", a.box.periodic(k),
             b.box.periodic(k));
    }
    for (std::size_t w = 0; w < 6; ++w)
    {
        vec("box.wallVelocity[" + std::to_string(w) + "]", a.box.wallVelocity[w],
            b.box.wallVelocity[w]);
    }

    const ForceLaws &la = a.laws, &lb = b.laws;
    flag("contact", la.contact.has_value(), lb.contact.has_value());
    if (la.contact && lb.contact)
    {
        num("normalStiffness", la.contact->normalStiffness, lb.contact->normalStiffness);
        num("tangentialStiffness", la.contact->tangentialStiffness,
            lb.contact->tangentialStiffness);
        num("friction", la.contact->friction, lb.contact->friction);
        num("restitution", la.contact->restitution, lb.contact->restitution);
    }
    flag("dlvo", la.dlvo.has_value(), lb.dlvo.has_value());
    if (la.dlvo && lb.dlvo)
    {
        const auto &pa = la.dlvo->parameters, &pb = lb.dlvo->parameters;
        num("hamaker", pa.hamaker, pb.hamaker);
        num("inverseDebyeLength", pa.inverseDebyeLength, pb.inverseDebyeLength);
        num("permittivity", pa.permittivity, pb.permittivity);
        flag("edlModel", pa.edlModel == fines::colloid::EdlModel::hhf,
             pb.edlModel == fines::colloid::EdlModel::hhf);
        num("cutoff", pa.cutoff, pb.cutoff);
        num("particlePotential", la.dlvo->particlePotential, lb.dlvo->particlePotential);
        num("wallPotential", la.dlvo->wallPotential, lb.dlvo->wallPotential);
        num("range", la.dlvo->range, lb.dlvo->range);
    }
    flag("lubrication", la.lubrication.has_value(), lb.lubrication.has_value());
    if (la.lubrication && lb.lubrication)
    {
        const auto &pa = la.lubrication->parameters, &pb = lb.lubrication->parameters;
        num("viscosity", pa.viscosity, pb.viscosity);
        num("innerCutoff", pa.innerCutoff, pb.innerCutoff);
        num("outerRange", pa.outerRange, pb.outerRange);
        flag("lubrication.implicit", la.lubrication->implicit, lb.lubrication->implicit);
        flag("lubrication.model", la.lubrication->model == LubricationLaw::Model::corrected,
             lb.lubrication->model == LubricationLaw::Model::corrected);
        num("normalCutoff", la.lubrication->cells.normalCutoff, lb.lubrication->cells.normalCutoff);
        num("tangentialCutoff", la.lubrication->cells.tangentialCutoff,
            lb.lubrication->cells.tangentialCutoff);
        num("normalGapOffset", la.lubrication->cells.normalGapOffset,
            lb.lubrication->cells.normalGapOffset);
        flag("pairTangentialCutoff", la.lubrication->cells.pairTangentialCutoff.has_value(),
             lb.lubrication->cells.pairTangentialCutoff.has_value());
        if (la.lubrication->cells.pairTangentialCutoff && lb.lubrication->cells.pairTangentialCutoff)
            num("pairTangentialCutoff", *la.lubrication->cells.pairTangentialCutoff,
                *lb.lubrication->cells.pairTangentialCutoff);
        num("pocketDeficit", la.lubrication->cells.pocketDeficit,
            lb.lubrication->cells.pocketDeficit);
        num("pocketRange", la.lubrication->cells.pocketRange, lb.lubrication->cells.pocketRange);
        num("cellSize", la.lubrication->cellSize, lb.lubrication->cellSize);
    }
    flag("gravity", la.gravity.has_value(), lb.gravity.has_value());
    if (la.gravity && lb.gravity)
    {
        vec("gravity.acceleration", la.gravity->acceleration, lb.gravity->acceleration);
        num("gravity.fluidDensity", la.gravity->fluidDensity, lb.gravity->fluidDensity);
    }
    num("damping.translational", la.translationalDamping, lb.translationalDamping);
    num("damping.rotational", la.rotationalDamping, lb.rotationalDamping);

    flag("lockRotation", a.lockRotation, b.lockRotation);
    num("neighbourSkin", a.neighbourSkin, b.neighbourSkin);

    if (a.particles.size() != b.particles.size())
    {
        d << "particle count: " << a.particles.size() << " != " << b.particles.size()
          << '\n';
    }
    for (std::size_t k = 0; k < std::min(a.particles.size(), b.particles.size()); ++k)
    {
        const ParticleSpec &p = a.particles[k], &q = b.particles[k];
        const std::string n = "particles[" + std::to_string(k) + "].";
        if (p.id != q.id) d << n << "id: " << p.id << " != " << q.id << '\n';
        num(n + "radius", p.radius, q.radius);
        num(n + "density", p.density, q.density);
        vec(n + "position", p.position, q.position);
        vec(n + "velocity", p.velocity, q.velocity);
        vec(n + "angularVelocity", p.angularVelocity, q.angularVelocity);
        flag(n + "fixed", p.fixed, q.fixed);
    }

    const RunControl &ra = a.run, &rb = b.run;
    num("time.step", ra.timeStep, rb.timeStep);
    num("time.end", ra.endTime, rb.endTime);
    num("time.lambda", ra.lambda, rb.lambda);
    flag("time.allowStepAboveBound", ra.allowStepAboveBound, rb.allowStepAboveBound);
    num("output.interval", ra.outputInterval, rb.outputInterval);
    if (ra.outputDirectory != rb.outputDirectory) d << "output.directory differs\n";
    num("output.progressInterval", ra.progressInterval, rb.progressInterval);

    for (const char* section : {"description", "fluid"})
    {
        if (a.document.value(section, json()) != b.document.value(section, json()))
        {
            d << section << " section differs\n";
        }
    }
    return d.str();
}

Scene roundTrip(const Scene& scene, const std::string& name, const json& fluid = nullptr)
{
    const std::string path = outputDir() + "/" + name;
    writeScene(scene, path, fluid);
    return readScene(path);
}

} // namespace

TEST(SceneWriter, RoundTripReproducesEveryField)
{
    const Scene original = readScene(writeText(fullScene, "full.json"));
    ASSERT_TRUE(original.laws.contact && original.laws.dlvo &&
                original.laws.lubrication && original.laws.gravity);
    const Scene back = roundTrip(original, "fullBack.json");
    EXPECT_EQ(differences(original, back), "");
    // And once more: the written file is a fixed point
    EXPECT_EQ(sceneToJson(back).dump(), sceneToJson(original).dump());
}

TEST(SceneWriter, CorrectedLubricationRoundTrips)
{
    // The cut-offs in cells and the cell (here fluid.spacing) are written
    // as read: the cut-offs in metres come back bit for bit
    json doc = json::parse(fullScene);
    doc["forces"]["lubrication"] = {{"model", "corrected"}, {"viscosity", 1.002e-3},
                                    {"innerCutoff", 2.1e-8}, {"normalCutoff", 0.6667},
                                    {"tangentialCutoff", 0.3}, {"normalGapOffset", 0.4},
                                    {"pairTangentialCutoff", 0.6}, {"pocketDeficit", 17.3},
                                    {"pocketRange", 8}, {"integration", "implicit"}};
    const Scene original = readScene(writeText(doc.dump(), "corrected.json"));
    ASSERT_TRUE(original.laws.lubrication->implicit);
    const Scene back = roundTrip(original, "correctedBack.json");
    EXPECT_EQ(differences(original, back), "");
    EXPECT_EQ(back.laws.lubrication->cellSize, 5e-7);
    EXPECT_EQ(sceneToJson(back).dump(), sceneToJson(original).dump());
}

TEST(SceneWriter, ComparisonCatchesOneUnitInTheLastPlace)
{
    const Scene original = readScene(writeText(fullScene, "full.json"));
    Scene changed = original;
    changed.particles[1].position[2] =
        std::nextafter(changed.particles[1].position[2], 1.0);
    EXPECT_NE(differences(original, roundTrip(changed, "changed.json"))
                  .find("particles[1].position[2]"),
              std::string::npos);

    changed = original;
    changed.laws.dlvo->parameters.inverseDebyeLength *= 1.0 + 1e-15;
    EXPECT_NE(differences(original, roundTrip(changed, "changedDebye.json"))
                  .find("inverseDebyeLength"),
              std::string::npos);

    changed = original;
    changed.laws.lubrication.reset();
    EXPECT_NE(differences(original, roundTrip(changed, "noLubrication.json"))
                  .find("lubrication"),
              std::string::npos);
}

TEST(SceneWriter, DerivedMembersReadBackBitForBit)
{
    // kappa and eps_0 eps_r are stored derived (1/debyeLength, eps_0 eps_r):
    // for about one value in seven the plain inverse reads back one unit in
    // the last place off, so many values are tried, not one lucky one
    json doc = json::parse(fullScene);
    json& dlvo = doc["forces"]["dlvo"];
    dlvo.erase("salinity");
    dlvo.erase("valence");
    for (int k = 0; k < 200; ++k)
    {
        dlvo["debyeLength"] = 6.05e-10 * (1.0 + 0.0137 * k);
        dlvo["relativePermittivity"] = 60.0 * (1.0 + 0.0131 * k);
        const Scene scene = readScene(writeText(doc.dump(), "derived.json"));
        ASSERT_EQ(differences(scene, roundTrip(scene, "derivedBack.json")), "")
            << "k = " << k;
    }
}

TEST(SceneWriter, DerivedMembersNotFromAFileComeWithinOneUnitInTheLastPlace)
{
    // Not every double is 1/x or eps_0 x of a double: a kappa computed
    // elsewhere (from a salinity, say) comes back as the nearest one
    Scene scene = readScene(writeText(fullScene, "full.json"));
    auto& p = scene.laws.dlvo->parameters;
    int exact = 0;
    for (int k = 0; k < 200; ++k)
    {
        p.inverseDebyeLength = 1.1e9 * (1.0 + 0.0137 * k);
        p.permittivity = 6.9e-10 * (1.0 + 0.0131 * k);
        const Scene back = roundTrip(scene, "derived.json");
        const auto& q = back.laws.dlvo->parameters;
        EXPECT_NEAR(q.inverseDebyeLength, p.inverseDebyeLength,
                    2.3e-16 * p.inverseDebyeLength);
        EXPECT_NEAR(q.permittivity, p.permittivity, 2.3e-16 * p.permittivity);
        exact += q.inverseDebyeLength == p.inverseDebyeLength &&
                 q.permittivity == p.permittivity;
    }
    EXPECT_GT(exact, 100);
}

TEST(SceneWriter, FluidSectionIsKeptOrReplaced)
{
    const Scene original = readScene(writeText(fullScene, "full.json"));
    EXPECT_EQ(sceneToJson(original).at("fluid"), original.document.at("fluid"));

    // A scene without a time step takes the lattice's (it then needs the fluid)
    Scene lattice = original;
    lattice.run.timeStep = 0.0;
    const json fluid = {{"density", 998.0},
                        {"viscosity", 1.1e-6},
                        {"spacing", 2.5e-7},
                        {"tau", 0.8},
                        {"bodyForce", {500.0, 0.0, 0.0}}};
    const Scene back = roundTrip(lattice, "fluid.json", fluid);
    EXPECT_EQ(back.document.at("fluid"), fluid);
    EXPECT_EQ(back.run.timeStep, 0.0);
    EXPECT_FALSE(sceneToJson(lattice).at("time").contains("step"));
}

TEST(SceneWriter, LawsSwitchedOffStayOff)
{
    Scene scene = readScene(writeText(fullScene, "full.json"));
    scene.laws.contact.reset();
    scene.laws.dlvo.reset();
    scene.laws.gravity.reset();
    scene.document.erase("fluid");
    const Scene back = roundTrip(scene, "off.json");
    EXPECT_EQ(differences(scene, back), "");
    EXPECT_FALSE(back.laws.contact.has_value());
    EXPECT_FALSE(back.document.contains("fluid"));
}

TEST(SceneWriter, UnwritableFileIsAnError)
{
    const Scene scene = readScene(writeText(fullScene, "full.json"));
    EXPECT_THROW(writeScene(scene, outputDir() + "/no/such/folder/scene.json"),
                 SceneError);
}
