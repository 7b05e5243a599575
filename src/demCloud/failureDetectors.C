#include "failureDetectors.H"
#include "demCloudDictionary.H"

#include "colloid/detachment.h"

#include "fvc.H"
#include "mathematicalConstants.H"
#include "OStringStream.H"

#include <cmath>

namespace Foam
{
    defineTypeNameAndDebug(failureDetectors, 0);
}


namespace
{

// A position as OpenFOAM writes it, "(x y z)"
Foam::string text(const Foam::vector& v)
{
    Foam::OStringStream os;
    os << v;
    return os.str();
}


// A field copy for the last good state, registered under its own name and
// never written by the run's writes
template<class FieldType>
FieldType keptCopy(const FieldType& field)
{
    return FieldType
    (
        Foam::IOobject
        (
            field.name() + "_lastGood",
            field.instance(),
            field.db(),
            Foam::IOobject::NO_READ,
            Foam::IOobject::NO_WRITE,
            false
        ),
        field
    );
}

// The particle's density over the fluid's
Foam::scalar densityRatio
(
    const fines::dem::Particles& P,
    const Foam::label i,
    const Foam::scalar rhoFluid
)
{
    return P.mass[i]/(fines::colloid::sphereVolume(P.radius[i])*rhoFluid);
}

} // End anonymous namespace


Foam::string Foam::failureDetectors::firstOnAnyProcessor(const string& local)
{
    List<string> messages(Pstream::nProcs());
    messages[Pstream::myProcNo()] = local;
    Pstream::gatherList(messages);
    Pstream::scatterList(messages);
    for (const string& m : messages)
    {
        if (!m.empty())
        {
            return m;
        }
    }
    return string();
}


Foam::failureDetectors::failureDetectors
(
    Time& runTime,
    volVectorField& U,
    volScalarField& p,
    surfaceScalarField& phi,
    demCloud& cloud,
    resolvedCoupling& coupling,
    const scalar rho,
    const scalar nu
)
:
    runTime_(runTime),
    mesh_(U.mesh()),
    U_(U),
    p_(p),
    phi_(phi),
    cloud_(cloud),
    coupling_(coupling),
    rho_(rho),
    nu_(nu),
    goodU_(keptCopy(U)),
    goodP_(keptCopy(p)),
    goodPhi_(keptCopy(phi)),
    goodSystem_(cloud.system()),
    goodCoupling_(coupling.state()),
    goodTime_(runTime.value()),
    goodIndex_(runTime.timeIndex()),
    writtenIndex_(runTime.timeIndex()),
    energyLedger_(false),
    energyTolerance_
    (
        demCloudDictionary::nonNegative
        (
            runTime.controlDict(), "fluidEnergyTolerance",
            "fluid energy ledger tolerance, 0 off [-]", fluidEnergyTolerance
        )
    ),
    energyWindow_
    (
        max
        (
            label(1),
            runTime.controlDict().getOrDefault<label>
            (
                "fluidEnergyWindow", fluidEnergyWindow
            )
        )
    ),
    windowEnergy_(0),
    windowWork_(0),
    windowWorkMagnitude_(0),
    windowStart_(-1)
{
    // Particles much lighter than the fluid: not validated (stabilityMap's
    // density sweep: launched into fluid at rest, a sphere of rho_p/rho_f
    // 0.05 turns back by 0.028 of its launch speed, 0.02 by 0.053, 0.001 by
    // 0.070); refused at the start unless the bound is lowered
    const scalar lightRatio = demCloudDictionary::nonNegative
    (
        runTime.controlDict(), "lightParticleDensityRatio",
        "lowest density ratio rho_p/rho_f of a free particle, 0 off [-]",
        lightParticleDensityRatio
    );
    {
        const fines::dem::Particles& P = cloud.system().particles();
        for (label i = 0; i < cloud.size(); ++i)
        {
            const scalar ratio = densityRatio(P, i, rho);
            if (!P.fixed[i] && ratio < lightRatio)
            {
                FatalErrorInFunction
                    << "particle id " << label(P.id[i]) << " at "
                    << demCloudDictionary::toFoam(P.position[i])
                    << " m is free and lighter than the fluid by rho_p/rho_f = "
                    << ratio << ", below lightParticleDensityRatio "
                    << lightRatio << " (system/controlDict): below it the"
                    << " resolved coupling is not reliable (a sphere launched"
                    << " into fluid at rest turns back by 5-7% of its speed,"
                    << " benchmarks/stabilityMap, density sweep); make it"
                    << " heavier, or set lightParticleDensityRatio 0 to run"
                    << " anyway" << exit(FatalError);
            }
        }
    }

    // The ledger holds in a closed box: constraint sides (periodic, empty,
    // symmetry, processor) and walls at rest
    string open;
    forAll(U.boundaryField(), patchi)
    {
        const fvPatchVectorField& Up = U.boundaryField()[patchi];
        if (!polyPatch::constraintType(Up.patch().type()) && !Up.patch().coupled())
        {
            if (!Up.fixesValue() || gMax(mag(Up)) > 0)
            {
                open = Up.patch().name();
                break;
            }
        }
    }
    // The same verdict on every processor (a patch may be empty on some)
    open = firstOnAnyProcessor(open);
    if (energyTolerance_ <= 0)
    {
        Info<< "failureDetectors: the fluid energy ledger is off"
            << " (fluidEnergyTolerance " << energyTolerance_ << ")" << endl;
    }
    else if (!open.empty())
    {
        Info<< "failureDetectors: the fluid energy ledger is off: patch "
            << open << " is open or moving (energy crosses it uncounted)"
            << endl;
    }
    else
    {
        energyLedger_ = true;
    }
}


void Foam::failureDetectors::checkFluidEnergy
(
    const volVectorField& sourceAcceleration
)
{
    if (!energyLedger_)
    {
        return;
    }
    const scalarField& V = mesh_.V();
    const vectorField& u = U_.primitiveField();
    const scalar energy = 0.5*rho_*gSum(magSqr(u)*V);
    const vectorField coupled
    (
        coupling_.deficitAcceleration().primitiveField()
      - coupling_.chi().primitiveField()
       *(u - coupling_.Urigid().primitiveField())
    );
    const scalar dt = runTime_.deltaTValue();
    const scalar sourceWork =
        rho_*dt*gSum((sourceAcceleration.primitiveField() & u)*V);
    const scalar couplingWork = rho_*dt*gSum((coupled & u)*V);

    const label index = runTime_.timeIndex();
    if (windowStart_ < 0 || index - windowStart_ > energyWindow_)
    {
        // A new window starts from the previous step's energy
        if (windowStart_ < 0)
        {
            windowEnergy_ = 0.5*rho_*gSum(magSqr(goodU_.primitiveField())*V);
        }
        else
        {
            windowEnergy_ = lastEnergy_;
        }
        windowWork_ = 0;
        windowWorkMagnitude_ = 0;
        windowStart_ = index - 1;
    }
    windowWork_ += sourceWork + couplingWork;
    windowWorkMagnitude_ += mag(sourceWork) + mag(couplingWork);
    lastEnergy_ = energy;

    const scalar excess = energy - windowEnergy_ - windowWork_;
    const scalar scale = windowEnergy_ + windowWorkMagnitude_;
    if (scale > 0 && excess > energyTolerance_*scale)
    {
        // The cell whose kinetic energy is largest, for where
        label fastest = -1;
        scalar largest = -1;
        forAll(u, celli)
        {
            if (magSqr(u[celli]) > largest)
            {
                largest = magSqr(u[celli]);
                fastest = celli;
            }
        }
        OStringStream where;
        if (fastest >= 0)
        {
            where
                << "|U| " << Foam::sqrt(largest) << " m/s in cell " << fastest
                << " at " << mesh_.C()[fastest] << " m"
                << (Pstream::parRun() ? " on processor " : "")
                << (Pstream::parRun() ? name(Pstream::myProcNo()) : word());
        }
        const scalar globalLargest = returnReduce(largest, maxOp<scalar>());
        const string at = firstOnAnyProcessor
        (
            largest == globalLargest ? where.str() : string()
        );
        fail
        (
            "the fluid's kinetic energy grew without a source: "
          + name(energy) + " J against " + name(windowEnergy_)
          + " J at time step " + name(windowStart_) + " plus the work of the"
          + " sources and the particles since, " + name(windowWork_)
          + " J; the excess is " + name(excess/scale) + " of the energy that"
          + " flowed, above fluidEnergyTolerance " + name(energyTolerance_)
          + " (system/controlDict); fastest " + at + ". The PISO loop does"
          + " not hold this step: raise nCorrectors, or lower deltaT"
          + " (maxCo)"
        );
    }
}


void Foam::failureDetectors::checkBeforeStep
(
    const bool adjustTimeStep,
    const scalar maxCo
)
{
    const scalar dt = runTime_.deltaTValue();

    // Fixed-step Courant number, by cell (CourantNo.H's definition)
    if (!adjustTimeStep)
    {
        const scalarField sumPhi
        (
            fvc::surfaceSum(mag(phi_))().primitiveField()
        );
        label worst = -1;
        scalar localMax = -1;
        forAll(sumPhi, celli)
        {
            const scalar co = 0.5*sumPhi[celli]/mesh_.V()[celli]*dt;
            if (co > localMax)
            {
                localMax = co;
                worst = celli;
            }
        }
        const scalar CoMax = returnReduce(localMax, maxOp<scalar>());
        if (CoMax > maxCo)
        {
            OStringStream where;
            if (worst >= 0 && localMax == CoMax)
            {
                where
                    << "cell " << worst << " at " << mesh_.C()[worst]
                    << " m, |U| " << mag(U_[worst]) << " m/s"
                    << (Pstream::parRun() ? " on processor " : "")
                    << (Pstream::parRun() ? name(Pstream::myProcNo()) : word());
            }
            const string at = firstOnAnyProcessor(where.str());
            fail
            (
                "the Courant number " + name(CoMax) + " is above maxCo "
              + name(maxCo) + " (system/controlDict) for the fixed step "
              + name(dt) + " s (adjustTimeStep no), in " + at
              + ": lower deltaT, or set adjustTimeStep yes"
            );
        }
    }

    // The fluid step against the particle relaxation time, for an explicit
    // drag (the implicit one has no such bound: lightParticleSweep.py)
    const scalar explicitCoeff = demCloudDictionary::nonNegative
    (
        runTime_.controlDict(), "explicitDragStepCoeff",
        "explicit-drag step bound in particle relaxation times, 0 off [-]",
        explicitDragStepCoeff
    );
    const fines::dem::Particles& P = cloud_.system().particles();
    const scalar mu = rho_*nu_;
    for (label i = 0; i < cloud_.size(); ++i)
    {
        const scalar ratio = densityRatio(P, i, rho_);
        const scalar tau =
            P.mass[i]/fines::colloid::stokesDragCoefficient(mu, P.radius[i]);

        // An explicit drag (coupling.implicitDrag false) is the forward-Euler
        // update of a relaxation of time m/C, stable below dt = 2 m/C, C the
        // hindered drag (K 6 pi mu a, K = 2.81 in the sweep's array) with the
        // fluid's inertia on top, and for a particle lighter than the fluid
        // the added mass's explicit feedback as well. Measured
        // (lightParticleSweep.py --explicitDrag): rho_p/rho_f 2 stable at dt
        // = 0.3 tau_p, diverging at 0.4; 0.5 stable at 0.05, diverging at
        // 0.07; 0.2 stable at 0.01, diverging at 0.03: the limit is
        // 0.25 min(1, rho_p/rho_f)^2 tau_p
        const scalar explicitLimit =
            explicitCoeff*sqr(min(scalar(1), ratio))*tau;
        if
        (
            !P.fixed[i] && !coupling_.implicitDrag() && explicitCoeff > 0
         && dt > explicitLimit
        )
        {
            fail
            (
                "the fluid step " + name(dt) + " s is " + name(dt/tau)
              + " times the relaxation time tau_p = m_p/(6 pi mu a) = "
              + name(tau) + " s of particle " + name(label(P.id[i]))
              + " at " + text(demCloudDictionary::toFoam(P.position[i]))
              + " m, above explicitDragStepCoeff min(1, rho_p/rho_f)^2 tau_p = "
              + name(explicitLimit) + " s (rho_p/rho_f = " + name(ratio)
              + "): the explicit drag (coupling { implicitDrag false; }) is"
              + " unstable there; lower deltaT/maxDeltaT or set implicitDrag"
              + " true"
            );
        }
    }
}


void Foam::failureDetectors::checkFluid(const char* stage)
{
    auto finiteVector = [](const vector& v)
    {
        return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
    };
    OStringStream where;
    bool bad = false;
    forAll(U_, celli)
    {
        if (!finiteVector(U_[celli]) || !std::isfinite(p_[celli]))
        {
            where
                << "U = " << U_[celli] << " m/s, p = " << p_[celli]
                << " m^2/s^2 in cell " << celli << " at " << mesh_.C()[celli]
                << " m" << (Pstream::parRun() ? " on processor " : "")
                << (Pstream::parRun() ? name(Pstream::myProcNo()) : word());
            bad = true;
            break;
        }
    }
    if (returnReduce(bad, orOp<bool>()))
    {
        fail
        (
            string("the fluid state is not finite after ") + stage + ": "
          + firstOnAnyProcessor(where.str())
        );
    }
}


void Foam::failureDetectors::evolveCloud(const scalar dt)
{
    try
    {
        cloud_.evolve(dt);
    }
    catch (const fines::dem::SimulationError& e)
    {
        // The DEM is replicated: every processor fails the same way
        fail(string("the DEM step failed: ") + e.what());
    }
}


void Foam::failureDetectors::keep()
{
    goodU_ == U_;
    goodP_ == p_;
    goodPhi_ == phi_;
    goodSystem_ = cloud_.system();
    goodCoupling_ = coupling_.state();
    goodTime_ = runTime_.value();
    goodIndex_ = runTime_.timeIndex();
}


void Foam::failureDetectors::written()
{
    writtenIndex_ = runTime_.timeIndex();
}


void Foam::failureDetectors::fail(const string& what)
{
    const scalar failedTime = runTime_.value();
    const label failedIndex = runTime_.timeIndex();

    OStringStream saved;
    if (goodIndex_ == writtenIndex_)
    {
        saved
            << "the last good state, t = " << goodTime_ << " s (time step "
            << goodIndex_ << "), is the last time on disk";
    }
    else
    {
        // Back to the last good state, written as an ordinary write time
        runTime_.setTime(goodTime_, goodIndex_);
        U_ == goodU_;
        p_ == goodP_;
        phi_ == goodPhi_;
        cloud_.system() = goodSystem_;
        coupling_.setState(goodCoupling_);
        coupling_.update();
        runTime_.writeNow();
        cloud_.write();
        coupling_.writeState();
        saved
            << "the last good state, t = " << goodTime_ << " s (time step "
            << goodIndex_ << "), was written to " << runTime_.timePath();
    }

    FatalErrorInFunction
        << "resolvedDemFoam failed at t = " << failedTime << " s (time step "
        << failedIndex << "): " << what.c_str() << nl
        << "    " << saved.str().c_str()
        << "; restart from it with startFrom latestTime" << exit(FatalError);
}
