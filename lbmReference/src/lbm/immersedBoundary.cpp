#include "lbm/immersedBoundary.h"

#include "dem/particles.h"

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
    : lattice_(lattice), units_(units), collision_(collision), solid_(lattice, units, origin)
{
    if (!(std::abs(units.tau - lattice.tau()) <= 1e-12 * lattice.tau()))
    {
        std::ostringstream msg;
        msg << "lbm::ImmersedBoundary: the units' tau = " << units.tau
            << " is not the lattice's tau = " << lattice.tau();
        throw std::invalid_argument(msg.str());
    }
    clearAccumulators();
}

void ImmersedBoundary::clearAccumulators()
{
    const int threads = maxThreads();
    // 6 doubles per particle, rounded up to whole cache lines per thread
    const std::size_t stride = ((6 * nParticles_ + 7) / 8) * 8 + 8;
    if (threads != threads_ || stride != threadStride_ || accumulators_.empty())
    {
        threads_ = threads;
        threadStride_ = stride;
        accumulators_.assign(std::size_t(threads_) * threadStride_, 0.0);
    }
    else std::fill(accumulators_.begin(), accumulators_.end(), 0.0);
}

void ImmersedBoundary::update(const std::vector<ImmersedSphere>& spheres)
{
    solid_.update(spheres);
    finishUpdate(spheres.size());
}

void ImmersedBoundary::finishUpdate(std::size_t nSpheres)
{
    nParticles_ = nSpheres;
    latticeForces_.assign(nParticles_, Eigen::Vector3d::Zero());
    latticeTorques_.assign(nParticles_, Eigen::Vector3d::Zero());
    forces_.assign(nParticles_, Eigen::Vector3d::Zero());
    torques_.assign(nParticles_, Eigen::Vector3d::Zero());
    clearAccumulators();
}

void ImmersedBoundary::update(const dem::Particles& particles)
{
    std::vector<ImmersedSphere>& spheres = sphereScratch_;
    spheres.resize(particles.size());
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
    sweep();
    reduce();
}

void ImmersedBoundary::sweep()
{
    if (collision_ == SolidCollision::bounceBackNonEquilibrium)
        sweepWith<SolidCollision::bounceBackNonEquilibrium>();
    else sweepWith<SolidCollision::superposition>();
}

template<SolidCollision S>
void ImmersedBoundary::sweepWith()
{
    auto p = policy<S>();
    if (batchedCells_)
    {
        lattice_.step(p);
        return;
    }
    CellByCell<Policy<S>> oneByOne{p};
    lattice_.step(oneByOne);
}

void ImmersedBoundary::reduce()
{
    for (std::size_t p = 0; p < nParticles_; ++p)
    {
        Eigen::Vector3d F = Eigen::Vector3d::Zero(), T = Eigen::Vector3d::Zero();
        for (int t = 0; t < threads_; ++t)
        {
            const double* a = accumulators_.data() + std::size_t(t) * threadStride_ + 6 * p;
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
    const std::int32_t s = solid_.slotOf(lattice_.domain().index(ix, iy, iz));
    return s < 0 ? 0.0 : solid_.solidFraction(s);
}

double ImmersedBoundary::weight(int ix, int iy, int iz) const
{
    const std::int32_t s = solid_.slotOf(lattice_.domain().index(ix, iy, iz));
    return s < 0 ? 0.0 : solid_.cell(s).B;
}

} // namespace fines::lbm
