// The partially saturated cell hook (markedCells.h): marked cells go through
// a policy inside the sweep. With the plain BGK policy the result must be the
// bits of the sweep that ignores the marks; the policy must see each marked
// cell once per step, with the pulled populations and their rho and u; and
// what it writes must be what the lattice continues from.
#include "lbmTestCases.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <map>
#include <mutex>
#include <vector>

using namespace fines::lbm;
using d3q15::q;

namespace
{

// Big enough to be swept by all threads (detail::parallelCells)
Domain channel()
{
    Domain d;
    d.nx = 40;
    d.ny = 30;
    d.nz = 30;
    d.boundary = {Boundary::periodic, Boundary::wall, Boundary::periodic};
    return d;
}

// A ball of cells, a few single cells at the ends of rows, runs along a row,
// and cells next to the walls: every path of the sweep's marked rows
void markCells(FluidLattice& fluid)
{
    const Domain& d = fluid.domain();
    for (int iz = 0; iz < d.nz; ++iz)
        for (int iy = 0; iy < d.ny; ++iy)
            for (int ix = 0; ix < d.nx; ++ix)
            {
                const double dx = ix - 20.3, dy = iy - 14.6, dz = iz - 15.1;
                if (dx*dx + dy*dy + dz*dz < 6.5*6.5) fluid.mark(ix, iy, iz);
            }
    fluid.mark(0, 3, 4);
    fluid.mark(d.nx - 1, 3, 4);
    fluid.mark(0, 0, 0);
    fluid.mark(d.nx - 1, d.ny - 1, d.nz - 1);
    for (int ix = 5; ix < 12; ++ix) fluid.mark(ix, d.ny - 1, 7);
    fluid.mark(1, 9, 9);
    fluid.mark(d.nx - 2, 9, 9);
}

void setUp(FluidLattice& fluid)
{
    fluid.setForceDensity({2e-5, 0.0, -1e-5});
    test::initialiseWavy(fluid);
    markCells(fluid);
}

// Records every call; thread-safe
struct RecordingCells
{
    std::mutex mutex;
    std::map<std::int64_t, MarkedCell> seen;
    int repeated = 0;

    void operator()(const MarkedCell& cell, double (&fPost)[q])
    {
        PlainBgkCells{}(cell, fPost);
        std::lock_guard<std::mutex> lock(mutex);
        if (!seen.emplace(cell.index, cell).second) ++repeated;
    }
};

// A cell that bounces every population straight back: not BGK
struct BounceBackCells
{
    void operator()(const MarkedCell& cell, double (&fPost)[q]) const
    {
        for (int i = 0; i < q; ++i) fPost[i] = cell.f[d3q15::opposite[i]];
    }
};

} // namespace

TEST(MarkedCells, PlainBgkPolicyGivesTheBitsOfThePlainSweep)
{
    for (Scheme scheme : {Scheme::aaPattern, Scheme::twoArrays})
    {
        FluidLattice plain(channel(), 0.85, scheme), hooked(channel(), 0.85, scheme);
        setUp(plain);
        setUp(hooked);
        ASSERT_GT(hooked.markedCount(), 1000);
        PlainBgkCells bgk;
        for (int s = 0; s < 9; ++s)
        {
            plain.step();
            hooked.step(bgk);
        }
        EXPECT_TRUE(test::samePopulations(plain, hooked));
    }
}

TEST(MarkedCells, PolicySeesEachMarkedCellOnceWithItsPulledState)
{
    FluidLattice fluid(channel(), 0.85);
    setUp(fluid);
    fluid.run(3); // an odd step next: the AA pattern reads from the neighbours
    const Domain& d = fluid.domain();

    // What the policy must be handed, from the lattice before the step
    std::map<std::int64_t, std::array<double, q>> pulled;
    std::map<std::int64_t, CellState> state;
    for (int iz = 0; iz < d.nz; ++iz)
        for (int iy = 0; iy < d.ny; ++iy)
            for (int ix = 0; ix < d.nx; ++ix)
                if (fluid.marked(ix, iy, iz))
                {
                    pulled[d.index(ix, iy, iz)] = fluid.populations(ix, iy, iz);
                    state[d.index(ix, iy, iz)] = fluid.cell(ix, iy, iz);
                }

    RecordingCells recording;
    fluid.step(recording);
    EXPECT_EQ(recording.repeated, 0);
    ASSERT_EQ(std::int64_t(recording.seen.size()), fluid.markedCount());
    for (const auto& [index, cell] : recording.seen)
    {
        ASSERT_TRUE(pulled.count(index)) << "unmarked cell " << index << " sent to the policy";
        EXPECT_EQ(d.index(cell.ix, cell.iy, cell.iz), index);
        EXPECT_EQ(std::memcmp(cell.f, pulled[index].data(), sizeof(double)*q), 0);
        EXPECT_EQ(cell.rho, state[index].rho);
        for (int a = 0; a < 3; ++a) EXPECT_EQ(cell.u[a], state[index].u[a]);
        EXPECT_TRUE(cell.forced);
        EXPECT_EQ(cell.F[0], 2e-5);
        EXPECT_DOUBLE_EQ(cell.omega, 1.0/0.85);
    }
}

// What the policy writes is what streams on: a bounce-back policy changes
// the flow, and the marked cells then hold the bounced populations
TEST(MarkedCells, PolicyOutputIsWhatStreamsOn)
{
    FluidLattice plain(channel(), 0.85), hooked(channel(), 0.85);
    setUp(plain);
    setUp(hooked);
    BounceBackCells bounce;
    plain.step();
    hooked.step(bounce);
    EXPECT_FALSE(test::samePopulations(plain, hooked));
    // Mass is still conserved: bounce-back only reorders populations
    const double m0 = plain.totalMass();
    for (int s = 0; s < 20; ++s) hooked.step(bounce);
    EXPECT_NEAR(hooked.totalMass(), m0, 1e-12*m0);
    // After clearing the marks the hooked sweep is the plain one again
    hooked.clearMarks();
    EXPECT_EQ(hooked.markedCount(), 0);
    FluidLattice copy(channel(), 0.85);
    copy.setForceDensity({2e-5, 0.0, -1e-5});
    const Domain& d = copy.domain();
    for (int iz = 0; iz < d.nz; ++iz)
        for (int iy = 0; iy < d.ny; ++iy)
            for (int ix = 0; ix < d.nx; ++ix)
                copy.setPopulations(ix, iy, iz, hooked.populations(ix, iy, iz));
    // copy starts at an even step, hooked is at an odd one: compare after one
    // step each, the state is the same
    PlainBgkCells bgk;
    hooked.step(bgk);
    copy.step();
    EXPECT_TRUE(test::samePopulations(copy, hooked));
}
