// The comparer and writer of the golden references (golden.h): a file written
// reads back equal; a value moved beyond its tolerance, a NaN, another scene,
// another particle count, a missing quantity or file each give a message
// naming what differs; the file keeps the doubles exactly.
#include "golden.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

using fines::golden::Quantity;
using fines::golden::Reference;

namespace
{

class GoldenComparer : public ::testing::Test
{
protected:
    void SetUp() override
    {
        // These tests compare; the environment of a regenerating run must not
        // turn them into writers
        ::unsetenv("FINES_REGENERATE_GOLDEN");
        std::filesystem::create_directories(FINES_TEST_OUTPUT_DIR);
    }

    std::string path(const std::string& name) const
    {
        return std::string(FINES_TEST_OUTPUT_DIR) + "/" + name;
    }

    //- Two particles' forces and one scalar, written to the file name
    Reference make(const std::string& name, double fx = 1.5e-12, double hamaker = 2e-21) const
    {
        Reference r(path(name), "a test reference", "tests/golden/testGolden.cpp");
        r.scene() = {{"hamaker", hamaker}, {"particles", 2}};
        r.addVectors("force", "step 0", "N",
                     {Eigen::Vector3d(fx, -2.0/3.0*1e-12, 0.0), Eigen::Vector3d(-fx, 1e-30, 7e-13)},
                     1e-9, 1e-12);
        r.add(Quantity{"energy", "step 0", "J", {1e-9, 0.0}, {{0.1}, {0.2}}});
        return r;
    }

    void write(const Reference& r) const
    {
        std::ofstream(r.path()) << fines::golden::formatJson(r.toJson());
    }
};

bool contains(const std::vector<std::string>& messages, const std::string& text)
{
    for (const std::string& m : messages)
    {
        if (m.find(text) != std::string::npos) return true;
    }
    return false;
}

} // namespace

TEST_F(GoldenComparer, AWrittenFileReadsBackEqual)
{
    const Reference r = make("equal.json");
    write(r);
    EXPECT_TRUE(r.compareOrWrite().empty());
}

TEST_F(GoldenComparer, AValueBeyondItsToleranceIsNamed)
{
    write(make("moved.json"));
    const auto messages = make("moved.json", 1.5e-12*(1.0 + 1e-6)).compareOrWrite();
    ASSERT_EQ(messages.size(), 2u);
    EXPECT_TRUE(contains(messages, "moved.json: quantity force at step 0, particle 0, component x: "
                                   "1.5000015e-12 N against the reference 1.5e-12"))
        << messages[0];
    EXPECT_TRUE(contains(messages, "particle 1, component x"));
    EXPECT_TRUE(contains(messages, "above the tolerance"));
    EXPECT_TRUE(contains(messages, "(relative 1e-09, absolute 1.5e-24)"));
}

TEST_F(GoldenComparer, AValueWithinItsToleranceAndTheFloorPasses)
{
    write(make("within.json"));
    EXPECT_TRUE(make("within.json", 1.5e-12*(1.0 + 1e-10)).compareOrWrite().empty());
}

TEST_F(GoldenComparer, NaNFails)
{
    write(make("nan.json"));
    const auto messages =
        make("nan.json", std::numeric_limits<double>::quiet_NaN()).compareOrWrite();
    EXPECT_TRUE(contains(messages, "particle 0, component x: nan N"));
}

TEST_F(GoldenComparer, AnotherSceneIsNamed)
{
    write(make("scene.json"));
    const auto messages = make("scene.json", 1.5e-12, 2.1e-21).compareOrWrite();
    ASSERT_EQ(messages.size(), 1u);
    EXPECT_TRUE(contains(messages, "scene.json: scene/hamaker: 2.1e-21 against the reference 2e-21"))
        << messages[0];
}

TEST_F(GoldenComparer, MissingFileQuantityAndParticleCountAreNamed)
{
    EXPECT_TRUE(contains(make("absent.json").compareOrWrite(), "absent.json: cannot be read"));

    write(make("count.json"));
    Reference fewer(path("count.json"), "a test reference", "tests/golden/testGolden.cpp");
    fewer.scene() = make("count.json").scene();
    fewer.addVectors("force", "step 0", "N", {Eigen::Vector3d::Zero()}, 1e-9, 0.0);
    const auto messages = fewer.compareOrWrite();
    EXPECT_TRUE(contains(messages, "quantity force at step 0: 1 particles against the reference's 2"));
    EXPECT_TRUE(contains(messages, "quantity energy at step 0: in the reference, not computed"));
}

TEST_F(GoldenComparer, RegeneratingWritesTheFileExactly)
{
    ::setenv("FINES_REGENERATE_GOLDEN", "1", 1);
    const Reference r = make("regenerated.json", 0.1 + 0.2);
    EXPECT_TRUE(r.compareOrWrite().empty());
    ::unsetenv("FINES_REGENERATE_GOLDEN");
    EXPECT_TRUE(r.compareOrWrite().empty());
    std::ifstream in(r.path());
    const nlohmann::json file = nlohmann::json::parse(in);
    EXPECT_EQ(file.at("quantities").at(0).at("values").at(0).at(0).get<double>(), 0.1 + 0.2);
    EXPECT_EQ(file.at("regenerate"), "FINES_REGENERATE_GOLDEN=1 ctest --test-dir build -R golden");
}
