/*---------------------------------------------------------------------------*\
Class
    Foam::failureDetectors

Description
    The run-time failure detectors of resolvedDemFoam and the last good
    state. Every failure ends the run the same way: the state of the last
    step that passed every check (fluid fields U, p, phi, the DEM system and
    the coupling's memory) is written at its own time, as an ordinary write
    time that the run can restart from (startFrom latestTime), and a
    FatalError names what failed, where (cell and position, or particle id
    and position) and when (time and time step).

    The checks, in the order of a time step:
    - before the step (the step size known):
      - fixed-step Courant number (adjustTimeStep no): the largest cell
        Courant number above controlDict maxCo (default 1) fails; with an
        adjustable step maxCo holds the step instead;
      - the fluid step against the particle relaxation time: a free
        particle much lighter than the fluid (rho_p/rho_f below
        lightParticleDensityRatio, 0.25) fails at a step dt below
        lightParticleStepCoeff (0.018) rho_f/rho_p tau_p, tau_p =
        m_p / (6 pi mu a) its Stokes relaxation time: there the explicit
        coupling of a light particle diverges, as measured by
        tests/openfoam/resolvedDemFoam/lightParticleSweep.py (the numbers
        in src/demCloud/README.md); both are controlDict entries,
        lightParticleStepCoeff 0 switches the check off; with an explicit
        drag (coupling { implicitDrag false; }) a step above
        explicitDragStepCoeff (0.3, controlDict, 0 off) min(1, rho_p/rho_f)
        tau_p of any free particle fails;
    - after each solve of the PIMPLE loop: a non-finite U or p in any cell
      fails (before OpenFOAM's own bookkeeping of the solvers reads a NaN);
    - in the DEM sub-steps: fines::dem::SimulationError from DemSystem (a
      particle state not finite, a centre through a wall, and whatever
      DemSystem's own detectors add) fails.

    Parallel: every check is reduced over the processors, so all of them
    fail together and write their part of the last good state.

SourceFiles
    failureDetectors.C

\*---------------------------------------------------------------------------*/

#ifndef failureDetectors_H
#define failureDetectors_H

#include "demCloud.H"
#include "resolvedCoupling.H"
#include "volFields.H"
#include "surfaceFields.H"

namespace Foam
{

class failureDetectors
{
    //- The run's time, set back to the last good state's on a failure
    Time& runTime_;
    const fvMesh& mesh_;
    volVectorField& U_;
    volScalarField& p_;
    surfaceScalarField& phi_;
    demCloud& cloud_;
    resolvedCoupling& coupling_;

    //- Fluid density [kg/m^3] and kinematic viscosity [m^2/s]
    const scalar rho_;
    const scalar nu_;

    //- The last good state
    volVectorField goodU_;
    volScalarField goodP_;
    surfaceScalarField goodPhi_;
    fines::dem::DemSystem goodSystem_;
    resolvedCoupling::State goodCoupling_;
    scalar goodTime_;
    label goodIndex_;

    //- The time index of the last time on disk (the start or a write)
    label writtenIndex_;

    //- The first non-empty of the processors' messages, on all processors
    static string firstOnAnyProcessor(const string& local);

public:

    //- Runtime type information
    ClassName("failureDetectors");

    //- Light particles, rho_p/rho_f below this, are checked (measured:
    //  0.2 broke, 0.3 did not; controlDict lightParticleDensityRatio)
    static constexpr scalar lightParticleDensityRatio = 0.25;

    //- Their step must be at least this times rho_f/rho_p tau_p (measured:
    //  between the largest broken and the smallest stable step the
    //  coefficient lies in 0.015-0.02 at every ratio; controlDict
    //  lightParticleStepCoeff, 0 switches the check off)
    static constexpr scalar lightParticleStepCoeff = 0.018;

    //- With an explicit drag the step must stay below this times
    //  min(1, rho_p/rho_f) tau_p (measured: 0.3 stable, 0.4 diverged)
    static constexpr scalar explicitDragStepCoeff = 0.3;

    failureDetectors
    (
        Time& runTime,
        volVectorField& U,
        volScalarField& p,
        surfaceScalarField& phi,
        demCloud& cloud,
        resolvedCoupling& coupling,
        scalar rho,
        scalar nu
    );

    //- The step's Courant number (fixed step) and the step against the
    //  light particles' relaxation time, before the step is taken (deltaT
    //  set, the time not yet advanced)
    void checkBeforeStep(bool adjustTimeStep, scalar maxCo);

    //- Non-finite U or p, after stage (a solve of the PIMPLE loop: the
    //  momentum predictor, each pressure solution, the velocity correction)
    void checkFluid(const char* stage);

    //- The DEM sub-steps of the fluid step, failing on a SimulationError
    void evolveCloud(scalar dt);

    //- The current state passed every check: keep it as the last good one
    void keep();

    //- The current time was written (it is on disk: nothing to rewrite)
    void written();

    //- Write the last good state (unless already on disk) and stop with a
    //  FatalError: what failed and where, at the step that failed
    void fail(const string& what);
};

} // End namespace Foam

#endif
