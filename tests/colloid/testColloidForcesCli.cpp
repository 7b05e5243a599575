// The colloidForces command line: output layout and rejection of bad input.
#include "colloidForcesCli.h"

#include <gtest/gtest.h>

#include <cctype>
#include <sstream>
#include <string>
#include <vector>

namespace
{

struct Result
{
    int status;
    std::string out;
    std::string err;
};

Result run(const std::vector<std::string>& args)
{
    std::ostringstream out, err;
    const int status = fines::colloidForces::run(args, out, err);
    return {status, out.str(), err.str()};
}

// The smallest valid command line
std::vector<std::string> minimal(std::vector<std::string> extra = {})
{
    std::vector<std::string> args{"--hamaker", "2.02e-21", "--debye-length", "6.05e-10"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

std::vector<std::string> lines(const std::string& text)
{
    std::vector<std::string> result;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) result.push_back(line);
    return result;
}

} // namespace

TEST(ColloidForcesCli, WritesHeaderAndOneRowPerSeparation)
{
    const Result r = run(minimal({"--n", "7"}));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = lines(r.out);
    ASSERT_EQ(rows.size(), 8u);
    EXPECT_EQ(rows[0], "h_m,vdw_N,edl_N,dlvo_N,lubrication_N");
    EXPECT_TRUE(r.err.empty());
}

TEST(ColloidForcesCli, LogSpacingSpansTheRange)
{
    const Result r = run(minimal({"--h-min", "1e-9", "--h-max", "1e-6", "--n", "4", "--log"}));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = lines(r.out);
    ASSERT_EQ(rows.size(), 5u);
    EXPECT_NEAR(std::stod(rows[1]), 1e-9, 1e-22);
    EXPECT_NEAR(std::stod(rows[2]), 1e-8, 1e-21);
    EXPECT_NEAR(std::stod(rows[4]), 1e-6, 1e-19);
}

TEST(ColloidForcesCli, HamakerTripleEqualsCombinedConstant)
{
    const Result direct = run(minimal({"--n", "3"}));
    const Result triple = run({"--A11", "6e-20", "--A22", "6e-20", "--A33", "4e-20",
                               "--debye-length", "6.05e-10", "--n", "3"});
    ASSERT_EQ(triple.status, 0) << triple.err;
    const auto a = lines(direct.out), b = lines(triple.out);
    // vdW column agrees within the rounding of 2.02e-21 in Table 1's eq (6)
    const double va = std::stod(a[2].substr(a[2].find(',') + 1));
    const double vb = std::stod(b[2].substr(b[2].find(',') + 1));
    EXPECT_NEAR(va, vb, 0.005*std::abs(va));
}

TEST(ColloidForcesCli, LubricationColumnZeroWithoutViscosity)
{
    const Result r = run(minimal({"--n", "2"}));
    for (std::size_t i = 1; i < 3; ++i)
    {
        const std::string row = lines(r.out)[i];
        EXPECT_EQ(std::stod(row.substr(row.rfind(',') + 1)), 0.0);
    }
    const Result lub = run(minimal({"--n", "2", "--h-min", "1e-8", "--h-max", "2e-8",
                                    "--viscosity", "1e-3", "--approach-velocity", "1e-4"}));
    ASSERT_EQ(lub.status, 0) << lub.err;
    const std::string row = lines(lub.out)[1];
    EXPECT_GT(std::stod(row.substr(row.rfind(',') + 1)), 0.0);
}

TEST(ColloidForcesCli, HelpDocumentsEveryOptionWithUnits)
{
    const Result r = run({"--help"});
    EXPECT_EQ(r.status, 0);
    for (const char* option :
         {"--r1 R", "--r2 R", "--geometry G", "--hamaker A", "--A11", "--A22", "--A33",
          "--psi1 V", "--psi2 V", "--debye-length L", "--salinity C", "--valence z",
          "--eps-r E", "--edl M", "--cutoff H", "--viscosity MU", "--approach-velocity V",
          "--lub-inner H", "--lub-outer H", "--h-min H", "--h-max H", "--n N", "--log"})
    {
        EXPECT_NE(r.out.find(option), std::string::npos) << option;
    }
    EXPECT_NE(r.out.find("[Pa s]"), std::string::npos);
    for (const char* text :
         {"Output columns: h_m,vdw_N,edl_N,dlvo_N,lubrication_N", "combined by eq (6)",
          "kappa from eq (7b)", "zhang (eq 8, default) or hhf (eq 7a)",
          "the paper's 8 cells per diameter", "space them geometrically", "--help"})
    {
        EXPECT_NE(r.out.find(text), std::string::npos) << text;
    }
    EXPECT_NE(r.out.find("[mol/m^3]"), std::string::npos);
}

// Every bad input exits non-zero with one line that names the option
struct BadInput
{
    std::vector<std::string> args;
    std::string mentions;
};

void PrintTo(const BadInput& input, std::ostream* os)
{
    *os << '\'' << input.mentions << '\'';
}

class ColloidForcesCliRejects : public ::testing::TestWithParam<BadInput>
{};

TEST_P(ColloidForcesCliRejects, WithOneLineNamingTheOption)
{
    const Result r = run(GetParam().args);
    EXPECT_NE(r.status, 0);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find(GetParam().mentions), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_EQ(r.err.rfind("colloidForces: ", 0), 0u) << r.err;
}

// Test names from the message fragment: letters and digits only
std::string badInputName(const ::testing::TestParamInfo<BadInput>& info)
{
    std::string name;
    bool upper = true;
    for (char c : info.param.mentions)
    {
        if (std::isalnum(static_cast<unsigned char>(c)))
        {
            name += upper ? char(std::toupper(static_cast<unsigned char>(c))) : c;
            upper = false;
        }
        else
        {
            upper = true;
        }
    }
    return name + "_" + std::to_string(info.index);
}

INSTANTIATE_TEST_SUITE_P(
    BadInputs, ColloidForcesCliRejects,
    ::testing::Values(
        BadInput{minimal({"--radius", "1e-6"}), "not expected: 1e-6 --radius"},
        BadInput{minimal({"stray"}), "not expected: stray"},
        BadInput{minimal({"--r1", "abc"}), "--r1: expected a radius in m, got 'abc'"},
        BadInput{minimal({"--r1", "1e-6x"}), "--r1: expected a radius in m"},
        BadInput{minimal({"--h-max", "nan"}), "--h-max: expected a separation in m, got 'nan'"},
        BadInput{minimal({"--n", "2.5"}), "--n: expected a whole number"},
        BadInput{minimal({"--r1"}), "--r1: 1 required R missing"},
        BadInput{minimal({"--r1", "-2e-6"}), "--r1 must be positive"},
        BadInput{minimal({"--r1", "0"}), "--r1 must be positive"},
        BadInput{minimal({"--r2", "-1e-6"}), "--r2 must be positive"},
        BadInput{minimal({"--h-min", "1e-7", "--h-max", "1e-8"}), "--h-max must exceed --h-min"},
        BadInput{minimal({"--h-min", "1e-8", "--h-max", "1e-8"}), "--h-max must exceed --h-min"},
        BadInput{minimal({"--h-min", "0"}), "--h-min must be positive"},
        BadInput{minimal({"--n", "0"}), "--n expects at least 1"},
        BadInput{minimal({"--n", "-3"}), "--n expects at least 1"},
        BadInput{minimal({"--A11", "6e-20", "--A22", "6e-20", "--A33", "4e-20"}),
                 "either --hamaker or --A11 --A22 --A33, not both"},
        BadInput{{"--debye-length", "1e-9"}, "missing the Hamaker constant"},
        BadInput{{"--A11", "6e-20", "--A33", "4e-20", "--debye-length", "1e-9"},
                 "missing --A22"},
        BadInput{minimal({"--salinity", "51"}), "either --debye-length or --salinity, not both"},
        BadInput{{"--hamaker", "2e-21"}, "missing the Debye length"},
        BadInput{minimal({"--valence", "2"}), "--valence applies to --salinity only"},
        BadInput{minimal({"--viscosity", "1e-3"}), "--viscosity needs --approach-velocity"},
        BadInput{minimal({"--approach-velocity", "1e-3"}), "--approach-velocity needs --viscosity"},
        BadInput{minimal({"--lub-outer", "1e-7"}), "--lub-outer needs --viscosity"},
        BadInput{minimal({"--viscosity", "1e-3", "--approach-velocity", "1", "--lub-inner",
                          "1e-7", "--lub-outer", "1e-8"}),
                 "--lub-outer must exceed --lub-inner"},
        BadInput{minimal({"--viscosity", "-1e-3", "--approach-velocity", "1"}),
                 "--viscosity must be positive"},
        BadInput{minimal({"--edl", "dlvo"}), "--edl expects zhang or hhf, got 'dlvo'"},
        BadInput{minimal({"--geometry", "plate"}), "--geometry expects sphere-sphere or sphere-plate"},
        BadInput{minimal({"--cutoff", "-1e-9"}), "--cutoff must not be negative"},
        BadInput{minimal({"--eps-r", "0"}), "--eps-r must be positive"},
        BadInput{minimal({"--log=yes"}), "log was given a disallowed flag override"},
        BadInput{minimal({"--n", "3", "--n", "4"}), "--n: At Most 1 required but received 2"},
        // Absurd values: not numbers a double holds, or forces it cannot
        BadInput{minimal({"--r1", "inf"}), "--r1: expected a radius in m, got 'inf'"},
        BadInput{minimal({"--psi1", "nan"}), "--psi1: expected a surface potential in V, got 'nan'"},
        BadInput{minimal({"--hamaker", "1e999"}), "--hamaker: expected a Hamaker constant in J"},
        BadInput{minimal({"--n", "1e300"}), "--n: expected a whole number of separations"},
        BadInput{minimal({"--n", "99999999999999999999"}), "--n: expected a whole number"},
        BadInput{minimal({"--salinity"}), "--salinity: 1 required C missing"},
        BadInput{minimal({"--r1", "1e300"}), "the force edl_N at h = 1e-09 m is not a finite number"},
        BadInput{minimal({"--psi1", "1e300"}), "the force edl_N at h = 1e-09 m is not a finite"},
        BadInput{minimal({"--h-min", "-1e300"}), "--h-min must be positive"},
        BadInput{minimal({"--h-max", "1e300", "--log"}), "the separation h_m is not a finite number"},
        BadInput{minimal({"--h-max", "1e300", "--n", "3", "--log", "--h-min", "1e-300",
                          "--cutoff", "0"}),
                 "the force vdw_N at h = 1e-300 m is not a finite number"}),
    badInputName);
