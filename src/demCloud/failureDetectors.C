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
    writtenIndex_(runTime.timeIndex())
{}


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

    // The fluid step against the relaxation time of light particles: the
    // coupling breaks at steps small against tau_p (the implicit drag damps
    // the explicit inertia terms only at larger steps), measured by
    // tests/openfoam/resolvedDemFoam/lightParticleSweep.py (README.md)
    const scalar ratioLimit = runTime_.controlDict().getOrDefault<scalar>
    (
        "lightParticleDensityRatio", lightParticleDensityRatio
    );
    const scalar coeff = runTime_.controlDict().getOrDefault<scalar>
    (
        "lightParticleStepCoeff", lightParticleStepCoeff
    );
    const scalar explicitCoeff = runTime_.controlDict().getOrDefault<scalar>
    (
        "explicitDragStepCoeff", explicitDragStepCoeff
    );
    const fines::dem::Particles& P = cloud_.system().particles();
    const scalar mu = rho_*nu_;
    for (label i = 0; i < cloud_.size(); ++i)
    {
        const scalar ratio = P.mass[i]
           /(4.0/3.0*constant::mathematical::pi*pow3(P.radius[i]))/rho_;
        const scalar tau =
            P.mass[i]/fines::colloid::stokesDragCoefficient(mu, P.radius[i]);

        // An explicit drag (coupling.implicitDrag false) is the forward-Euler
        // update of a relaxation of time m/C, stable below dt = 2 m/C, C the
        // hindered drag (K 6 pi mu a, K = 2.81 in the sweep's array) with the
        // fluid's inertia on top. Measured (lightParticleSweep.py
        // --explicitDrag): rho_p/rho_f 2 and 10 stable at dt = 0.3 tau_p,
        // diverging at 0.4 and 0.5; 0.5 stable at 0.1, diverging at 0.3: the
        // limit is 0.3 min(1, rho_p/rho_f) tau_p
        const scalar explicitLimit = explicitCoeff*min(scalar(1), ratio)*tau;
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
              + " m, above explicitDragStepCoeff min(1, rho_p/rho_f) tau_p = "
              + name(explicitLimit) + " s (rho_p/rho_f = " + name(ratio)
              + "): the explicit drag (coupling { implicitDrag false; }) is"
              + " unstable there; lower deltaT/maxDeltaT or set implicitDrag"
              + " true"
            );
        }
        if
        (
            coeff <= 0 || P.fixed[i] || ratio >= ratioLimit
         || !coupling_.implicitDrag()
        )
        {
            continue;
        }
        const scalar smallest = coeff/ratio*tau;
        if (dt < smallest)
        {
            // Identical on all processors (the DEM is replicated)
            fail
            (
                "the fluid step " + name(dt) + " s is " + name(dt/tau)
              + " times the relaxation time tau_p = m_p/(6 pi mu a) = "
              + name(tau) + " s of particle " + name(label(P.id[i]))
              + " at " + text(demCloudDictionary::toFoam(P.position[i]))
              + " m, below " + name(coeff) + " rho_f/rho_p tau_p = "
              + name(smallest) + " s for a particle this light (rho_p/rho_f = "
              + name(ratio) + " < " + name(ratioLimit) + "): the explicit"
              + " coupling of a light particle is unstable at small steps"
              + " (src/demCloud/README.md); raise deltaT, or make the"
              + " particle heavier"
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
