#include "demCloudScene.H"
#include "demCloudDictionary.H"
#include "contactModel.H"

#include "dem/sceneDefaults.h"
#include "colloidModel.H"
#include "lubricationModel.H"

#include "IOdictionary.H"
#include "cyclicPolyPatch.H"
#include "processorPolyPatch.H"
#include "processorCyclicPolyPatch.H"
#include "wallPolyPatch.H"
#include "dimensionedScalar.H"
#include "vectorList.H"

#include <algorithm>

namespace
{

Foam::IOdictionary readConstantDict(const Foam::fvMesh& mesh, const char* name)
{
    return Foam::IOdictionary
    (
        Foam::IOobject
        (
            name,
            mesh.time().constant(),
            mesh,
            Foam::IOobject::MUST_READ,
            Foam::IOobject::NO_WRITE,
            false
        )
    );
}

} // End anonymous namespace


fines::dem::Box Foam::demCloudBox(const fvMesh& mesh)
{
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    const boundBox& bounds = mesh.bounds();

    fines::dem::Box box;
    box.lo = demCloudDictionary::toEigen(bounds.min());
    box.hi = demCloudDictionary::toEigen(bounds.max());

    // Per axis: the patch that declared it and its kind
    FixedList<word, 3> declaredBy(word::null);
    FixedList<word, 3> kind(word::null);
    vector splitCyclic(Zero);

    for (const polyPatch& pp : patches)
    {
        // Processor boundaries are no box faces, but a cyclic pair split
        // between processors continues as processorCyclic patches (on some
        // processors only: marked here, reduced after the loop)
        if (isA<processorCyclicPolyPatch>(pp))
        {
            vector areas(Zero);
            for (const vector& s : pp.faceAreas())
            {
                areas += cmptMag(s);
            }
            const direction axis =
                areas.x() >= areas.y()
              ? (areas.x() >= areas.z() ? 0 : 2)
              : (areas.y() >= areas.z() ? 1 : 2);
            splitCyclic[axis] = 1;
            continue;
        }
        if (isA<processorPolyPatch>(pp))
        {
            continue;
        }
        // The patch's axis from its face normals, over all processors
        vector areas(Zero);
        for (const vector& s : pp.faceAreas())
        {
            areas += cmptMag(s);
        }
        reduce(areas, sumOp<vector>());
        const scalar total = areas.x() + areas.y() + areas.z();
        if (total <= 0)
        {
            continue;
        }
        const direction axis =
            areas.x() >= areas.y()
          ? (areas.x() >= areas.z() ? 0 : 2)
          : (areas.y() >= areas.z() ? 1 : 2);
        if (areas[axis] < (1 - 1e-6)*total)
        {
            FatalErrorInFunction
                << patches.objectPath() << ": patch " << pp.name()
                << " is not normal to x, y or z: the DEM box needs an"
                << " axis-aligned box mesh" << exit(FatalError);
        }

        word patchKind;
        if (isA<cyclicPolyPatch>(pp))
        {
            patchKind = "periodic";
        }
        else if (isA<wallPolyPatch>(pp))
        {
            patchKind = "wall";
        }
        else
        {
            FatalErrorInFunction
                << patches.objectPath() << ": patch " << pp.name()
                << " has type " << pp.type() << "; the DEM cloud needs"
                << " cyclic patch pairs (periodic axes) or wall patches"
                << " (walls) on the box faces" << exit(FatalError);
        }
        if (kind[axis].size() && kind[axis] != patchKind)
        {
            FatalErrorInFunction
                << patches.objectPath() << ": patches " << declaredBy[axis]
                << " (" << kind[axis] << ") and " << pp.name() << " ("
                << patchKind << ") are both normal to "
                << "xyz"[axis] << "; an axis is either periodic or walled"
                << exit(FatalError);
        }
        kind[axis] = patchKind;
        declaredBy[axis] = pp.name();
    }

    reduce(splitCyclic, maxOp<vector>());
    for (direction a = 0; a < 3; ++a)
    {
        if (splitCyclic[a] > 0 && kind[a].empty())
        {
            kind[a] = "periodic";
        }
        else if (splitCyclic[a] > 0 && kind[a] != "periodic")
        {
            FatalErrorInFunction
                << patches.objectPath() << ": patch " << declaredBy[a]
                << " (" << kind[a] << ") and a cyclic pair are both normal to "
                << "xyz"[a] << exit(FatalError);
        }
    }

    for (direction a = 0; a < 3; ++a)
    {
        if (kind[a].empty())
        {
            FatalErrorInFunction
                << patches.objectPath() << ": no cyclic or wall patch is"
                << " normal to " << "xyz"[a] << "; each axis of the box"
                << " needs a cyclic pair or walls" << exit(FatalError);
        }
        box.boundary[a] =
            kind[a] == "periodic"
          ? fines::dem::Boundary::periodic
          : fines::dem::Boundary::wall;
    }
    return box;
}


fines::dem::Scene Foam::demCloudScene(const fvMesh& mesh)
{
    using namespace demCloudDictionary;

    fines::dem::Scene scene;
    scene.box = demCloudBox(mesh);

    // Fluid properties: kinematic viscosity and density
    const IOdictionary transport(readConstantDict(mesh, "transportProperties"));
    const scalar nu =
        dimensionedScalar("nu", dimViscosity, transport).value();
    const scalar rho =
        dimensionedScalar("rho", dimDensity, transport).value();
    if (!(nu > 0) || !(rho > 0))
    {
        FatalIOErrorInFunction(transport)
            << "entries 'nu' [m^2/s] and 'rho' [kg/m^3] in "
            << transport.name() << " must be positive, got nu " << nu
            << ", rho " << rho << exit(FatalIOError);
    }

    const IOdictionary cloud(readConstantDict(mesh, "demCloudProperties"));
    scene.file = cloud.objectPath();
    allowOnly
    (
        cloud,
        {"solution", "material", "contactModel", "colloidModel",
         "lubricationModel", "dlvoCoeffs", "normalCoeffs", "gravity",
         "damping", "particles", "coupling"}
    );

    // Material: the default density of the particles
    const dictionary& material = cloud.subDict("material");
    allowOnly
    (
        material,
        {"density", "normalStiffness", "tangentialStiffness", "friction",
         "restitution"}
    );
    const scalar defaultDensity =
        positive(material, "density", "particle density [kg/m^3]", 0);

    // Particles: parallel lists, one entry per particle
    const dictionary& particles = cloud.subDict("particles");
    allowOnly
    (
        particles,
        {"radius", "position", "fixed", "id", "velocity", "angularVelocity",
         "density"}
    );
    const scalarList radius(particles.get<scalarList>("radius"));
    const vectorList position(particles.get<vectorList>("position"));
    const label n = radius.size();
    // An empty cloud (radius ();) is allowed: flow without particles
    // An optional list must have one entry per particle
    auto sized = [&](const word& key, label size)
    {
        if (size != n)
        {
            FatalIOErrorInFunction(particles)
                << "entry '" << key << "' in " << particles.name()
                << " has " << size << " entries, expected one per particle ("
                << n << ", as 'radius')" << exit(FatalIOError);
        }
    };
    sized("position", position.size());

    const List<bool> fixed
    (
        particles.getOrDefault<List<bool>>("fixed", List<bool>(n, false))
    );
    sized("fixed", fixed.size());
    labelList id(n);
    forAll(id, i)
    {
        id[i] = i + 1;
    }
    particles.readIfPresent("id", id);
    sized("id", id.size());
    const vectorList velocity
    (
        particles.getOrDefault<vectorList>("velocity", vectorList(n, Zero))
    );
    sized("velocity", velocity.size());
    const vectorList angularVelocity
    (
        particles.getOrDefault<vectorList>
        (
            "angularVelocity", vectorList(n, Zero)
        )
    );
    sized("angularVelocity", angularVelocity.size());
    const scalarList density
    (
        particles.getOrDefault<scalarList>
        (
            "density", scalarList(n, defaultDensity)
        )
    );
    sized("density", density.size());

    scene.particles.reserve(n);
    for (label i = 0; i < n; ++i)
    {
        if (!(radius[i] > 0) || !(density[i] > 0))
        {
            FatalIOErrorInFunction(particles)
                << "particle " << i << " (id " << id[i] << ") in "
                << particles.name() << ": radius " << radius[i]
                << " m and density " << density[i] << " kg/m^3 must be"
                << " positive (the density from 'density' here or"
                << " material.density)" << exit(FatalIOError);
        }
        fines::dem::ParticleSpec spec;
        spec.id = id[i];
        spec.radius = radius[i];
        spec.density = density[i];
        spec.position = toEigen(position[i]);
        spec.velocity = toEigen(velocity[i]);
        spec.angularVelocity = toEigen(angularVelocity[i]);
        spec.fixed = fixed[i];
        scene.particles.push_back(spec);
    }
    const scalar smallest = n ? min(radius) : 0;

    // Force laws: the run-time selected submodels set theirs
    demCloudModelInputs inputs;
    inputs.smallestRadius = smallest;
    inputs.viscosity = rho*nu;
    contactModel::New(cloud, inputs)->configure(scene.laws);
    colloidModel::New(cloud, inputs)->configure(scene.laws);
    lubricationModel::New(cloud, inputs)->configure(scene.laws);

    if (const dictionary* g = cloud.findDict("gravity"))
    {
        allowOnly(*g, {"acceleration"});
        fines::dem::GravityLaw gravity;
        gravity.acceleration = toEigen(g->get<vector>("acceleration"));
        gravity.fluidDensity = rho;
        scene.laws.gravity = gravity;
    }
    if (const dictionary* d = cloud.findDict("damping"))
    {
        allowOnly(*d, {"translational", "rotational"});
        scene.laws.translationalDamping =
            nonNegative(*d, "translational", "c_t of eq (11) [kg/s]", 0);
        scene.laws.rotationalDamping =
            nonNegative(*d, "rotational", "c_r of eq (12) [N m s]", 0);
    }

    // Solution controls
    const dictionary& solution = cloud.subOrEmptyDict("solution");
    allowOnly(solution, {"lambda", "lockRotation", "neighbourSkin"});
    scene.lockRotation = solution.getOrDefault<bool>("lockRotation", false);
    scene.neighbourSkin = positive
    (
        solution, "neighbourSkin", "Verlet skin [m]",
        fines::dem::defaults::neighbourSkin(smallest)
    );
    scene.run.lambda =
        positive
        (
            solution, "lambda", "lambda of eq (14) [-]", fines::dem::defaults::lambda
        );
    scene.run.timeStep = 0;
    scene.run.endTime = mesh.time().endTime().value();
    scene.run.outputInterval = scene.run.endTime/100;

    // Particles inside the box and not overlapping: buildSystem's checks
    try
    {
        if (n) (void)fines::dem::buildSystem(scene);
    }
    catch (const fines::dem::SceneError& e)
    {
        FatalIOErrorInFunction(particles)
            << e.what() << exit(FatalIOError);
    }

    return scene;
}
