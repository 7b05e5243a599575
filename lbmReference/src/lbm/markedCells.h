// The hook for partially saturated cells: cells touched by particles are
// marked on the lattice (FluidLattice::mark), and FluidLattice::step(policy)
// hands every marked cell to a policy instead of the bulk update (BGK or TRT), inside
// the same fused stream-collide pass. The immersed moving boundary of Noble
// and Torczynski (the paper's eq (20), with the force and torque of eqs (21),
// (22)) is such a policy; the bulk kernel does not change for it.
//
// What a policy is: any type with
//
//     void operator()(const MarkedCell& cell, double (&fPost)[d3q15::q]);
//
// called once per marked cell and time step. It gets, in `cell`:
//     - the cell's linear index (Domain::index) and its ix, iy, iz,
//     - f: the pulled populations f_i(x, t), streamed in and not yet
//       collided, in the direction order of d3q15.h (wall bounce-back already
//       applied to them),
//     - rho, u and j = rho u of eqs (16), (17) with Guo's half-force shift,
//     - F: the body force density at the cell, forced: whether the sweep has a
//       body force (then the bulk adds Guo's term), omega = 1/tau, and the
//       collision of the bulk: trt, with its omegaMinus (collideMarked()
//       applies it),
// all in lattice units, and must write into fPost the cell's post-collision
// populations f_i*(x, t) for every i. The sweep streams them on (stores them
// where the storage scheme wants them); the policy never sees the storage.
//
// A policy may also take its cells in batches (markedBatchWidth cells at
// once, vectorised across them): a type with
//
//     static constexpr bool batched = true;
//     template<class Collision, bool withForce>
//     void batch(const MarkedBatch& cells, MarkedBatchPost& fPost);
//
// gets the marked cells of a sweep gathered, markedBatchWidth at a time
// (fewer in the last batch of a thread), each with its moments as above;
// it writes each cell's post-collision populations into fPost. The sweep
// hands a thread's cells in the order it meets them, so a policy that sums
// per cell in that order gives the bits of the cell-by-cell call.
//
// Rules: the policy is called from several OpenMP threads at once, for
// different cells, in no particular order; it must only write its own fPost
// and state that is safe to update concurrently (per-thread accumulators,
// indexed by omp_get_thread_num(), or atomics for a particle's force and
// torque, eqs (21)-(22)). It may read, but not change, the marks.
#pragma once

#include "lbm/collision.h"
#include "lbm/d3q15.h"

#include <cstdint>
#include <type_traits>

namespace fines::lbm
{

//- What the sweep hands to a policy for one marked cell (lattice units)
struct MarkedCell
{
    //- Linear index and position of the cell
    std::int64_t index = 0;
    int ix = 0;
    int iy = 0;
    int iz = 0;
    //- Pulled populations f_i(x, t) before collision
    double f[d3q15::q] = {};
    //- Density, eq (16)
    double rho = 0.0;
    //- Velocity u = (sum_i f_i c_i + F/2)/rho, eq (17) with Guo's shift
    double u[3] = {0.0, 0.0, 0.0};
    //- Momentum j = rho u = sum_i f_i c_i + F/2, as the bulk collision uses it
    double j[3] = {0.0, 0.0, 0.0};
    //- Body force density at the cell
    double F[3] = {0.0, 0.0, 0.0};
    //- Whether the sweep has a body force (the bulk then adds Guo's term)
    bool forced = false;
    //- 1/tau
    double omega = 1.0;
    //- Whether the bulk collides by TRT (collision.h), and its omega-
    bool trt = false;
    double omegaMinus = 1.0;
};

//- Cells per batch of a batched policy: two AVX2 vectors of doubles
inline constexpr int markedBatchWidth = 8;

//- Up to markedBatchWidth marked cells, structure of arrays (lattice units):
//  what MarkedCell holds for one cell, lane k for the k-th cell
struct MarkedBatch
{
    static constexpr int width = markedBatchWidth;
    //- Cells in the batch (lanes count ... width - 1 hold a resting cell
    //  of unit density, so that a whole-width loop computes finite numbers)
    int count = 0;
    std::int64_t index[width] = {};
    int ix[width] = {}, iy[width] = {}, iz[width] = {};
    alignas(64) double f[d3q15::q][width] = {};
    alignas(64) double rho[width] = {};
    alignas(64) double u[3][width] = {};
    alignas(64) double j[3][width] = {};
    alignas(64) double F[3][width] = {};
    bool forced = false;
    double omega = 1.0;
    bool trt = false;
    double omegaMinus = 1.0;

    //- Lane k as one MarkedCell
    MarkedCell cell(int k) const
    {
        MarkedCell c;
        c.index = index[k];
        c.ix = ix[k];
        c.iy = iy[k];
        c.iz = iz[k];
        for (int i = 0; i < d3q15::q; ++i) c.f[i] = f[i][k];
        c.rho = rho[k];
        for (int a = 0; a < 3; ++a)
        {
            c.u[a] = u[a][k];
            c.j[a] = j[a][k];
            c.F[a] = F[a][k];
        }
        c.forced = forced;
        c.omega = omega;
        c.trt = trt;
        c.omegaMinus = omegaMinus;
        return c;
    }
};

//- The post-collision populations of a batch, lane k for its k-th cell
struct MarkedBatchPost
{
    alignas(64) double f[d3q15::q][markedBatchWidth];
};

//- A policy's cells one by one, batched or not: the sweep hands every
//  marked cell to cells' operator() (for comparison, the benchmark and the
//  bit-for-bit test)
template<class Cells>
struct CellByCell
{
    const Cells& cells;
    void operator()(const MarkedCell& cell, double (&fPost)[d3q15::q]) const { cells(cell, fPost); }
};

//- Whether a policy takes batches (see above)
template<class Cells, class = void>
inline constexpr bool isBatchedPolicy = false;
template<class Cells>
inline constexpr bool isBatchedPolicy<Cells, std::void_t<decltype(Cells::batched)>> =
    Cells::batched;

//- The bulk's collision of a marked cell (BGK or TRT, with Guo's term when
//  forced): exactly what the bulk would have done with the cell
inline void collideMarked(const MarkedCell& cell, double (&fPost)[d3q15::q])
{
    const RelaxationRates rates{cell.omega, cell.omegaMinus};
    if (cell.trt)
    {
        if (cell.forced) collide<Trt, true>(cell.f, cell.rho, cell.j, cell.F, rates, fPost);
        else collide<Trt, false>(cell.f, cell.rho, cell.j, cell.F, rates, fPost);
    }
    else
    {
        if (cell.forced) collide<Bgk, true>(cell.f, cell.rho, cell.j, cell.F, rates, fPost);
        else collide<Bgk, false>(cell.f, cell.rho, cell.j, cell.F, rates, fPost);
    }
}

//- The trivial policy: the bulk's collision (BGK or TRT) with Guo's force,
//  exactly the bulk update. A sweep with it gives the bits of the sweep that
//  ignores the marks.
struct PlainBgkCells
{
    void operator()(const MarkedCell& cell, double (&fPost)[d3q15::q]) const
    {
        collideMarked(cell, fPost);
    }
};

//- The tag of the plain sweep: marks are ignored, every cell is bulk
struct NoMarkedCells
{
};

} // namespace fines::lbm
