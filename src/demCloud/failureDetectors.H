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

    At the start a free particle lighter than lightParticleDensityRatio
    (0.05, controlDict; 0 off) times the fluid is refused: below it a
    sphere launched into fluid at rest turns back by 5-7% of its speed
    (benchmarks/stabilityMap, density sweep).

    The checks, in the order of a time step:
    - before the step (the step size known):
      - fixed-step Courant number (adjustTimeStep no): the largest cell
        Courant number above controlDict maxCo (default 1) fails; with an
        adjustable step maxCo holds the step instead;
      - the fluid step against the particle relaxation time: with an
        explicit drag (coupling { implicitDrag false; }) a step above
        explicitDragStepCoeff (0.25, controlDict, 0 off) min(1,
        rho_p/rho_f)^2 tau_p of any free particle fails, tau_p =
        m_p/(6 pi mu a) its Stokes relaxation time. The implicit drag (the
        default) was stable at every step and density ratio, down to
        rho_p/rho_f = 0.01, that tests/openfoam/resolvedDemFoam/
        lightParticleSweep.py tried (src/demCloud/README.md), so it has no
        such bound;
    - after each solve of the PIMPLE loop: a non-finite U or p in any cell
      fails (before OpenFOAM's own bookkeeping of the solvers reads a NaN);
    - after the PIMPLE loop: the fluid's energy ledger. In a closed box
      (walls at rest, periodic, empty or symmetry sides) the kinetic energy
      E = rho/2 sum |U|^2 V can only grow by the work of the fvOptions
      sources, the particles' penalty and the coupling's returned momentum,
      W = rho sum dt (a_sources + a_deficit - chi (U - U_rigid)) . U V
      (Euler implicit: with the work at the new velocity the viscous and
      time-stepping dissipation only lower E - W). Over windows of
      fluidEnergyWindow (20) steps, E - E_0 - W above fluidEnergyTolerance
      (0.1; controlDict, 0 off) times E_0 + sum |work| fails: a PISO loop
      with too few correctors for its step (stabilityMap, courant sweep)
      creates energy while the fields stay finite. Open boundaries (inlets,
      outlets, moving walls) carry energy the ledger does not count: there
      it is off, said once in the log;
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

    //- The fluid's energy ledger over the current window: whether it is on
    //  (a closed box, fluidEnergyTolerance > 0), the energy at the window's
    //  start, the work since and its absolute sum, the window's first step
    bool energyLedger_;
    scalar energyTolerance_;
    label energyWindow_;
    scalar windowEnergy_;
    scalar windowWork_;
    scalar windowWorkMagnitude_;
    label windowStart_;
    scalar lastEnergy_ = 0;

    //- The first non-empty of the processors' messages, on all processors
    static string firstOnAnyProcessor(const string& local);

public:

    //- Runtime type information
    ClassName("failureDetectors");

    //- A free particle lighter than this times the fluid is refused at the
    //  start (controlDict lightParticleDensityRatio, 0 off)
    static constexpr scalar lightParticleDensityRatio = 0.05;

    //- The fluid energy ledger's tolerance and window (controlDict
    //  fluidEnergyTolerance, fluidEnergyWindow)
    static constexpr scalar fluidEnergyTolerance = 0.1;
    static constexpr label fluidEnergyWindow = 20;

    //- With an explicit drag the step must stay below this times
    //  min(1, rho_p/rho_f)^2 tau_p (measured: src/demCloud/README.md)
    static constexpr scalar explicitDragStepCoeff = 0.25;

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

    //- The step's Courant number (fixed step) and, with an explicit drag,
    //  the step against the particles' relaxation time, before the step is
    //  taken (deltaT
    //  set, the time not yet advanced)
    void checkBeforeStep(bool adjustTimeStep, scalar maxCo);

    //- Non-finite U or p, after stage (a solve of the PIMPLE loop: the
    //  momentum predictor, each pressure solution, the velocity correction)
    void checkFluid(const char* stage);

    //- The fluid's energy ledger after the PIMPLE loop (before the
    //  particles move), sourceAcceleration the fvOptions' sources at the
    //  solved U, fvOptions(U) & U [m/s^2]
    void checkFluidEnergy(const volVectorField& sourceAcceleration);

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
