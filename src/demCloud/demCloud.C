#include "demCloud.H"
#include "demCloudScene.H"
#include "demCloudDictionary.H"

#include "dem/subSteps.h"

#include "passiveParticleCloud.H"
#include "IOField.H"
#include "Time.H"
#include "OSspecific.H"

#include <cmath>
#include <stdexcept>
#include <fstream>

namespace Foam
{
    defineTypeNameAndDebug(demCloud, 0);
}


Foam::demCloud::demCloud(const fvMesh& mesh)
:
    mesh_(mesh),
    scene_(demCloudScaledScene(mesh)),
    system_
    (
        // The DEM engine's neighbour list needs particles: an empty cloud
        // gets a bare system and never steps
        scene_.particles.empty()
      ? fines::dem::DemSystem
        (
            scene_.box, scene_.laws, scene_.lockRotation, scene_.neighbourSkin
        )
      : fines::dem::buildSystem(scene_)
    ),
    series_(),
    lastSubSteps_(0),
    restarted_(mesh.time().timeIndex() > 0)
{
    // A run from a written time continues from its DEM state; a fresh run
    // (time index 0) starts from constant/demCloudProperties, whatever lies
    // in the start time's uniform/ (a stale state there is not read)
    if (restarted_)
    {
        const fileName path(statePath());
        std::ifstream in(path, std::ios::binary);
        if (!in)
        {
            FatalErrorInFunction
                << "the run starts from the written time "
                << mesh.time().timeName() << " (time step "
                << mesh.time().timeIndex() << ") but its DEM state " << path
                << " is missing: restart from a time written by"
                << " resolvedDemFoam, or start from the initial time"
                << exit(FatalError);
        }
        try
        {
            system_.readState(in, path);
        }
        catch (const std::runtime_error& e)
        {
            FatalErrorInFunction
                << "cannot continue from the DEM state: " << e.what()
                << exit(FatalError);
        }
        Info<< "demCloud: continuing from the DEM state " << path
            << " (t = " << system_.time() << " s, DEM step "
            << system_.stepCount() << ")" << endl;
    }
    else if (size())
    {
        // The first neighbour-list build checks the scene against the box
        // (a periodic length shorter than the interaction reach): a user's
        // input error, reported as such rather than as an uncaught exception
        try
        {
            system_.prepare();
        }
        catch (const std::runtime_error& e)
        {
            FatalErrorInFunction
                << "the DEM cannot start on this case (the mesh bounds and "
                << "constant/demCloudProperties): " << e.what()
                << exit(FatalError);
        }
    }

    if (Pstream::master())
    {
        const fileName path
        (
            mesh.time().globalPath()/"particles.csv"
        );
        try
        {
            series_.reset
            (
                restarted_
              ? new fines::dem::ParticleTimeSeriesWriter(path, system_.time())
              : new fines::dem::ParticleTimeSeriesWriter(path)
            );
        }
        catch (const std::runtime_error& e)
        {
            FatalErrorInFunction << e.what() << exit(FatalError);
        }
    }

    const scalar bound = system_.timeStepBound(scene_.run.lambda);
    Info<< "demCloud: " << size() << " particles, box "
        << demCloudDictionary::toFoam(scene_.box.lo) << " to "
        << demCloudDictionary::toFoam(scene_.box.hi) << nl
        << "    DEM sub-step bound: "
        << (
               std::isfinite(bound)
             ? system_.stepBoundText(scene_.run.lambda).c_str()
             : "none (no contact or lubrication law, or no free particle)"
           ) << nl
        << "    laws: contact " << (scene_.laws.contact ? "on" : "off")
        << ", DLVO " << (scene_.laws.dlvo ? "on" : "off")
        << ", lubrication " << (scene_.laws.lubrication ? "on" : "off")
        << ", gravity " << (scene_.laws.gravity ? "on" : "off") << nl
        << endl;
}


Foam::fileName Foam::demCloud::statePath() const
{
    return mesh_.time().timePath()/"uniform"/"demCloudState";
}


void Foam::demCloud::setHydrodynamicForces
(
    const vectorList& force,
    const vectorList& torque
)
{
    fines::dem::Particles& P = system_.particles();
    forAll(force, p)
    {
        P.externalForce[p] = demCloudDictionary::toEigen(force[p]);
        P.externalTorque[p] = demCloudDictionary::toEigen(torque[p]);
    }
}


void Foam::demCloud::evolve(const scalar dt)
{
    if (!size())
    {
        lastSubSteps_ = 0;
        return;
    }
    try
    {
        lastSubSteps_ =
            fines::dem::demSubSteps(dt, system_.timeStepBound(scene_.run.lambda));
    }
    catch (const std::range_error& e)
    {
        // A DEM step bound too small for this coupling step (a stiff law, a
        // tiny lubrication cut-off): a failure of the run, for the detectors
        throw fines::dem::SimulationError(e.what());
    }
    const scalar subDt = dt/lastSubSteps_;
    for (label i = 0; i < lastSubSteps_; ++i)
    {
        system_.step(subDt);
    }
}


void Foam::demCloud::write() const
{
    using demCloudDictionary::toFoam;
    const fines::dem::Particles& P = system_.particles();

    // The particles whose centres lie in this processor's cells
    passiveParticleCloud cloud(mesh_, "demCloud", IDLList<passiveParticle>());
    DynamicList<label> local;
    for (label p = 0; p < size(); ++p)
    {
        // Nudged off the box faces: the particle's tracking from its cell
        // centre fails for a centre exactly on a (cyclic) face
        point x(toFoam(system_.wrappedPosition(p)));
        for (direction a = 0; a < 3; ++a)
        {
            const scalar margin = 1e-9*(scene_.box.hi[a] - scene_.box.lo[a]);
            x[a] = min(max(x[a], scene_.box.lo[a] + margin), scene_.box.hi[a] - margin);
        }
        const label celli = mesh_.findCell(x);
        if (celli >= 0)
        {
            cloud.addParticle(new passiveParticle(mesh_, x, celli));
            local.append(p);
        }
    }

    auto writeVectors = [&](const word& name, auto value)
    {
        IOField<vector> field
        (
            cloud.fieldIOobject(name, IOobject::NO_READ), local.size()
        );
        forAll(local, i)
        {
            field[i] = value(local[i]);
        }
        field.write(local.size() > 0);
    };

    cloud.write();

    IOField<scalar> d(cloud.fieldIOobject("d", IOobject::NO_READ), local.size());
    forAll(local, i)
    {
        d[i] = 2*P.radius[local[i]];
    }
    d.write(local.size() > 0);

    writeVectors("U", [&](label p) { return toFoam(P.velocity[p]); });
    writeVectors
    (
        "omega", [&](label p) { return toFoam(P.angularVelocity[p]); }
    );
    writeVectors
    (
        "fHydro", [&](label p) { return toFoam(P.externalForce[p]); }
    );
    writeVectors("fDlvo", [&](label p) { return toFoam(P.dlvoForce[p]); });
    writeVectors
    (
        "fLub", [&](label p) { return toFoam(P.lubricationForce[p]); }
    );
    writeVectors
    (
        "fContact", [&](label p) { return toFoam(P.contactForce[p]); }
    );

    if (series_)
    {
        // The DEM's clock is the fluid's (both start at the case's start)
        series_->write(system_);
    }

    // The full state for a restart (uniform/: every processor's own copy,
    // reconstructPar takes processor0's); not at the initial time, which a
    // fresh run rebuilds from constant/demCloudProperties
    if (mesh_.time().timeIndex() > 0)
    {
        const fileName path(statePath());
        mkDir(path.path());
        std::ofstream out(path, std::ios::binary);
        system_.writeState(out);
        out.close();
        if (!out)
        {
            FatalErrorInFunction
                << "cannot write the DEM state " << path << exit(FatalError);
        }
    }
}
