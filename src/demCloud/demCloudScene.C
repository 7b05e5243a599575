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
#include "volFields.H"
#include "dimensionedScalar.H"
#include "vectorList.H"

#include <algorithm>
#include <cmath>
#include <vector>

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

//- The fluid's kinematic viscosity [m^2/s] and density [kg/m^3], from
//  constant/transportProperties
struct fluidProperties
{
    Foam::scalar nu;
    Foam::scalar rho;
};

fluidProperties readFluid(const Foam::fvMesh& mesh)
{
    using namespace Foam;
    const IOdictionary transport(readConstantDict(mesh, "transportProperties"));
    const fluidProperties fluid
    {
        dimensionedScalar("nu", dimViscosity, transport).value(),
        dimensionedScalar("rho", dimDensity, transport).value()
    };
    if
    (
        !(fluid.nu > 0) || !(fluid.rho > 0)
     || !std::isfinite(fluid.nu) || !std::isfinite(fluid.rho)
    )
    {
        FatalIOErrorInFunction(transport)
            << "entries 'nu' [m^2/s] and 'rho' [kg/m^3] in "
            << transport.name() << " must be positive finite numbers, got nu "
            << fluid.nu << ", rho " << fluid.rho << exit(FatalIOError);
    }
    return fluid;
}


//- The entries of demCloudProperties: the fixed ones and the coefficients
//  <model>Coeffs of every model of the three submodel families
Foam::wordList cloudEntries()
{
    using namespace Foam;
    wordList keys
    {
        "solution", "material", "contactModel", "colloidModel",
        "lubricationModel", "gravity", "damping", "particles", "coupling"
    };
    keys.append(contactModel::coeffsNames());
    keys.append(colloidModel::coeffsNames());
    keys.append(lubricationModel::coeffsNames());
    return keys;
}


//- The particles of the dictionary 'particles': parallel lists, one entry
//  per particle (radius and position required); the density defaults to
//  defaultDensity (material.density), the others to zero or false
std::vector<fines::dem::ParticleSpec> readParticles
(
    const Foam::dictionary& particles,
    const Foam::scalar defaultDensity
)
{
    using namespace Foam;
    demCloudDictionary::allowOnly
    (
        particles,
        {"radius", "position", "fixed", "id", "velocity", "angularVelocity",
         "density", "appliedForce", "appliedTorque", "lockTranslation",
         "lockRotation"}
    );
    const scalarList radius(particles.get<scalarList>("radius"));
    const label n = radius.size();
    // An empty cloud (radius ();) is allowed: flow without particles.
    // An optional list must have one entry per particle
    auto sized = [&](const word& key, const auto& list)
    {
        if (list.size() != n)
        {
            FatalIOErrorInFunction(particles)
                << "entry '" << key << "' in " << particles.name()
                << " has " << list.size() << " entries, expected one per"
                << " particle (" << n << ", as 'radius')" << exit(FatalIOError);
        }
        return list;
    };
    auto vectors = [&](const word& key)
    {
        return sized
        (
            key, particles.getOrDefault<vectorList>(key, vectorList(n, Zero))
        );
    };
    auto flags = [&](const word& key)
    {
        return sized
        (
            key, particles.getOrDefault<List<bool>>(key, List<bool>(n, false))
        );
    };
    const vectorList position(sized("position", particles.get<vectorList>("position")));
    const List<bool> fixed(flags("fixed"));
    const List<bool> lockTranslation(flags("lockTranslation"));
    const List<bool> lockRotation(flags("lockRotation"));
    labelList id(n);
    forAll(id, i)
    {
        id[i] = i + 1;
    }
    particles.readIfPresent("id", id);
    sized("id", id);
    const vectorList velocity(vectors("velocity"));
    const vectorList angularVelocity(vectors("angularVelocity"));
    const vectorList appliedForce(vectors("appliedForce"));
    const vectorList appliedTorque(vectors("appliedTorque"));
    const scalarList density
    (
        sized
        (
            "density",
            particles.getOrDefault<scalarList>
            (
                "density", scalarList(n, defaultDensity)
            )
        )
    );

    std::vector<fines::dem::ParticleSpec> specs;
    specs.reserve(n);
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
        spec.position = demCloudDictionary::toEigen(position[i]);
        spec.velocity = demCloudDictionary::toEigen(velocity[i]);
        spec.angularVelocity = demCloudDictionary::toEigen(angularVelocity[i]);
        spec.appliedForce = demCloudDictionary::toEigen(appliedForce[i]);
        spec.appliedTorque = demCloudDictionary::toEigen(appliedTorque[i]);
        spec.fixed = fixed[i];
        spec.lockTranslation = lockTranslation[i];
        spec.lockRotation = lockRotation[i];
        specs.push_back(spec);
    }
    return specs;
}


//- The force laws: the run-time selected submodels set theirs; gravity
//  (buoyant in the fluid of density rho) and damping, optional
fines::dem::ForceLaws readForceLaws
(
    const Foam::dictionary& cloud,
    const Foam::demCloudModelInputs& inputs,
    const Foam::scalar rho
)
{
    using namespace Foam;
    using namespace demCloudDictionary;
    fines::dem::ForceLaws laws;
    contactModel::New(cloud, inputs)->configure(laws);
    colloidModel::New(cloud, inputs)->configure(laws);
    lubricationModel::New(cloud, inputs)->configure(laws);

    if (const dictionary* g = cloud.findDict("gravity"))
    {
        allowOnly(*g, {"acceleration"});
        fines::dem::GravityLaw gravity;
        gravity.acceleration = toEigen(g->get<vector>("acceleration"));
        gravity.fluidDensity = rho;
        laws.gravity = gravity;
    }
    if (const dictionary* d = cloud.findDict("damping"))
    {
        allowOnly(*d, {"translational", "rotational"});
        laws.translationalDamping =
            nonNegative(*d, "translational", "c_t of eq (11) [kg/s]", 0);
        laws.rotationalDamping =
            nonNegative(*d, "rotational", "c_r of eq (12) [N m s]", 0);
    }
    return laws;
}


//- The solution controls (dictionary 'solution', optional) and the run:
//  the end time is the case's, the DEM step is left to the fluid
void readSolution
(
    const Foam::dictionary& cloud,
    const Foam::fvMesh& mesh,
    const Foam::scalar smallestRadius,
    fines::dem::Scene& scene
)
{
    using namespace Foam;
    using namespace demCloudDictionary;
    const dictionary& solution = cloud.subOrEmptyDict("solution");
    allowOnly(solution, {"lambda", "lockRotation", "neighbourSkin"});
    scene.lockRotation = solution.getOrDefault<bool>("lockRotation", false);
    scene.neighbourSkin = positive
    (
        solution, "neighbourSkin", "Verlet skin [m]",
        fines::dem::defaults::neighbourSkin(smallestRadius)
    );
    scene.run.lambda = positive
    (
        solution, "lambda", "lambda of eq (14) [-]",
        fines::dem::defaults::lambda
    );
    scene.run.timeStep = 0;
    scene.run.endTime = mesh.time().endTime().value();
    scene.run.outputInterval = scene.run.endTime/100;
}


//- The patch's face areas summed per axis, in magnitude (this processor's)
Foam::vector faceAreaMagnitudes(const Foam::polyPatch& pp)
{
    Foam::vector areas(Foam::Zero);
    for (const Foam::vector& s : pp.faceAreas())
    {
        areas += Foam::cmptMag(s);
    }
    return areas;
}


//- The axis of the largest component
Foam::direction dominantAxis(const Foam::vector& areas)
{
    return
        areas.x() >= areas.y()
      ? (areas.x() >= areas.z() ? 0 : 2)
      : (areas.y() >= areas.z() ? 1 : 2);
}

//- The wall (2 axis + side) of a wall patch's face: its axis from its area
//  vector, its side from its centre against the middle of the box
int wallOfFace(const Foam::vector& Sf, const Foam::point& Cf, const fines::dem::Box& box)
{
    const Foam::direction a = dominantAxis(Foam::cmptMag(Sf));
    return 2*a + (Cf[a] > 0.5*(box.lo[a] + box.hi[a]) ? 1 : 0);
}

} // End anonymous namespace


void Foam::demCloudWallVelocities(const fvMesh& mesh, fines::dem::Box& box)
{
    IOobject io
    (
        "U", mesh.time().timeName(), mesh,
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (!io.typeHeaderOk<volVectorField>(true))
    {
        return;
    }
    const volVectorField U(io, mesh);

    // Each wall's largest velocity components over its faces and all
    // processors: the wall's velocity, exactly the patch value when uniform.
    // A patch that does not fix the velocity (slip) leaves its wall at rest.
    FixedList<vector, 6> velocity(vector::uniform(-GREAT));
    const auto forEachWallFace = [&U, &box](const auto& visit)
    {
        forAll(U.boundaryField(), patchi)
        {
            const fvPatchVectorField& Up = U.boundaryField()[patchi];
            if (!isA<wallPolyPatch>(Up.patch().patch()) || !Up.fixesValue()) continue;
            forAll(Up, facei)
            {
                const fvPatch& p = Up.patch();
                visit(Up, facei, wallOfFace(p.Sf()[facei], p.Cf()[facei], box));
            }
        }
    };
    forEachWallFace
    (
        [&velocity](const fvPatchVectorField& Up, label facei, int w)
        {
            velocity[w] = max(velocity[w], Up[facei]);
        }
    );
    for (vector& v : velocity)
    {
        reduce(v, maxOp<vector>());
    }

    // The DEM moves a wall as one plane, in its own plane
    forEachWallFace
    (
        [&velocity, &U](const fvPatchVectorField& Up, label facei, int w)
        {
            const vector& u = Up[facei];
            const direction a = w/2;
            const char* problem =
                mag(u[a]) > 1e-9*mag(u)
              ? " moves across itself (its velocity has a component normal to the wall)"
              : mag(u - velocity[w]) > 1e-9*mag(velocity[w])
              ? " does not move as one plane (its faces' velocities differ)"
              : nullptr;
            if (problem)
            {
                FatalErrorInFunction
                    << U.objectPath() << ": boundaryField." << Up.patch().name()
                    << ".value " << u << ": the " << (w % 2 ? "upper " : "lower ")
                    << "xyz"[a] << " wall" << problem << "; a DEM wall moves in its own"
                    << " plane with one velocity" << exit(FatalError);
            }
        }
    );
    for (int w = 0; w < 6; ++w)
    {
        // No face of this wall fixes the velocity: at rest
        if (velocity[w].x() == -GREAT) velocity[w] = Zero;
        velocity[w][w/2] = 0;
        box.wallVelocity[w] = demCloudDictionary::toEigen(velocity[w]);
        if (mag(velocity[w]) > 0)
        {
            Info<< "demCloud: the " << (w % 2 ? "upper " : "lower ") << "xyz"[w/2]
                << " wall moves at " << velocity[w] << " m/s (" << U.name()
                << " boundary field)" << endl;
        }
    }
}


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
            splitCyclic[dominantAxis(faceAreaMagnitudes(pp))] = 1;
            continue;
        }
        if (isA<processorPolyPatch>(pp))
        {
            continue;
        }
        // The patch's axis from its face normals, over all processors
        vector areas(faceAreaMagnitudes(pp));
        reduce(areas, sumOp<vector>());
        const scalar total = areas.x() + areas.y() + areas.z();
        if (total <= 0)
        {
            continue;
        }
        const direction axis = dominantAxis(areas);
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


Foam::scalar Foam::smallestCellEdge(const fvMesh& mesh)
{
    scalar smallest = GREAT;
    forAll(mesh.cells(), celli)
    {
        const boundBox bb(mesh.points(), mesh.cellPoints()[celli], false);
        smallest = min(smallest, cmptMin(bb.span()));
    }
    return returnReduce(smallest, minOp<scalar>());
}


fines::dem::Scene Foam::demCloudScene(const fvMesh& mesh)
{
    using namespace demCloudDictionary;

    fines::dem::Scene scene;
    scene.box = demCloudBox(mesh);
    demCloudWallVelocities(mesh, scene.box);
    const fluidProperties fluid(readFluid(mesh));

    const IOdictionary cloud(readConstantDict(mesh, "demCloudProperties"));
    scene.file = cloud.objectPath();
    allowOnly(cloud, cloudEntries());

    // Material: the default density of the particles
    const dictionary& material = cloud.subDict("material");
    allowOnly(material, {"density"});
    const scalar defaultDensity =
        positive(material, "density", "particle density [kg/m^3]", 0);

    const dictionary& particles = cloud.subDict("particles");
    scene.particles = readParticles(particles, defaultDensity);
    scalar smallest =
        scene.particles.empty() ? 0 : scene.particles.front().radius;
    for (const fines::dem::ParticleSpec& p : scene.particles)
    {
        smallest = min(smallest, p.radius);
    }

    demCloudModelInputs inputs;
    inputs.smallestRadius = smallest;
    inputs.viscosity = fluid.rho*fluid.nu;
    inputs.cellSize = smallestCellEdge(mesh);
    scene.laws = readForceLaws(cloud, inputs, fluid.rho);
    readSolution(cloud, mesh, smallest, scene);

    // Particles inside the box and not overlapping: buildSystem's checks
    try
    {
        if (!scene.particles.empty()) (void)fines::dem::buildSystem(scene);
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(particles)
            << e.what() << exit(FatalIOError);
    }

    return scene;
}


Foam::scalar Foam::demCloudInertiaScale(const fvMesh& mesh)
{
    const IOdictionary transport(readConstantDict(mesh, "transportProperties"));
    const scalar k = transport.getOrDefault<scalar>("inertiaScale", 1);
    if (!(k >= 1) || !std::isfinite(k))
    {
        FatalIOErrorInFunction(transport)
            << "entry 'inertiaScale' in " << transport.name() << " must be a "
            << "finite number >= 1 (every density times it, nu divided by "
            << "it), got " << k << exit(FatalIOError);
    }
    return k;
}


fines::dem::Scene Foam::demCloudScaledScene(const fvMesh& mesh)
{
    fines::dem::Scene scene(demCloudScene(mesh));
    fines::dem::scaleInertia(scene, demCloudInertiaScale(mesh));
    return scene;
}
