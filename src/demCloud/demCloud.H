/*---------------------------------------------------------------------------*\
Class
    Foam::demCloud

Description
    The DEM cloud of a resolved CFD-DEM case: the project's DEM engine
    (fines::dem::DemSystem) built from the case by demCloudScene (mesh box
    and patches, transportProperties, constant/demCloudProperties with the
    run-time selected contactModel, colloidModel and lubricationModel).

    evolve(dt) advances the DEM over one fluid step in n equal sub-steps,
    n = ceil(dt/dt_bound), dt_bound = lambda sqrt(min m / k_n) of eq (14),
    or the DEM's lubrication bound where smaller (DemSystem::timeStepBound;
    n = 1 without either law), with the hydrodynamic force and torque set
    by the coupling held constant over the sub-steps.

    write() at the run's write times: the OpenFOAM lagrangian cloud
    <time>/lagrangian/demCloud (positions, and d, U, omega, fHydro, fDlvo,
    fLub, fContact; each processor writes the particles in its cells) for
    foamToVTK -lagrangian and ParaView, a row per particle of the
    project's particle time series <case>/particles.csv (master only), and
    the full DEM state <time>/uniform/demCloudState, from which a run
    started at that time (startFrom latestTime) continues.

    Parallel: the DEM is replicated on every processor (particles are few);
    the coupling reduces the hydrodynamic forces over the processors before
    they are set, so every processor holds identical forces and states.

SourceFiles
    demCloud.C

\*---------------------------------------------------------------------------*/

#ifndef demCloud_H
#define demCloud_H

#include "fvMesh.H"
#include "vectorList.H"

#include "dem/particleTimeSeries.h"
#include "dem/scene.h"

#include <memory>

namespace Foam
{

class demCloud
{
    const fvMesh& mesh_;

    fines::dem::Scene scene_;

    fines::dem::DemSystem system_;

    //- The particle time series, on the master only
    std::unique_ptr<fines::dem::ParticleTimeSeriesWriter> series_;

    //- Sub-steps of the last evolve
    label lastSubSteps_;

    //- The run continues from a written DEM state (restart)
    bool restarted_;

public:

    //- Runtime type information
    ClassName("demCloud");

    //- From the case of mesh; FatalIOError on bad input. A run that starts
    //  from a written time (time index above 0, startFrom latestTime)
    //  continues from that time's DEM state <time>/uniform/demCloudState
    //  (FatalError when missing) and continues particles.csv after it
    explicit demCloud(const fvMesh& mesh);

    //- The file of the DEM state at the current time
    fileName statePath() const;

    //- Whether the run continues from a written DEM state
    bool restarted() const { return restarted_; }

    const fines::dem::Scene& scene() const { return scene_; }

    const fines::dem::DemSystem& system() const { return system_; }

    //- For restoring a kept state (failureDetectors' last good state)
    fines::dem::DemSystem& system() { return system_; }

    label size() const { return label(system_.particles().size()); }

    //- Set the hydrodynamic force [N] and torque [N m] of every particle
    //  (identical on all processors), held over the next evolve
    void setHydrodynamicForces(const vectorList& force, const vectorList& torque);

    //- Advance the DEM by the fluid step dt [s] in eq (14) sub-steps;
    //  throws fines::dem::SimulationError from DemSystem (what failed, which
    //  particle, when), for failureDetectors to write the last good state
    void evolve(scalar dt);

    label lastSubSteps() const { return lastSubSteps_; }

    //- Write the lagrangian cloud of the current time, a row per particle
    //  of particles.csv, and the full DEM state (DemSystem::writeState:
    //  binary, exact, contact histories included) to statePath(), which a
    //  restart reads (each processor writes its own copy)
    void write() const;
};

} // End namespace Foam

#endif
