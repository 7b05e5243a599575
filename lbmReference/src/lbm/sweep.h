// The fused stream (pull) + collide sweep: one pass over the cells, each cell
// reading its 15 pulled populations and writing its 15 post-collision ones.
// Used by FluidLattice; not an interface of its own.
//
// The sweep knows nothing about the storage scheme. Every cell n reads
// population i at src[n + read[i]] and writes its post-collision population
// i at dst[n + write[i]]; the offsets (CellOffsets) encode the scheme (AA
// pattern even or odd step, or two arrays), the periodic wrap and the halfway
// bounce-back at walls. They are the same for all cells of one class: a
// cell's x position (first, inner, last) times its y and z positions (first,
// inner, last), 27 classes, so the inner cells of a row run as one
// vectorised loop with fixed offsets, and the two end cells of the row, with
// their own offsets, as scalar updates.
//
// Compile-time choices, made once per sweep outside the loops:
//     - inPlace (the AA pattern): a cell writes population opposite(i) exactly
//       where it read population i (dst == src, write[opposite(i)] == read[i]),
//       so its inner loop runs on 15 streams instead of 30;
//     - the collision, Bgk or Trt, and the body force (collision.h);
//     - the marked-cell policy (markedCells.h). With NoMarkedCells the marks
//       are not looked at; with a policy, a row without marks runs the bulk
//       code unchanged, and in a row with marks the runs between marked cells
//       do.
//
// The inner loop is compute-heavy enough (about 110 floating-point operations
// per cell) that the hardware prefetchers alone leave the memory idle part of
// the time: it prefetches each stream prefetchDistance cells ahead, once per
// cache line, in blocks of blockCells cells (measured: about +20% on 128^3).
#pragma once

#include "lbm/collision.h"
#include "lbm/d3q15.h"
#include "lbm/domain.h"
#include "lbm/markedCells.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fines::lbm::detail
{

using d3q15::q;

//- Where a cell reads and writes each population, relative to its index
struct CellOffsets
{
    std::ptrdiff_t read[q];
    std::ptrdiff_t write[q];
};

//- The offsets of the cells of one row: first (ix = 0), inner, last (ix = nx-1)
struct RowOffsets
{
    CellOffsets x[3];
};

//- The offsets of one kind of step, per y and z class: rows[zClass][yClass]
struct SweepTables
{
    RowOffsets rows[3][3];
};

//- Smallest lattice swept by several threads: below it, a step takes a few
//  microseconds and a thread team would cost as much
inline constexpr std::int64_t parallelCells = 32768;

inline int maxThreads()
{
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

//- Software prefetch: how far ahead (cells) and how many cells per block
inline constexpr std::ptrdiff_t prefetchDistance = 64;
inline constexpr std::ptrdiff_t blockCells = 32;
//- Doubles per cache line
inline constexpr std::ptrdiff_t lineDoubles = 8;

//- Class of a position along an axis of n cells: 0 first, 1 inner, 2 last
inline int positionClass(int i, int n)
{
    return i == 0 ? 0 : (i == n - 1 ? 2 : 1);
}

//- What one sweep works on
struct SweepData
{
    const Domain* domain = nullptr;
    const SweepTables* tables = nullptr;
    const double* src = nullptr;
    double* dst = nullptr;
    //- omega = 1/tau, and TRT's omega-
    RelaxationRates rates;
    //- Per cell: non-zero when marked; per row: the number of marked cells
    const std::uint8_t* marks = nullptr;
    const std::int32_t* rowMarks = nullptr;
};

//- Prefetch, for writing, the lines of stream p that the block starting at
//  cell k will need prefetchDistance cells later. A prefetch never faults, so
//  the address may run past the end of the plane (it is formed as an integer).
inline void prefetchBlock(const double* p, std::ptrdiff_t k)
{
    const std::uintptr_t ahead =
        reinterpret_cast<std::uintptr_t>(p) + sizeof(double) * std::uintptr_t(k + prefetchDistance);
    for (std::ptrdiff_t l = 0; l < blockCells; l += lineDoubles)
        __builtin_prefetch(reinterpret_cast<const void*>(ahead + sizeof(double) * l), 1, 3);
}

//- One cell, scalar
template<class Collision, class Force>
inline void updateCell(const double* src, double* dst, const CellOffsets& o, std::int64_t n,
                       const RelaxationRates& rates, const Force& force)
{
    double f[q];
    for (int i = 0; i < q; ++i) f[i] = src[n + o.read[i]];
    double out[q];
    collideCell<Collision>(f, rates, force, out);
    for (int i = 0; i < q; ++i) dst[n + o.write[i]] = out[i];
}

//- The cells begin <= n < end of one class, vectorised over n: two arrays,
//  30 streams. Each cell's reads and writes touch its own locations only, so
//  the iterations are independent.
template<class Collision, class Force>
inline void updateRange(const double* src, double* dst, const CellOffsets& o, std::int64_t begin,
                        std::int64_t end, const RelaxationRates& rates, const Force& force)
{
    if (end <= begin) return;
    const std::ptrdiff_t count = end - begin;
    const double* in[q];
    double* out[q];
    for (int i = 0; i < q; ++i)
    {
        in[i] = src + (begin + o.read[i]);
        out[i] = dst + (begin + o.write[i]);
    }
    for (std::ptrdiff_t k0 = 0; k0 < count; k0 += blockCells)
    {
        for (int i = 0; i < q; ++i)
        {
            prefetchBlock(in[i], k0);
            prefetchBlock(out[i], k0);
        }
        const std::ptrdiff_t k1 = std::min(count, k0 + blockCells);
#pragma omp simd
        for (std::ptrdiff_t k = k0; k < k1; ++k)
        {
            double f[q];
            for (int i = 0; i < q; ++i) f[i] = in[i][k];
            double post[q];
            collideCell<Collision>(f, rates, force, post);
            for (int i = 0; i < q; ++i) out[i][k] = post[i];
        }
    }
}

//- The same for the AA pattern: post-collision population opposite(i) goes
//  where population i came from, 15 streams for loads and stores
template<class Collision, class Force>
inline void updateRangeInPlace(double* data, const CellOffsets& o, std::int64_t begin,
                               std::int64_t end, const RelaxationRates& rates, const Force& force)
{
    if (end <= begin) return;
    const std::ptrdiff_t count = end - begin;
    double* p[q];
    for (int i = 0; i < q; ++i) p[i] = data + (begin + o.read[i]);
    for (std::ptrdiff_t k0 = 0; k0 < count; k0 += blockCells)
    {
        for (int i = 0; i < q; ++i) prefetchBlock(p[i], k0);
        const std::ptrdiff_t k1 = std::min(count, k0 + blockCells);
#pragma omp simd
        for (std::ptrdiff_t k = k0; k < k1; ++k)
        {
            double f[q];
            for (int i = 0; i < q; ++i) f[i] = p[i][k];
            double post[q];
            collideCell<Collision>(f, rates, force, post);
            for (int i = 0; i < q; ++i) p[i][k] = post[d3q15::opposite[i]];
        }
    }
}

//- Bulk cells begin <= n < end of the inner class
template<bool inPlace, class Collision, class Force>
inline void updateInner(const SweepData& s, const CellOffsets& o, std::int64_t begin,
                        std::int64_t end, const Force& force)
{
    if constexpr (inPlace) updateRangeInPlace<Collision>(s.dst, o, begin, end, s.rates, force);
    else updateRange<Collision>(s.src, s.dst, o, begin, end, s.rates, force);
}

//- One marked cell through the policy
template<class Collision, class Force, class Cells>
inline void updateMarkedCell(const SweepData& s, const CellOffsets& o, std::int64_t n, int ix,
                             int iy, int iz, const Force& force, Cells& cells)
{
    MarkedCell cell;
    cell.index = n;
    cell.ix = ix;
    cell.iy = iy;
    cell.iz = iz;
    for (int i = 0; i < q; ++i) cell.f[i] = s.src[n + o.read[i]];
    moments(cell.f, force, cell.rho, cell.j, cell.F);
    const double invRho = 1.0 / cell.rho;
    for (int a = 0; a < 3; ++a) cell.u[a] = cell.j[a] * invRho;
    cell.forced = hasForce<Force>;
    cell.omega = s.rates.omega;
    cell.omegaMinus = s.rates.omegaMinus;
    cell.trt = std::is_same_v<Collision, Trt>;
    double post[q];
    cells(static_cast<const MarkedCell&>(cell), post);
    for (int i = 0; i < q; ++i) s.dst[n + o.write[i]] = post[i];
}

//- A thread's marked cells gathered for a batched policy, with where each
//  cell's populations go
struct PendingBatch
{
    MarkedBatch cells;
    const CellOffsets* offsets[markedBatchWidth] = {};
};

//- The marked cells of a batch through the policy, their moments first
//  (vectorised over the lanes; the idle lanes hold a resting cell), then
//  stored where the storage scheme wants them. Any order of the cells is
//  safe: a population slot is read and written by one cell update per step.
template<class Collision, class Force, class Cells>
inline void flushBatch(const SweepData& s, const Force& force, Cells& cells, PendingBatch& pending)
{
    MarkedBatch& b = pending.cells;
    if (b.count == 0) return;
    constexpr int width = MarkedBatch::width;
    for (int k = b.count; k < width; ++k)
        for (int i = 0; i < q; ++i) b.f[i][k] = d3q15::w[i];
#pragma omp simd
    for (int k = 0; k < width; ++k)
    {
        double f[q];
        for (int i = 0; i < q; ++i) f[i] = b.f[i][k];
        double rho, j[3], F[3];
        moments(f, force, rho, j, F);
        const double invRho = 1.0 / rho;
        b.rho[k] = rho;
        for (int a = 0; a < 3; ++a)
        {
            b.j[a][k] = j[a];
            b.u[a][k] = j[a] * invRho;
            b.F[a][k] = F[a];
        }
    }
    b.forced = hasForce<Force>;
    b.omega = s.rates.omega;
    b.omegaMinus = s.rates.omegaMinus;
    b.trt = std::is_same_v<Collision, Trt>;
    MarkedBatchPost post;
    cells.template batch<Collision, hasForce<Force>>(static_cast<const MarkedBatch&>(b), post);
    for (int k = 0; k < b.count; ++k)
    {
        const CellOffsets& o = *pending.offsets[k];
        const std::int64_t n = b.index[k];
        for (int i = 0; i < q; ++i) s.dst[n + o.write[i]] = post.f[i][k];
    }
    b.count = 0;
}

//- One marked cell into the thread's batch, the batch through the policy
//  when full
template<class Collision, class Force, class Cells>
inline void batchMarkedCell(const SweepData& s, const CellOffsets& o, std::int64_t n, int ix,
                            int iy, int iz, const Force& force, Cells& cells, PendingBatch& pending)
{
    MarkedBatch& b = pending.cells;
    const int k = b.count++;
    b.index[k] = n;
    b.ix[k] = ix;
    b.iy[k] = iy;
    b.iz[k] = iz;
    pending.offsets[k] = &o;
    for (int i = 0; i < q; ++i) b.f[i][k] = s.src[n + o.read[i]];
    if (b.count == MarkedBatch::width) flushBatch<Collision>(s, force, cells, pending);
}

//- Cells begin <= ix < end of a row that has marks: runs of unmarked cells
//  by the bulk code, marked cells by the policy (into the thread's batch,
//  pending, for a batched policy)
template<bool inPlace, class Collision, class Force, class Cells>
inline void updateMarkedSegment(const SweepData& s, const CellOffsets& o, std::int64_t rowBase,
                                int begin, int end, int iy, int iz, bool inner, const Force& force,
                                Cells& cells, PendingBatch* pending)
{
    int ix = begin;
    while (ix < end)
    {
        int m = ix;
        while (m < end && !s.marks[rowBase + m]) ++m;
        if (inner) updateInner<inPlace, Collision>(s, o, rowBase + ix, rowBase + m, force);
        else
            for (int j = ix; j < m; ++j)
                updateCell<Collision>(s.src, s.dst, o, rowBase + j, s.rates, force);
        if (m < end)
        {
            if constexpr (isBatchedPolicy<Cells>)
                batchMarkedCell<Collision>(s, o, rowBase + m, m, iy, iz, force, cells, *pending);
            else updateMarkedCell<Collision>(s, o, rowBase + m, m, iy, iz, force, cells);
        }
        ix = m + 1;
    }
}

//- One row of the sweep
template<bool inPlace, class Collision, class Force, class Cells>
void sweepRow(const SweepData& s, const Force& force, Cells* cells, std::int64_t row, int nx,
              int ny, int nz, PendingBatch* pending = nullptr)
{
    constexpr bool withMarks = !std::is_same_v<Cells, NoMarkedCells>;
    {
        const int iy = int(row % ny), iz = int(row / ny);
        const RowOffsets& r = s.tables->rows[positionClass(iz, nz)][positionClass(iy, ny)];
        const std::int64_t base = row * nx;
        if constexpr (withMarks)
        {
            if (s.rowMarks[row] != 0)
            {
                updateMarkedSegment<inPlace, Collision>(s, r.x[0], base, 0, 1, iy, iz, false, force,
                                                        *cells, pending);
                updateMarkedSegment<inPlace, Collision>(s, r.x[1], base, 1, nx - 1, iy, iz, true,
                                                        force, *cells, pending);
                if (nx > 1)
                    updateMarkedSegment<inPlace, Collision>(s, r.x[2], base, nx - 1, nx, iy, iz,
                                                            false, force, *cells, pending);
                return;
            }
        }
        updateCell<Collision>(s.src, s.dst, r.x[0], base, s.rates, force);
        updateInner<inPlace, Collision>(s, r.x[1], base + 1, base + nx - 1, force);
        if (nx > 1) updateCell<Collision>(s.src, s.dst, r.x[2], base + nx - 1, s.rates, force);
    }
}

//- The sweep over all cells, OpenMP-parallel over rows when the lattice has
//  parallelCells or more: contiguous blocks of rows per thread (z slabs)
//  without marked cells, small chunks dealt out as threads free up with them
template<bool inPlace, class Collision, class Force, class Cells>
void sweep(const SweepData& s, const Force& force, Cells* cells)
{
    constexpr bool withMarks = !std::is_same_v<Cells, NoMarkedCells>;
    const int nx = s.domain->nx, ny = s.domain->ny, nz = s.domain->nz;
    const std::int64_t rows = std::int64_t(ny) * nz;
    // Threads only where there is enough work to pay for them
    const bool parallel = s.domain->cells() >= parallelCells;

    // With marked cells the work per row is uneven (a bed of particles fills
    // the lower slab): rows are dealt out in small chunks instead of one slab
    // per thread. Any order is safe: each population slot is read and written
    // by one cell update per step, in the AA pattern as in the two-array one.
    if constexpr (withMarks)
    {
        const std::int64_t chunk =
            std::max<std::int64_t>(1, rows / (16 * std::int64_t(maxThreads())));
        // A batched policy gets each thread's marked cells in batches, the
        // last one after the thread's rows
#pragma omp parallel if (parallel)
        {
            PendingBatch pending;
#pragma omp for schedule(dynamic, chunk) nowait
            for (std::int64_t row = 0; row < rows; ++row)
                sweepRow<inPlace, Collision>(s, force, cells, row, nx, ny, nz, &pending);
            if constexpr (isBatchedPolicy<Cells>) flushBatch<Collision>(s, force, *cells, pending);
        }
    }
    else
    {
#pragma omp parallel for schedule(static) if (parallel)
        for (std::int64_t row = 0; row < rows; ++row)
            sweepRow<inPlace, Collision>(s, force, cells, row, nx, ny, nz);
    }
}

} // namespace fines::lbm::detail
