#include "lbm/immersedBoundary.h"

#include "dem/particles.h"
#include "geometry/sphereCellOverlap.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fines::lbm
{

namespace
{

int maxThreads()
{
#ifdef _OPENMP
    return std::max(1, omp_get_max_threads());
#else
    return 1;
#endif
}

} // namespace

ImmersedBoundary::ImmersedBoundary(FluidLattice& lattice, const LatticeUnits& units,
                                   SolidCollision collision, const Eigen::Vector3d& origin)
    : lattice_(lattice), units_(units), collision_(collision), origin_(origin)
{
    if (!(std::abs(units.tau - lattice.tau()) <= 1e-12*lattice.tau()))
    {
        std::ostringstream msg;
        msg << "lbm::ImmersedBoundary: the units' tau = " << units.tau
            << " is not the lattice's tau = " << lattice.tau();
        throw std::invalid_argument(msg.str());
    }
    slot_.assign(std::size_t(lattice.domain().cells()), -1);
    clearAccumulators();
}

void ImmersedBoundary::clearAccumulators()
{
    const int threads = maxThreads();
    // 6 doubles per particle, rounded up to whole cache lines per thread
    const std::size_t stride = ((6*nParticles_ + 7)/8)*8 + 8;
    if (threads != threads_ || stride != threadStride_ || accumulators_.empty())
    {
        threads_ = threads;
        threadStride_ = stride;
        accumulators_.assign(std::size_t(threads_)*threadStride_, 0.0);
    }
    else
        std::fill(accumulators_.begin(), accumulators_.end(), 0.0);
}

void ImmersedBoundary::update(const std::vector<ImmersedSphere>& spheres)
{
    const Domain& d = lattice_.domain();
    const double dx = units_.dx;
    const std::size_t nSpheres = spheres.size();

    for (std::size_t p = 0; p < nSpheres; ++p)
    {
        const ImmersedSphere& s = spheres[p];
        if (!(s.radius > 0.0) || !std::isfinite(s.radius) || !s.centre.allFinite())
        {
            std::ostringstream msg;
            msg << "lbm::ImmersedBoundary::update: sphere " << p << " has radius " << s.radius
                << " and centre (" << s.centre.transpose()
                << "); the radius must be positive and the centre finite";
            throw std::invalid_argument(msg.str());
        }
    }

    // Forget the old cells
    for (const std::int64_t n : cellIndex_) slot_[std::size_t(n)] = -1;
    cellIndex_.clear();
    lattice_.clearMarks();

    geometry::UniformGrid grid;
    grid.origin = origin_;
    grid.spacing = Eigen::Vector3d::Constant(dx);
    grid.cells = Eigen::Vector3i(d.nx, d.ny, d.nz);
    for (int a = 0; a < 3; ++a) grid.periodic[a] = d.boundary[a] == Boundary::periodic;

    // 1. The cells each sphere covers, anew for the spheres that moved: the
    //    exact overlaps are the costly part of an update, one sphere a task.
    //    Threads only for many moving spheres: a parallel region per step
    //    costs more than a few spheres' overlaps, much more on a loaded
    //    machine
    covered_.resize(nSpheres);
    std::vector<std::size_t>& moved = movedSpheres_;
    moved.clear();
    for (std::size_t p = 0; p < nSpheres; ++p)
        if (!(covered_[p].centre == spheres[p].centre && covered_[p].radius == spheres[p].radius))
            moved.push_back(p);
    const std::int64_t nMoved = std::int64_t(moved.size());
#pragma omp parallel for schedule(dynamic) if (nMoved >= 16)
    for (std::int64_t m = 0; m < nMoved; ++m)
    {
        const std::size_t p = moved[std::size_t(m)];
        const ImmersedSphere& s = spheres[p];
        CoveredCells& c = covered_[p];
        c.centre = s.centre;
        c.radius = s.radius;
        c.cells.clear();
        geometry::forEachCellTouched(s.centre, s.radius, grid,
                                     [&](int i, int j, int k, double fraction) {
                                         c.cells.emplace_back(d.index(i, j, k), fraction);
                                     });
    }

    // 2. A slot per touched cell, in the order first touched; its touches
    //    counted and its solid fraction summed (spheres and images in order)
    std::vector<int>& count = slotCount_;
    std::vector<double>& epsSum = slotEpsSum_;
    count.clear();
    epsSum.clear();
    for (std::size_t p = 0; p < nSpheres; ++p)
    {
        for (const auto& [cell, fraction] : covered_[p].cells)
        {
            std::int32_t& slot = slot_[std::size_t(cell)];
            if (slot < 0)
            {
                slot = std::int32_t(cellIndex_.size());
                cellIndex_.push_back(cell);
                count.push_back(0);
                epsSum.push_back(0.0);
            }
            ++count[std::size_t(slot)];
            epsSum[std::size_t(slot)] += fraction;
        }
    }
    const std::size_t nSlots = cellIndex_.size();

    // 3. The touches bucketed by slot, sphere-major within a slot (a
    //    sphere's periodic images come together); a slot's shares take its
    //    bucket's place in shares_, at most one share per touch
    std::vector<int>& first = slotFirst_;
    first.assign(nSlots + 1, 0);
    for (std::size_t k = 0; k < nSlots; ++k) first[k + 1] = first[k] + count[k];
    std::vector<Touch>& bucket = touches_;
    bucket.resize(std::size_t(first[nSlots]));
    {
        std::vector<int>& fill = slotFill_;
        fill.assign(first.begin(), first.end() - 1);
        for (std::size_t p = 0; p < nSpheres; ++p)
            for (const auto& [cell, fraction] : covered_[p].cells)
            {
                const std::size_t slot = std::size_t(slot_[std::size_t(cell)]);
                bucket[std::size_t(fill[slot]++)] = {cell, int(p), fraction};
            }
    }

    // 4. Per slot: eps, B_n and one share per sphere with its rigid-body
    //    velocity at the cell centre; slots are independent
    eps_.resize(nSlots);
    cells_.resize(nSlots);
    shares_.resize(bucket.size());
    const double tau = lattice_.tau();
    const double dt = units_.dt;
    const int n[3] = {d.nx, d.ny, d.nz};
    const std::int64_t nSlots64 = std::int64_t(nSlots);
#pragma omp parallel for schedule(static) if (nSlots64 >= 4096)
    for (std::int64_t k = 0; k < nSlots64; ++k)
    {
        const std::int64_t cell = cellIndex_[std::size_t(k)];
        const double eps = std::min(1.0, epsSum[std::size_t(k)]);
        detail::SolidCell sc;
        sc.B = noblePartialWeight(eps, tau);
        sc.first = first[std::size_t(k)];
        const int iz = int(cell/(std::int64_t(d.nx)*d.ny));
        const int iy = int((cell/d.nx) % d.ny);
        const int ix = int(cell % d.nx);
        const double xn[3] = {ix + 0.5, iy + 0.5, iz + 0.5};
        int t = first[std::size_t(k)];
        const int end = first[std::size_t(k) + 1];
        int out = sc.first;
        while (t < end)
        {
            // One sphere, its images added up
            const int p = bucket[std::size_t(t)].particle;
            double share = 0.0;
            while (t < end && bucket[std::size_t(t)].particle == p)
                share += bucket[std::size_t(t++)].fraction;
            const ImmersedSphere& s = spheres[std::size_t(p)];
            detail::SolidShare& sh = shares_[std::size_t(out++)];
            sh.particle = p;
            sh.weight = sc.B*share/epsSum[std::size_t(k)];
            double v[3], w[3];
            for (int a = 0; a < 3; ++a)
            {
                double r = xn[a] - (s.centre[a] - origin_[a])/dx;
                if (d.boundary[a] == Boundary::periodic) r -= n[a]*std::round(r/n[a]);
                sh.lever[a] = r;
                v[a] = units_.velocityToLattice(s.velocity[a]);
                w[a] = s.angularVelocity[a]*dt;
            }
            sh.us[0] = v[0] + (w[1]*sh.lever[2] - w[2]*sh.lever[1]);
            sh.us[1] = v[1] + (w[2]*sh.lever[0] - w[0]*sh.lever[2]);
            sh.us[2] = v[2] + (w[0]*sh.lever[1] - w[1]*sh.lever[0]);
        }
        sc.count = out - sc.first;
        eps_[std::size_t(k)] = eps;
        cells_[std::size_t(k)] = sc;
    }
    for (const std::int64_t cell : cellIndex_)
    {
        const int iz = int(cell/(std::int64_t(d.nx)*d.ny));
        const int iy = int((cell/d.nx) % d.ny);
        lattice_.mark(int(cell % d.nx), iy, iz);
    }

    nParticles_ = nSpheres;
    latticeForces_.assign(nParticles_, Eigen::Vector3d::Zero());
    latticeTorques_.assign(nParticles_, Eigen::Vector3d::Zero());
    forces_.assign(nParticles_, Eigen::Vector3d::Zero());
    torques_.assign(nParticles_, Eigen::Vector3d::Zero());
    clearAccumulators();
}

void ImmersedBoundary::update(const dem::Particles& particles)
{
    std::vector<ImmersedSphere> spheres(particles.size());
    for (std::size_t p = 0; p < particles.size(); ++p)
    {
        spheres[p].centre = particles.position[p];
        spheres[p].velocity = particles.velocity[p];
        spheres[p].angularVelocity = particles.angularVelocity[p];
        spheres[p].radius = particles.radius[p];
    }
    update(spheres);
}

void ImmersedBoundary::step()
{
    if (collision_ == SolidCollision::bounceBackNonEquilibrium)
    {
        auto p = policy<SolidCollision::bounceBackNonEquilibrium>();
        lattice_.step(p);
    }
    else
    {
        auto p = policy<SolidCollision::superposition>();
        lattice_.step(p);
    }
    reduce();
}

void ImmersedBoundary::reduce()
{
    for (std::size_t p = 0; p < nParticles_; ++p)
    {
        Eigen::Vector3d F = Eigen::Vector3d::Zero(), T = Eigen::Vector3d::Zero();
        for (int t = 0; t < threads_; ++t)
        {
            const double* a = accumulators_.data() + std::size_t(t)*threadStride_ + 6*p;
            F += Eigen::Vector3d(a[0], a[1], a[2]);
            T += Eigen::Vector3d(a[3], a[4], a[5]);
        }
        latticeForces_[p] = F;
        latticeTorques_[p] = T;
        for (int a = 0; a < 3; ++a)
        {
            forces_[p][a] = units_.forceToSI(F[a]);
            torques_[p][a] = units_.torqueToSI(T[a]);
        }
    }
}

double ImmersedBoundary::solidFraction(int ix, int iy, int iz) const
{
    const std::int32_t s = slot_[std::size_t(lattice_.domain().index(ix, iy, iz))];
    return s < 0 ? 0.0 : eps_[std::size_t(s)];
}

double ImmersedBoundary::weight(int ix, int iy, int iz) const
{
    const std::int32_t s = slot_[std::size_t(lattice_.domain().index(ix, iy, iz))];
    return s < 0 ? 0.0 : cells_[std::size_t(s)].B;
}

double ImmersedBoundary::totalSolidFraction() const
{
    double sum = 0.0;
    for (const double e : eps_) sum += e;
    return sum;
}

double ImmersedBoundary::totalWeight() const
{
    double sum = 0.0;
    for (const detail::SolidCell& c : cells_) sum += c.B;
    return sum;
}

} // namespace fines::lbm
