// Exact volume of the intersection of a sphere and an axis-aligned box, the
// solid fraction of a cell, and the loop over the cells of a uniform grid that
// a sphere touches. Shared by the lattice Boltzmann reference (Noble-Torczynski
// immersed moving boundary: eps of every lattice cell) and the OpenFOAM
// resolved CFD-DEM solver (the same field on hexahedral cells).
//
// Method (derived for this project; the problem is the one of Strobl, S.,
// Formella, A., Poeschel, T., 2016. Exact calculation of the overlap volume of
// spheres and mesh elements. J. Comput. Phys. 311, 158-172, solved here by a
// different decomposition). In units of the radius, centred on the sphere:
//  1. Each axis of the box is mirrored into x >= 0 (an interval that contains
//     the centre plane is split in two), so the box becomes at most eight boxes
//     in the positive octant; there every box edge crosses the sphere at most once.
//  2. For a box [x0,x1]x[y0,y1]x[z0,z1] in that octant, inclusion-exclusion
//     over its corners: V = sum over corners of (-1)^(i+j+k) W(corner), with
//     W(a,b,c) the volume of the unit ball in {x > a, y > b, z > c}; W = 0 for a
//     corner outside the ball, and for a corner inside (a, b, c >= 0)
//         W = pi/6 - pi/2 (phi(a) + phi(b) + phi(c)) - a b c
//             + P(a,b) + P(a,c) + P(b,c),
//         phi(t) = t (3 - t^2)/6,
//         P(p,q) = phi(p) atan2(q,w) + phi(q) atan2(p,w) + (p q w - atan2(p q, w))/3,
//         w = sqrt(1 - p^2 - q^2),
//     obtained by integrating the quarter-disc area in closed form along z.
//  3. P depends on an edge only: the P of an edge with both ends inside the
//     ball cancels between its two corners, so only the edges that cross the
//     sphere surface are evaluated: three atan2 each (a branch-free polynomial
//     atan2, one ulp, see atan2NonNegative.h, four edges at a time in SIMD),
//     about five edges per cut cell.
// The result is exact up to round-off: the terms are O(1) in units of r^3 and
// cancel to the overlap, so the absolute error is about 1e-15 r^3 (measured
// against the same formulas in 40-digit arithmetic: below 1e-15 r^3 over
// 10^5 random cut cells at 4 to 32 cells per diameter); in solid fraction
// about 1e-15 (r/h)^3 for cells of edge h, i.e. below 1e-13 at 8 cells per
// diameter. There is no sampling and no approximation, and it is fast (below),
// so callers need no approximate variant: use solidFraction for cells.
//
// Speed (benchmarks/geometry/sphereOverlapBenchmark, see src/geometry/README.md):
// about 90-110 ns per cut cell on one core of a 2.1 GHz AMD EPYC (x86-64-v3).
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>

namespace fines::geometry
{

//- Volume [m^3] of the intersection of the sphere (centre, radius) and the
//  box [lo, hi] (lo <= hi componentwise; an empty box or radius <= 0 gives 0).
//  Exact up to round-off (see above); fast exits when the box lies entirely
//  inside (box volume) or outside (0) the sphere, or contains it (4/3 pi r^3).
double sphereBoxOverlapVolume(const Eigen::Vector3d& centre, double radius,
                              const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

//- Fraction [-] of the box [lo, hi] inside the sphere: the volume above divided
//  by the box volume, in [0, 1]. 1 exactly when the farthest box point is within
//  the radius, 0 exactly when the nearest one is not closer than the radius.
double solidFraction(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi);

//- A uniform grid of boxes: cell (i, j, k) is
//  [origin + (i, j, k) * spacing, origin + (i+1, j+1, k+1) * spacing]
//  (componentwise products), 0 <= i < cells.x() etc.
struct UniformGrid
{
    //- Lower corner of cell (0, 0, 0) [m]
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    //- Cell edge lengths [m] (a lattice: all three equal)
    Eigen::Vector3d spacing = Eigen::Vector3d::Ones();
    //- Number of cells along x, y, z
    Eigen::Vector3i cells = Eigen::Vector3i::Ones();
    //- Periodic axes: the domain repeats with period cells * spacing
    std::array<bool, 3> periodic = {false, false, false};
};

//- Calls f(i, j, k, fraction) for every cell of the grid that the sphere
//  overlaps (fraction > 0), with the cell's solid fraction (solidFraction).
//  On a periodic axis the sphere's image that reaches past the domain covers
//  the cells at the other end: indices are wrapped into [0, n) and the fraction
//  is that of the unwrapped cell, so a sphere straddling the boundary gives the
//  same fractions as one inside. On a non-periodic axis the cells outside the
//  domain are not visited (the part of the sphere beyond the domain is lost).
//  Each cell is visited at most once when the sphere's cell range on each
//  periodic axis, floor((c + r - o)/h) - floor((c - r - o)/h) + 1, is at most
//  the axis' cell count (diameter below (n - 1) h is enough); otherwise a cell
//  is visited once per image, each call with that image's part, so callers
//  should add fractions (eps += fraction, clamped at 1 with several spheres)
//  rather than assign them. The order of visits is k, then j, then i fastest.
template<class F>
void forEachCellTouched(const Eigen::Vector3d& centre, double radius, const UniformGrid& grid,
                        F&& f);

} // namespace fines::geometry

// Implementation of the template
namespace fines::geometry::detail
{

//- Index of the cell that holds coordinate x on an axis with origin o, spacing h
inline long cellIndex(double x, double o, double h)
{
    return static_cast<long>(std::floor((x - o) / h));
}

//- i wrapped into [0, n)
inline int wrapIndex(long i, int n)
{
    const long m = i % n;
    return static_cast<int>(m < 0 ? m + n : m);
}

//- Squared distance from x to the interval [a, b]
inline double intervalDistance2(double x, double a, double b)
{
    const double d = x < a ? a - x : (x > b ? x - b : 0.0);
    return d * d;
}

//- Index range [first, last] of the cells within [lo, hi] on an axis; false
//  when it is empty (non-periodic axis, interval outside the domain)
inline bool cellRange(double lo, double hi, double o, double h, int n, bool periodic, long& first,
                      long& last)
{
    first = cellIndex(lo, o, h);
    last = cellIndex(hi, o, h);
    if (!periodic)
    {
        if (first < 0) first = 0;
        if (last > n - 1) last = n - 1;
    }
    return first <= last;
}

} // namespace fines::geometry::detail

template<class F>
void fines::geometry::forEachCellTouched(const Eigen::Vector3d& centre, double radius,
                                         const UniformGrid& grid, F&& f)
{
    using namespace detail;
    if (!(radius > 0.0)) return;
    const Eigen::Vector3d& o = grid.origin;
    const Eigen::Vector3d& h = grid.spacing;
    const Eigen::Vector3i& n = grid.cells;
    const double r2 = radius * radius;

    long k0, k1;
    if (!cellRange(centre.z() - radius, centre.z() + radius, o.z(), h.z(), n.z(), grid.periodic[2],
                   k0, k1))
        return;
    for (long k = k0; k <= k1; ++k)
    {
        const double zLo = o.z() + double(k) * h.z();
        const double zHi = o.z() + double(k + 1) * h.z();
        const double dz2 = intervalDistance2(centre.z(), zLo, zHi);
        if (dz2 >= r2) continue;
        // The sphere's extent in y within this layer of cells
        const double ry = std::sqrt(r2 - dz2);
        long j0, j1;
        if (!cellRange(centre.y() - ry, centre.y() + ry, o.y(), h.y(), n.y(), grid.periodic[1], j0,
                       j1))
            continue;
        const int kw = wrapIndex(k, n.z());
        for (long j = j0; j <= j1; ++j)
        {
            const double yLo = o.y() + double(j) * h.y();
            const double yHi = o.y() + double(j + 1) * h.y();
            const double dyz2 = dz2 + intervalDistance2(centre.y(), yLo, yHi);
            if (dyz2 >= r2) continue;
            // ... and in x within this row
            const double rx = std::sqrt(r2 - dyz2);
            long i0, i1;
            if (!cellRange(centre.x() - rx, centre.x() + rx, o.x(), h.x(), n.x(), grid.periodic[0],
                           i0, i1))
                continue;
            const int jw = wrapIndex(j, n.y());
            for (long i = i0; i <= i1; ++i)
            {
                // Faces from the same expression on both sides: no gaps
                const Eigen::Vector3d lo(o.x() + double(i) * h.x(), yLo, zLo);
                const Eigen::Vector3d hi(o.x() + double(i + 1) * h.x(), yHi, zHi);
                const double fraction = solidFraction(centre, radius, lo, hi);
                if (fraction > 0.0) f(wrapIndex(i, n.x()), jw, kw, fraction);
            }
        }
    }
}
