#include "lbm/coupledSystem.h"

#include "colloid/detachment.h"
#include "dem/demSystem.h"
#include "dem/progress.h"
#include "dem/subSteps.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace fines::lbm
{

CoupledSystem::CoupledSystem(FluidLattice& lattice, ImmersedBoundary& ib, dem::DemSystem& dem,
                             const LatticeUnits& units, const CouplingOptions& options)
    : lattice_(lattice), ib_(ib), dem_(dem), units_(units), options_(options)
{
    if (options_.subSteps < 0)
    {
        throw std::invalid_argument("CoupledSystem: subSteps must be >= 0 (0: from eq (14)), got "
                                    + std::to_string(options_.subSteps));
    }
    if (options_.subSteps == 0 && !(options_.lambda > 0.0))
    {
        throw std::invalid_argument("CoupledSystem: lambda of eq (14) must be > 0, got "
                                    + std::to_string(options_.lambda));
    }
    if (std::abs(units_.tau - lattice_.tau()) > 1e-12 * units_.tau)
    {
        std::ostringstream msg;
        msg << "CoupledSystem: units.tau = " << units_.tau
            << " but the lattice has tau = " << lattice_.tau();
        throw std::invalid_argument(msg.str());
    }
}

int CoupledSystem::subStepsFor() const
{
    if (options_.subSteps > 0) return options_.subSteps;
    return dem::demSubSteps(units_.dt, dem_.timeStepBound(options_.lambda));
}

void CoupledSystem::step()
{
    dem::Particles& p = dem_.particles();
    dem::ProgressClock::time_point since = dem::ProgressClock::now();
    ib_.update(p);
    dem::chargeSince(cost_.immersedBoundaryUpdate, since);
    ib_.sweep();
    dem::chargeSince(cost_.fluidSweep, since);
    ib_.reduce();
    const auto& F = ib_.forces();
    const auto& T = ib_.torques();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.externalForce[i] =
            F[i] + colloid::sphereVolume(p.radius[i]) * options_.drivingForceDensity;
        p.externalTorque[i] = T[i];
    }
    dem::chargeSince(cost_.forceReduction, since);
    const int n = subStepsFor();
    const double h = units_.dt / n;
    for (int k = 0; k < n; ++k) dem_.step(h);
    dem::chargeSince(cost_.demSubSteps, since);
    lastSubSteps_ = n;
    ++steps_;
    time_ = steps_ * units_.dt;
}

void CoupledSystem::restoreSteps(std::int64_t steps, int lastSubSteps)
{
    if (steps < 0 || lastSubSteps < 0)
    {
        throw std::invalid_argument("CoupledSystem::restoreSteps: negative step count "
                                    + std::to_string(steps) + " or sub-steps "
                                    + std::to_string(lastSubSteps));
    }
    steps_ = steps;
    lastSubSteps_ = lastSubSteps;
    time_ = steps_ * units_.dt;
}

void CoupledSystem::run(std::int64_t steps)
{
    for (std::int64_t s = 0; s < steps; ++s) step();
}

} // namespace fines::lbm
