// The LBM-DEM coupling: one time step for the fluid and the particles, with
// optional DEM sub-steps (the paper, sections 3.3-3.4).
//
// One coupled step of CoupledSystem::step(), from time t to t + dt_fluid:
//     1. ib.update(dem.particles()): solid fractions, marks and rigid-body
//        velocities from the particles' positions and velocities at t;
//     2. one fluid step with the immersed-boundary policy (ib.step());
//     3. the IB force and torque of that step (SI, eqs (21)-(22)) into every
//        particle's externalForce / externalTorque (fixed particles too, so
//        that their load can be written out; the DEM does not move them),
//        plus the driving pressure gradient's force on the particle's volume
//        (below);
//     4. the DEM advanced by dt_fluid in n equal sub-steps, the external force
//        held constant over them.
// dt_fluid is the lattice time step in SI, LatticeUnits::dt. n is the user's
// (subSteps >= 1), or, with subSteps = 0, the smallest n with
// dt_fluid / n <= dem.timeStepBound(lambda) (eq (14)), chosen anew each step
// (1 when the bound is infinite: no contact law or no free particle).
//
// The driving force: a body force g on the fluid stands for a mean pressure
// gradient, -grad p = rho g. The lattice has no such pressure field, so the
// IB force of eq (21) holds only the disturbance's share; a sphere in a real
// pressure gradient also feels -grad p V_p (the "buoyancy" of the driving
// pressure: in the Zick and Homsy array it is the difference between the
// force G L^3 per sphere and the IB drag G (L^3 - V_p)). drivingForceDensity
// [N/m^3] is that -grad p; V_p = 4/3 pi r^3.
//
// The class references the three parts; they must outlive it, and the IB
// must be built on the same lattice and units. Nothing else (body force on the
// fluid, gravity on the particles, output) is its business.
#pragma once

#include "lbm/fluidLattice.h"
#include "lbm/immersedBoundary.h"
#include "lbm/units.h"

#include <Eigen/Core>

#include <cstdint>

namespace fines::dem
{
class DemSystem;
}

namespace fines::lbm
{

struct CouplingOptions
{
    //- DEM sub-steps per fluid step; 0: from eq (14) with lambda
    int subSteps = 0;
    //- The safety factor of eq (14), lambda sqrt(m / k_n)
    double lambda = 0.1;
    //- The mean pressure gradient -grad p standing behind the fluid's body
    //  force [N/m^3], applied to every particle's volume; zero: none
    Eigen::Vector3d drivingForceDensity = Eigen::Vector3d::Zero();
};

//- Wall-clock seconds spent in each part of the coupled steps taken: where
//  a run's time goes (lbmDem's summary.json and log)
struct CouplingCost
{
    //- ImmersedBoundary::update: solid fractions, marks, the marked-cell lists
    double immersedBoundaryUpdate = 0.0;
    //- The fused stream-collide sweep, the marked cells' solid operator included
    double fluidSweep = 0.0;
    //- The per-thread forces summed, and into the particles' external loads
    double forceReduction = 0.0;
    //- The DEM sub-steps
    double demSubSteps = 0.0;

    double total() const
    {
        return immersedBoundaryUpdate + fluidSweep + forceReduction + demSubSteps;
    }
};

class CoupledSystem
{
  public:
    //- Throws std::invalid_argument when subSteps < 0, lambda <= 0 (with
    //  subSteps = 0) or units.tau differs from the lattice's
    CoupledSystem(FluidLattice& lattice, ImmersedBoundary& ib, dem::DemSystem& dem,
                  const LatticeUnits& units, const CouplingOptions& options = {});

    //- One coupled step (see above)
    void step();
    void run(std::int64_t steps);

    //- DEM sub-steps the next step takes (the user's, or eq (14))
    int subStepsFor() const;
    //- Where the steps' time went (since construction)
    const CouplingCost& cost() const { return cost_; }
    //- Sub-steps of the last step (0 before the first)
    int lastSubSteps() const { return lastSubSteps_; }

    //- Fluid time step [s] (LatticeUnits::dt)
    double timeStep() const { return units_.dt; }
    //- Simulated time [s] and coupled steps taken
    double time() const { return time_; }
    std::int64_t stepCount() const { return steps_; }
    //- For a restart: the step count (time = steps dt, as step() sets it) and
    //  the sub-steps of the last step. The lattice and the DEM restore their
    //  own state (FluidLattice::readState, DemSystem::readState).
    void restoreSteps(std::int64_t steps, int lastSubSteps);

    FluidLattice& lattice() { return lattice_; }
    ImmersedBoundary& immersedBoundary() { return ib_; }
    dem::DemSystem& dem() { return dem_; }
    const LatticeUnits& units() const { return units_; }

  private:
    FluidLattice& lattice_;
    ImmersedBoundary& ib_;
    dem::DemSystem& dem_;
    LatticeUnits units_;
    CouplingOptions options_;
    double time_ = 0.0;
    std::int64_t steps_ = 0;
    int lastSubSteps_ = 0;
    CouplingCost cost_;
};

} // namespace fines::lbm
