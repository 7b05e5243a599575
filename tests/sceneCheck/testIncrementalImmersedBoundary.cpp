// The incremental ImmersedBoundary::update (only the cells of the spheres that
// changed are worked out again) against the full one, bit-for-bit: two
// identical lattices, one immersed boundary incremental and one doing a full
// update every step (setIncremental(false)), the same spheres; populations,
// forces, torques, solid fractions, weights and marks compared with ==.
//
// The spheres: a fixed bed (two rows), a fine sliding along it (sharing cells with the
// bed: the merge of kept and new touches), a fast one crossing the periodic
// faces and spinning (slots created, emptied and moved to the end of the
// bucket; compaction by a rebuild), one at rest whose velocity alone changes
// (its shares' rigid-body velocity must follow), and a stretch where every
// sphere rests (nothing to do). One thread: the per-thread force accumulators
// would otherwise be summed in a schedule-dependent order.
#include "lbm/fluidLattice.h"
#include "lbm/immersedBoundary.h"
#include "lbm/units.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace fines::lbm;

namespace
{

struct Pair
{
    Pair(const Domain& d, const LatticeUnits& units)
        : full(d, units.tau), incremental(d, units.tau), ibFull(full, units),
          ibIncremental(incremental, units)
    {
        for (FluidLattice* l : {&full, &incremental})
        {
            l->setAcceleration({2e-6, 0.0, 0.0});
            l->initialiseUniform(1.0, {0.0, 0.0, 0.0});
        }
        ibFull.setIncremental(false);
    }
    FluidLattice full, incremental;
    ImmersedBoundary ibFull, ibIncremental;
};

//- The spheres at step s (SI, dx = 1 um)
std::vector<ImmersedSphere> spheresAt(int s, bool allResting)
{
    const double dx = 1e-6;
    std::vector<ImmersedSphere> out;
    // Bed: two rows of four fixed spheres on the lower wall, one across the
    // periodic z faces (with few spheres moving the update is incremental:
    // below a quarter of the touches)
    for (int i = 0; i < 8; ++i)
    {
        ImmersedSphere b;
        b.centre = Eigen::Vector3d((3.0 + 6.0*(i % 4))*dx, 3.0*dx, (i < 4 ? 8.0 : 1.5)*dx);
        b.radius = 3.0*dx;
        out.push_back(b);
    }
    const double t = allResting ? 0.0 : double(s);
    // A fine sliding through the bed's top, overlapping two bed spheres at a
    // time: cells touched by three spheres, where the order of the sum
    // (bed, bed, fine: sphere order) shows in the last bits
    ImmersedSphere f;
    f.centre = Eigen::Vector3d((4.0 + 0.013*t)*dx, 5.5*dx, 8.3*dx);
    f.velocity = Eigen::Vector3d(allResting ? 0.0 : 1e-4, 0.0, 0.0);
    f.radius = 2.2*dx;
    out.push_back(f);
    // A fast, spinning sphere crossing the periodic x and z faces
    ImmersedSphere q;
    q.centre = Eigen::Vector3d((20.0 + 0.37*t)*dx, 11.0*dx, (14.5 + 0.11*t)*dx);
    q.velocity = Eigen::Vector3d(allResting ? 0.0 : 3e-3, 0.0, 1e-3);
    q.angularVelocity = Eigen::Vector3d(0.0, allResting ? 0.0 : 50.0 + t, 20.0);
    q.radius = 2.7*dx;
    out.push_back(q);
    // At rest, its velocity alone changing (a particle starting to move whose
    // position has not changed in its last bits)
    ImmersedSphere v;
    v.centre = Eigen::Vector3d(12.0*dx, 12.5*dx, 3.0*dx);
    v.velocity = Eigen::Vector3d(allResting ? 0.0 : 1e-5*std::sin(0.1*t), 0.0, 0.0);
    v.radius = 2.0*dx;
    out.push_back(v);
    return out;
}

void expectSame(const Pair& p, int step)
{
    const Domain& d = p.full.domain();
    ASSERT_EQ(p.full.markedCount(), p.incremental.markedCount()) << "step " << step;
    ASSERT_EQ(p.ibFull.cellCount(), p.ibIncremental.cellCount()) << "step " << step;
    for (int iz = 0; iz < d.nz; ++iz)
        for (int iy = 0; iy < d.ny; ++iy)
            for (int ix = 0; ix < d.nx; ++ix)
            {
                ASSERT_EQ(p.full.marked(ix, iy, iz), p.incremental.marked(ix, iy, iz))
                    << "step " << step << " cell " << ix << ' ' << iy << ' ' << iz;
                ASSERT_EQ(p.ibFull.solidFraction(ix, iy, iz),
                          p.ibIncremental.solidFraction(ix, iy, iz))
                    << "step " << step << " cell " << ix << ' ' << iy << ' ' << iz;
                ASSERT_EQ(p.ibFull.weight(ix, iy, iz), p.ibIncremental.weight(ix, iy, iz))
                    << "step " << step << " cell " << ix << ' ' << iy << ' ' << iz;
                ASSERT_EQ(p.full.populations(ix, iy, iz), p.incremental.populations(ix, iy, iz))
                    << "step " << step << " cell " << ix << ' ' << iy << ' ' << iz;
            }
}

} // namespace

TEST(IncrementalImmersedBoundary, BitForBitTheFullUpdate)
{
#ifdef _OPENMP
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
#endif
    Domain d;
    d.nx = 24;
    d.ny = 16;
    d.nz = 16;
    d.boundary[1] = Boundary::wall;
    const LatticeUnits units = LatticeUnits::fromRelaxationTime(1e-6, 1e-6, 0.7, 1000.0);
    Pair p(d, units);
    std::size_t partial = 0, recomputed = 0, marked = 0;
    const int steps = 400;
    for (int s = 0; s < steps; ++s)
    {
        // Steps 200-259: everything at rest (the first of them changes every
        // moving sphere's velocity, the others nothing)
        const bool resting = s >= 200 && s < 260;
        const std::vector<ImmersedSphere> spheres = spheresAt(s, resting);
        p.ibFull.update(spheres);
        p.ibIncremental.update(spheres);
        p.ibFull.step();
        p.ibIncremental.step();
        for (std::size_t k = 0; k < spheres.size(); ++k)
        {
            ASSERT_EQ(p.ibFull.latticeForces()[k], p.ibIncremental.latticeForces()[k])
                << "step " << s << " sphere " << k;
            ASSERT_EQ(p.ibFull.latticeTorques()[k], p.ibIncremental.latticeTorques()[k])
                << "step " << s << " sphere " << k;
        }
        if (p.ibIncremental.cellsRecomputed() < p.ibIncremental.cellCount()) ++partial;
        if (s > 0)
        {
            recomputed += p.ibIncremental.cellsRecomputed();
            marked += p.ibIncremental.cellCount();
        }
        if (s % 25 == 0 || s == steps - 1 || s == 201) expectSame(p, s);
        if (s > 201 && s < 260)
        {
            EXPECT_EQ(p.ibIncremental.cellsRecomputed(), 0u) << "step " << s;
        }
    }
    expectSame(p, steps);
    // The incremental path was taken: most updates partial, a few full ones
    // (the first, and compactions)
    EXPECT_EQ(p.ibFull.fullUpdates(), std::size_t(steps));
    EXPECT_LT(p.ibIncremental.fullUpdates(), std::size_t(steps/10));
    EXPECT_GT(partial, std::size_t(steps*8/10));
    // ... and it did less: the bed's cells away from the moving spheres kept
    EXPECT_LT(recomputed, marked/2) << recomputed << " of " << marked;
    // A force that is not zero: the comparison is not of zeros
    EXPECT_GT(p.ibIncremental.latticeForces()[8].norm(), 0.0);
#ifdef _OPENMP
    omp_set_num_threads(threads);
#endif
}

TEST(IncrementalImmersedBoundary, ChangedSphereCountRebuilds)
{
    Domain d;
    d.nx = d.ny = d.nz = 16;
    const LatticeUnits units = LatticeUnits::fromRelaxationTime(1e-6, 1e-6, 0.8, 1000.0);
    FluidLattice lattice(d, units.tau);
    ImmersedBoundary ib(lattice, units);
    ImmersedSphere a, b;
    a.centre = Eigen::Vector3d(5e-6, 8e-6, 8e-6);
    a.radius = 3e-6;
    b.centre = Eigen::Vector3d(11e-6, 8e-6, 8e-6);
    b.radius = 3e-6;
    ib.update({a, b});
    ib.update({a});
    EXPECT_EQ(ib.fullUpdates(), 2u);
    EXPECT_EQ(ib.solidFraction(11, 8, 8), 0.0);
    EXPECT_FALSE(lattice.marked(11, 8, 8));
    // One sphere moving away: its old cells are unmarked, the new ones marked
    a.centre.x() += 5e-6;
    ib.update({a});
    EXPECT_EQ(ib.fullUpdates(), 3u); // the only sphere moved: a rebuild is cheaper
    EXPECT_FALSE(lattice.marked(4, 8, 8));
    EXPECT_TRUE(lattice.marked(10, 8, 8));
}
