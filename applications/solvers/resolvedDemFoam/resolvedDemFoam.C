/*---------------------------------------------------------------------------*\
Application
    resolvedDemFoam

Description
    Transient solver for incompressible laminar flow of a Newtonian fluid
    (PIMPLE) with resolved DEM particles (particles larger than the cells):
    the project's DEM engine with contact, DLVO and lubrication submodels
    (libdemCloud, constant/demCloudProperties), coupled by a fictitious-
    domain method on a uniform box mesh with cyclic patches and no-slip
    walls (resolvedCoupling: solid fraction epsilonSolid from the exact
    sphere-cell overlap, the rigid-body velocity imposed in covered cells
    by an implicit penalty inside the PIMPLE solve, force and torque from
    the momentum exchange).

    The flow is driven by fvOptions (the paper's applied body force / mean
    pressure gradient, e.g. vectorSemiImplicitSource). The time step is
    adjustable on maxCo (and maxDeltaT), and held below the diffusion bound
    of the PISO loop with particles (diffusionLimit.H, maxDiffusionNumber). Each time step: PIMPLE, then the
    hydrodynamic force and torque on each particle, then the DEM sub-steps of
    eq (14) under that force, then the solid fraction at the new positions.

    At each write time: the fields (U, p, epsilonSolid), the lagrangian cloud
    lagrangian/demCloud, a row per particle of particles.csv, the DEM and
    coupling states in uniform/ (demCloudState, resolvedCouplingState), and
    a progress line (simulated time, percentage, time left). A run started
    from a written time (startFrom latestTime) continues from those states
    and continues particles.csv (src/demCloud/README.md, Restart).

    Failures are detected at run time (failureDetectors, libdemCloud): a
    fixed step's Courant number above maxCo, with an explicit drag the step
    against a particle's relaxation time, a non-finite U or p, and the DEM's errors
    (a particle's state not finite, a centre through a wall, DemSystem's
    own detectors). The run then writes the last good state at its time and
    stops with a FatalError naming what failed, where and when.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pimpleControl.H"
#include "fvOptions.H"

#include "demCloud.H"
#include "resolvedCoupling.H"
#include "failureDetectors.H"
#include "demCloudDictionary.H"
#include "demCloudScene.H"

#include "dem/progress.h"

#include "sigFpe.H"
#include "inputErrors.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- At the start (not a restart) the fluid inside the particles moves with
//  them: the force on a particle (the momentum exchange plus the internal
//  fluid's inertia, the change of its momentum) takes the fluid inside as
//  part of the particle, and a particle launched with a velocity into fluid
//  at rest inside it would otherwise pay for the internal fluid's
//  acceleration as if it were drag (measured: the velocity reversed, -0.23 v0
//  at rho_p/rho_f = 1; benchmarks/stabilityMap, density sweep). The first
//  pressure solve makes the flow divergence-free again.
void startInternalFluidRigid
(
    volVectorField& U,
    surfaceScalarField& phi,
    const resolvedCoupling& coupling
)
{
    U += coupling.epsilonSolid()*(coupling.Urigid() - U);
    U.correctBoundaryConditions();
    phi = fvc::flux(U);
}


//- The largest step not above dtMax [s] that lands on the next write time
//  with writeControl adjustableRunTime (the step to the write cut into equal
//  parts), else dtMax. Time::setDeltaT's own adjustment to the write time may
//  lengthen a step by up to twice, beyond maxDeltaT and any bound, which a
//  bound on stability cannot allow.
scalar boundedStepToWrite(const Time& runTime, const scalar dtMax)
{
    const dictionary& control = runTime.controlDict();
    const word writeControl(control.get<word>("writeControl"));
    if (writeControl != "adjustableRunTime" && writeControl != "adjustable")
    {
        return dtMax;
    }
    const scalar interval = control.get<scalar>("writeInterval");
    const scalar sinceStart = runTime.value() - runTime.startTime().value();
    // The write just passed counts as reached within round-off
    const scalar written = std::floor(sinceStart/interval + 1e-6);
    const scalar toWrite = (written + 1)*interval - sinceStart;
    const scalar parts = std::ceil(toWrite/dtMax*(1 - 1e-9));
    return toWrite/max(parts, scalar(1));
}


//- The progress line at a write time, on the master: simulated time since
//  the start of this run, wall time, cell-steps per second
void printRunProgress
(
    const Time& runTime,
    const scalar startTime,
    const fines::dem::ProgressClock::time_point start,
    const scalar nCells,
    const label steps
)
{
    if (!Pstream::master()) return;
    const scalar wall = fines::dem::secondsSince(start);
    fines::dem::printProgress
    (
        runTime.value() - startTime,
        runTime.endTime().value() - startTime,
        wall,
        wall > 0 ? nCells*steps/wall : 0,
        "cell-steps/s"
    );
}

//- Wall-clock seconds of each part of the time loop: the log's last line
//  and summary.json (on the master: its own process's time)
struct SolverCost
{
    double momentum = 0, pressure = 0, particleForces = 0, demSubSteps = 0,
        coverUpdate = 0, outputAndChecks = 0;

    fines::dem::CostParts parts() const
    {
        return
        {
            {"momentum", momentum}, {"pressure", pressure},
            {"particleForces", particleForces}, {"demSubSteps", demSubSteps},
            {"coverUpdate", coverUpdate}, {"outputAndChecks", outputAndChecks}
        };
    }
};

//- The cost on the terminal, and summary.json in the case folder: the wall
//  time, steps and cells of this run, with its parts
void writeCost
(
    const Time& runTime,
    const SolverCost& cost,
    const scalar wall,
    const label steps,
    const scalar nCells,
    const scalar inertiaScale
)
{
    if (!Pstream::master()) return;
    const fines::dem::CostParts parts = cost.parts();
    fines::dem::printCostBreakdown("resolvedDemFoam", wall, parts);
    OFstream os(runTime.globalPath()/"summary.json");
    os  << "{\n  \"steps\": " << steps << ",\n  \"cells\": " << nCells
        << ",\n  \"simulatedTime_s\": " << runTime.value()
        << ",\n  \"wallTime_s\": " << wall
        << ",\n  \"cellStepsPerSecond\": " << (wall > 0 ? nCells*steps/wall : 0)
        << ",\n  \"inertiaScale\": " << inertiaScale
        << ",\n  \"cost_s\": {";
    for (const auto& [name, seconds] : parts)
    {
        os  << "\"" << name.c_str() << "\": " << seconds << ", ";
    }
    os  << "\"total\": " << wall << "}\n}\n";
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient solver for incompressible laminar flow with resolved DEM"
        " particles (contact, DLVO, lubrication) on a uniform box mesh."
    );

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"

    // OpenFOAM's floating-point trap (trapFpe) would end a run that produces
    // a NaN or an overflow with a bare SIGFPE; untrapped, the NaN reaches the
    // failure detectors, which name the cell or particle and write the last
    // good state first
    sigFpe::unset(true);
    inputErrors::throwWhileReading();
    try
    {
        #include "createTime.H"
        #include "createMesh.H"
        #include "createControl.H"
        #include "createTimeControls.H"
        #include "createFields.H"
        #include "initContinuityErrs.H"

        demCloud cloud(mesh);
        resolvedCoupling coupling(mesh, cloud, rho.value(), nu.value());
        if (inertiaScale != 1)
        {
            Info<< "Inertia scale " << inertiaScale << " (transportProperties "
                << "inertiaScale): the fluid's and the particles' densities "
                << "times it, nu = " << nu.value() << " m^2/s solved; the forces "
                << "keep their values" << nl << endl;
        }

        Info<< "Solid volume " << coupling.solidVolume() << " m^3, "
            << coupling.solidVolume()/gSum(mesh.V()) << " of the box" << nl << endl;

        if (!cloud.restarted())
        {
            startInternalFluidRigid(U, phi, coupling);
        }

        #include "CourantNo.H"
        #include "setInitialDeltaT.H"

        if (runTime.timeIndex() == 0)
        {
            cloud.write();
        }

        // Run-time failure detection; the start is the first good state
        failureDetectors detectors
        (
            runTime, U, p, phi, cloud, coupling, rho.value(), nu.value()
        );

        const scalar smallestCellEdge = Foam::smallestCellEdge(mesh);
        bool diffusionWarned = false;

        const auto start = fines::dem::ProgressClock::now();
        const scalar startTime = runTime.value();
        const scalar nCells = returnReduce(mesh.nCells(), sumOp<label>());
        label steps = 0;

        Info<< "\nStarting time loop\n" << endl;

        SolverCost cost;
        auto since = fines::dem::ProgressClock::now();

        inputErrors::exitWhileRunning();
        while (runTime.run())
        {
            #include "readTimeControls.H"
            #include "CourantNo.H"
            #include "setDeltaT.H"
            #include "diffusionLimit.H"
            detectors.checkBeforeStep(adjustTimeStep, maxCo);

            ++runTime;

            Info<< "Time = " << runTime.timeName() << nl << endl;

            fines::dem::chargeSince(cost.outputAndChecks, since);

            // --- Pressure-velocity PIMPLE corrector loop
            while (pimple.loop())
            {
                #include "UEqn.H"
                fines::dem::chargeSince(cost.momentum, since);

                // --- Pressure corrector loop
                while (pimple.correct())
                {
                    #include "pEqn.H"
                }
                fines::dem::chargeSince(cost.pressure, since);
            }

            detectors.checkFluidEnergy(drivingScale*fvOptions(U) & U);
            fines::dem::chargeSince(cost.outputAndChecks, since);

            // --- The particles: forces from the flow, DEM sub-steps, new cover
            coupling.setForces(U);
            fines::dem::chargeSince(cost.particleForces, since);
            detectors.evolveCloud(runTime.deltaTValue());
            fines::dem::chargeSince(cost.demSubSteps, since);
            coupling.update();
            fines::dem::chargeSince(cost.coverUpdate, since);
            detectors.keep();
            ++steps;

            Info<< "demCloud: " << cloud.lastSubSteps() << " DEM sub-steps" << endl;

            runTime.write();

            if (runTime.writeTime())
            {
                cloud.write();
                coupling.writeState();
                detectors.written();
                printRunProgress(runTime, startTime, start, nCells, steps);
            }

            runTime.printExecutionTime(Info);
        }
        fines::dem::chargeSince(cost.outputAndChecks, since);
        writeCost
        (
            runTime, cost, fines::dem::secondsSince(start), steps, nCells,
            inertiaScale
        );

        Info<< "End\n" << endl;

        return 0;
    }
    catch (Foam::error& err)
    {
        inputErrors::exitWith(err);
    }
}


// ************************************************************************* //
