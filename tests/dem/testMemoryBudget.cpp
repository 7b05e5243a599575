// The memory budget: the estimates of the lattice and the DEM, and the refusal
// of an input whose estimate exceeds the machine's memory.
#include "dem/memoryBudget.h"
#include "dem/neighbourList.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

using namespace fines::dem;

namespace
{

constexpr double gib = 1024.0*1024.0*1024.0;

// The message of checkMemory, empty when it accepts
std::string refusal(double bytes, const std::string& what, double available)
{
    try
    {
        checkMemory(bytes, what, available);
    }
    catch (const std::invalid_argument& e)
    {
        return e.what();
    }
    return "";
}

} // namespace

TEST(MemoryBudget, MachineMemoryIsMemTotal)
{
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    double kib = 0.0;
    meminfo >> key >> kib;
    ASSERT_EQ(key, "MemTotal:");
    EXPECT_EQ(machineMemoryBytes(), kib*1024.0);
}

TEST(MemoryBudget, LatticeEstimate)
{
    // 15 populations three times (360 bytes), rho and u (32), a mark (1)
    EXPECT_DOUBLE_EQ(latticeMemoryBytes(1.0), 393.0);
    // The detachment scene's 64000 cells: 25 MB
    EXPECT_NEAR(latticeMemoryBytes(64000.0), 2.5152e7, 1.0);
    // A 10 um box at 1e-12 m spacing, 1e21 cells: beyond any machine, and no
    // overflow of an integer cell count on the way
    EXPECT_GT(latticeMemoryBytes(1e21), 1e23);
}

TEST(MemoryBudget, DemEstimate)
{
    // Per particle: the arrays twice (808 bytes), the list's 40, 12 pairs of 48
    EXPECT_DOUBLE_EQ(demMemoryBytes(1.0, 0.0), 808.0 + 40.0 + 576.0);
    EXPECT_DOUBLE_EQ(demMemoryBytes(0.0, 100.0), 400.0);
    // A billion particles: about 1.3 TiB
    EXPECT_GT(demMemoryBytes(1e9, 8e9), 1.3e12);
}

TEST(MemoryBudget, RefusesAboveTheMachineWithTheEstimate)
{
    EXPECT_EQ(refusal(1.0*gib, "the lattice of 1e6 cells", 2.0*gib), "");
    EXPECT_EQ(refusal(2.0*gib, "the lattice of 1e6 cells", 2.0*gib), "");
    EXPECT_EQ(refusal(3.0*gib, "the lattice of 1e6 cells", 2.0*gib),
              "the lattice of 1e6 cells needs an estimated 3 GiB of memory, more than this "
              "machine's 2 GiB");
    // Not a number: refused, never accepted by a false comparison
    EXPECT_NE(refusal(HUGE_VAL, "x", 2.0*gib), "");
    EXPECT_NE(refusal(std::nan(""), "x", 2.0*gib), "");
    // A billion particles against this machine's memory (under 1 TiB here)
    if (machineMemoryBytes() < 1e12)
    {
        EXPECT_THROW(checkMemory(demMemoryBytes(1e9, 8e9), "the DEM of 1e9 particles"),
                     std::invalid_argument);
    }
}

TEST(MemoryBudget, HugeBoxOfSmallParticlesPassesWithTheCappedGrid)
{
    // Two 1 nm particles in a periodic 1 m box: 1e18 cells of the reach, which
    // the list caps at 64; the budget of buildSystem, which counts the capped
    // grid, passes and the pair is listed
    EXPECT_EQ(NeighbourList::maxCells(2), 64);
    EXPECT_NO_THROW(checkMemory(demMemoryBytes(2.0, double(NeighbourList::maxCells(2))), "two"));
    Box box;
    box.lo = Vector3::Zero();
    box.hi = Vector3::Constant(1.0);
    box.boundary = {Boundary::periodic, Boundary::periodic, Boundary::periodic};
    Particles p;
    for (int k = 0; k < 2; ++k)
    {
        p.id.push_back(k);
        p.radius.push_back(1e-9);
        p.fixed.push_back(0);
        p.position.push_back(Vector3(0.5 + 3e-9*k, 0.5, 0.5));
        p.image.push_back(Eigen::Vector3i::Zero());
    }
    NeighbourList list(1e-9, 1e-9);
    ASSERT_NO_THROW(list.rebuild(p, box));
    EXPECT_EQ(list.pairs().size(), 1u);
}
