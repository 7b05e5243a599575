// Sphere-box overlap volume: see sphereCellOverlap.h for the method.
#include "geometry/sphereCellOverlap.h"
#include "geometry/atan2NonNegative.h"

#include <algorithm>

namespace fines::geometry
{

namespace
{

constexpr double pi = 3.14159265358979323846;

//- phi(t) = t (3 - t^2)/6: the pi/2 phi(a) term is the quarter cap beyond x = a
inline double phi(double t)
{
    return t * (3.0 - t * t) * (1.0 / 6.0);
}

//- P(p, q) of an edge {x = p, y = q} (or any two axes) that crosses the unit
//  sphere, p, q >= 0, p^2 + q^2 < 1
inline double edgeTerm(double p, double q)
{
    const double pq = p * q;
    const double w = std::sqrt(std::max(0.0, 1.0 - p * p - q * q));
    return phi(p) * detail::atan2NonNegative(q, w) + phi(q) * detail::atan2NonNegative(p, w)
           + (pq * w - detail::atan2NonNegative(pq, w)) * (1.0 / 3.0);
}

//- The cut edges of up to eight octant boxes, evaluated together
struct EdgeBatch
{
    static constexpr int capacity = 8 * 12 + 4;
    double p[capacity], q[capacity], sign[capacity];
    int n = 0;

    //- Appends an edge when cut (branch-free: written always, kept if cut)
    void add(bool cut, double sgn, double pe, double qe)
    {
        p[n] = pe;
        q[n] = qe;
        sign[n] = sgn;
        n += cut;
    }

    //- Sum of sign * P over the edges: the loop vectorizes (with
    //  -fno-trapping-math, which lets the compiler evaluate both sides of the
    //  selects in atan2NonNegative), padded to a multiple of four lanes
    double sum()
    {
        const int padded = (n + 3) & ~3;
        for (int e = n; e < padded; ++e) p[e] = q[e] = sign[e] = 0.0;
        double term[capacity];
        for (int e = 0; e < padded; ++e) term[e] = sign[e] * edgeTerm(p[e], q[e]);
        double total = 0.0;
        for (int e = 0; e < n; ++e) total += term[e];
        return total;
    }
};

//- Volume of the unit ball in [x0,x1]x[y0,y1]x[z0,z1] with 0 <= x0 <= x1 etc.:
//  inclusion-exclusion over the corners, the corner terms summed with integer
//  weights and returned, the edges that cross the sphere added to the batch
double octantBoxCorners(const double x[2], const double y[2], const double z[2], EdgeBatch& edges)
{
    const double x2[2] = {x[0] * x[0], x[1] * x[1]};
    const double y2[2] = {y[0] * y[0], y[1] * y[1]};
    const double z2[2] = {z[0] * z[0], z[1] * z[1]};
    // The lowest corner is the one nearest the centre
    if (x2[0] + y2[0] + z2[0] >= 1.0) return 0.0;

    bool in[2][2][2];
    int n0 = 0;
    int nx[2] = {0, 0}, ny[2] = {0, 0}, nz[2] = {0, 0};
    double xyz = 0.0;
    for (int i = 0; i < 2; ++i)
    {
        for (int j = 0; j < 2; ++j)
        {
            for (int k = 0; k < 2; ++k)
            {
                in[i][j][k] = x2[i] + y2[j] + z2[k] < 1.0;
                const int s = in[i][j][k] * (((i + j + k) & 1) ? -1 : 1);
                n0 += s;
                nx[i] += s;
                ny[j] += s;
                nz[k] += s;
                xyz += s * (x[i] * y[j] * z[k]);
            }
        }
    }
    // An edge with both ends inside cancels; one with its low end inside and its
    // high end outside enters with the sign of its low corner
    for (int i = 0; i < 2; ++i)
    {
        for (int j = 0; j < 2; ++j)
        {
            const double s = ((i + j) & 1) ? -1.0 : 1.0;
            edges.add(in[i][j][0] && !in[i][j][1], s, x[i], y[j]); // along z
            edges.add(in[i][0][j] && !in[i][1][j], s, x[i], z[j]); // along y
            edges.add(in[0][i][j] && !in[1][i][j], s, y[i], z[j]); // along x
        }
    }
    return n0 * (pi / 6.0)
           - (pi / 2.0)
                 * (nx[0] * phi(x[0]) + nx[1] * phi(x[1]) + ny[0] * phi(y[0]) + ny[1] * phi(y[1])
                    + nz[0] * phi(z[0]) + nz[1] * phi(z[1]))
           - xyz;
}

//- Where the box lies relative to the sphere
enum class Placement
{
    outside,
    inside,
    cut
};

//- The box volume, and whether the box is entirely outside the sphere (its
//  nearest point not closer than r), entirely inside (its farthest point within
//  r) or cut; an empty box counts as outside
Placement classify(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& lo,
                   const Eigen::Vector3d& hi, double& boxVolume)
{
    boxVolume = 0.0;
    if (!(radius > 0.0)) return Placement::outside;
    double near2 = 0.0, far2 = 0.0, volume = 1.0;
    for (int d = 0; d < 3; ++d)
    {
        const double a = lo[d] - centre[d];
        const double b = hi[d] - centre[d];
        if (!(b > a)) return Placement::outside;
        volume *= b - a;
        const double nearest = a > 0.0 ? a : (b < 0.0 ? -b : 0.0);
        const double farthest = std::max(-a, b);
        near2 += nearest * nearest;
        far2 += farthest * farthest;
    }
    boxVolume = volume;
    const double r2 = radius * radius;
    if (near2 >= r2) return Placement::outside;
    if (far2 <= r2) return Placement::inside;
    return Placement::cut;
}

//- The overlap of a cut box, in units of r^3
double cutVolumeUnit(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi)
{
    // Each axis mirrored into [0, 1]: one interval, or two where the box
    // contains the centre plane
    const double invR = 1.0 / radius;
    double iv[3][2][2];
    int count[3];
    for (int d = 0; d < 3; ++d)
    {
        const double a = (lo[d] - centre[d]) * invR;
        const double b = (hi[d] - centre[d]) * invR;
        if (a >= 0.0)
        {
            iv[d][0][0] = a;
            iv[d][0][1] = std::min(b, 1.0);
            count[d] = 1;
        }
        else if (b <= 0.0)
        {
            iv[d][0][0] = -b;
            iv[d][0][1] = std::min(-a, 1.0);
            count[d] = 1;
        }
        else
        {
            iv[d][0][0] = 0.0;
            iv[d][0][1] = std::min(-a, 1.0);
            iv[d][1][0] = 0.0;
            iv[d][1][1] = std::min(b, 1.0);
            count[d] = 2;
        }
    }
    EdgeBatch edges;
    double v = 0.0;
    for (int p = 0; p < count[0]; ++p)
        for (int q = 0; q < count[1]; ++q)
            for (int s = 0; s < count[2]; ++s)
                v += octantBoxCorners(iv[0][p], iv[1][q], iv[2][s], edges);
    return v + edges.sum();
}

} // namespace

double sphereBoxOverlapVolume(const Eigen::Vector3d& centre, double radius,
                              const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
    double boxVolume;
    switch (classify(centre, radius, lo, hi, boxVolume))
    {
    case Placement::outside:
        return 0.0;
    case Placement::inside:
        return boxVolume;
    case Placement::cut:
        break;
    }
    const double r3 = radius * radius * radius;
    const double sphereVolume = (4.0 / 3.0) * pi * r3;
    if (((lo - centre).array() <= -radius).all() && ((hi - centre).array() >= radius).all())
        return sphereVolume;
    const double v = r3 * cutVolumeUnit(centre, radius, lo, hi);
    return std::clamp(v, 0.0, std::min(boxVolume, sphereVolume));
}

double solidFraction(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi)
{
    double boxVolume;
    switch (classify(centre, radius, lo, hi, boxVolume))
    {
    case Placement::outside:
        return 0.0;
    case Placement::inside:
        return 1.0;
    case Placement::cut:
        break;
    }
    const double v = radius * radius * radius * cutVolumeUnit(centre, radius, lo, hi);
    return std::clamp(v / boxVolume, 0.0, 1.0);
}

} // namespace fines::geometry
