/*---------------------------------------------------------------------------*\
Application
    placeParticles

Description
    Places the particles of a resolved CFD-DEM case: reads
    system/placeParticlesDict and writes constant/demParticles, the parallel
    lists radius, position, fixed and id that constant/demCloudProperties
    includes (particles { #include "demParticles" }).

    The dictionary holds an ordered list of named layers (sub-dictionaries of
    "layers"), each of one type:

        fcc       packed layers on a square site lattice, each layer resting
                  in the hollows of the one below (face-centred cubic)
        square    packed layers straight above each other (simple cubic)
        sparse    a random subset (count or fraction) of the hollow sites
                  above the last packed layer: the sites the next FCC layer
                  would take
        explicit  particles at given positions

    The in-plane site lattice tiles the periodic (cyclic) box of the mesh: as
    many sites as fit at a centre distance of 2 rMax + gap, spread evenly
    over the period. The layers stack along the wall-normal "axis". Radii are
    one value or "uniform (rMin rMax)", drawn from the layer's seed with
    mt19937_64, so a seed gives the same particles everywhere.

    Checks, each a FatalIOError naming the keyword: no two spheres overlap
    (periodic images included), every sphere fits between the walls, centres
    lie inside the mesh bounds.

    Each kind is a class in layers/, run-time selected by 'type', its
    keywords in its header: layers/packedLayer/packedLayer.H (fcc, square),
    layers/sparse/sparseLayer.H, layers/explicit/explicitLayer.H; examples/
    holds the paper's configurations. At most particleLayer::maxParticles()
    (10000) particles in all.

Usage
    placeParticles [-case dir] [-dict file]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "polyMesh.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "sigFpe.H"
#include "inputErrors.H"

#include "particleLayer.H"

#include <cmath>
#include <limits>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- The particles of every layer of layersDict, in order
DynamicList<placedParticle> placeLayers
(
    const dictionary& layersDict,
    const placementBox& box
)
{
    if (layersDict.empty())
    {
        FatalIOErrorInFunction(layersDict)
            << "layers: no layers given" << exit(FatalIOError);
    }
    DynamicList<placedParticle> particles;
    siteLattice lattice;
    for (const entry& layerEntry : layersDict)
    {
        if (!layerEntry.isDict())
        {
            FatalIOErrorInFunction(layersDict)
                << "layers: entry " << layerEntry.keyword()
                << " is not a dictionary { type fcc|square|sparse|explicit; ... }"
                << exit(FatalIOError);
        }
        const word name = layerEntry.keyword();
        const label start = particles.size();
        const autoPtr<particleLayer> layer =
            particleLayer::New(name, layerEntry.dict(), box);
        layer->place(particles, lattice);
        if (particles.size() > particleLayer::maxParticles())
        {
            FatalIOErrorInFunction(layersDict)
                << "layers: " << particles.size() << " particles up to layer "
                << name << ", more than the " << particleLayer::maxParticles()
                << " placeParticles places" << exit(FatalIOError);
        }
        Info<< "    layer " << name << " (" << layer->type() << "): "
            << particles.size() - start << " particles" << nl;
    }
    return particles;
}


//- FatalIOError unless every centre lies inside the mesh bounds and every
//  sphere between the walls (written to hold for NaN too)
void checkInside
(
    const UList<placedParticle>& particles,
    const placementBox& box,
    const dictionary& layersDict
)
{
    forAll(particles, i)
    {
        const placedParticle& p = particles[i];
        for (label a = 0; a < 3; ++a)
        {
            const scalar x = p.position[a];
            const scalar lo = box.bounds.min()[a], hi = box.bounds.max()[a];
            const scalar tol = 1e-9*p.radius;
            const bool inside = box.periodic[a]
                ? (x >= lo && x < hi)
                : (x - p.radius >= lo - tol && x + p.radius <= hi + tol);
            if (!inside)
            {
                FatalIOErrorInFunction(layersDict.subDict(p.layer))
                    << "layers/" << p.layer << ": particle " << i + 1 << " at "
                    << p.position << " (radius " << p.radius << " m) "
                    << (box.periodic[a] ? "has its centre outside" : "does not fit between the walls of")
                    << " the mesh along " << "xyz"[a] << " (" << lo << " to " << hi
                    << " m); check firstLayerCentre, layers, positions"
                    << exit(FatalIOError);
            }
        }
    }
}


//- FatalIOError when two spheres overlap, periodic images included
void checkOverlaps
(
    const UList<placedParticle>& particles,
    const placementBox& box,
    const dictionary& layersDict
)
{
    forAll(particles, i)
    {
        for (label j = i + 1; j < particles.size(); ++j)
        {
            const placedParticle &p = particles[i], &q = particles[j];
            vector d = q.position - p.position;
            for (label a = 0; a < 3; ++a)
            {
                if (box.periodic[a])
                {
                    d[a] -= box.length[a]*std::round(d[a]/box.length[a]);
                }
            }
            const scalar overlap = p.radius + q.radius - mag(d);
            if (overlap > 1e-9*(p.radius + q.radius))
            {
                FatalIOErrorInFunction(layersDict.subDict(q.layer))
                    << "layers/" << q.layer << ": particle " << j + 1 << " at "
                    << q.position << " overlaps particle " << i + 1 << " (layer "
                    << p.layer << ", at " << p.position << ") by " << overlap
                    << " m (periodic images included); check radius, gap, "
                    << "firstLayerCentre, positions" << exit(FatalIOError);
            }
        }
    }
}


//- constant/demParticles at full precision: the DEM starts from exactly
//  these numbers
void writeParticles(const UList<placedParticle>& particles, const Time& runTime)
{
    scalarList radius(particles.size());
    vectorField position(particles.size());
    labelList fixed(particles.size()), id(particles.size());
    label nFixed = 0;
    forAll(particles, i)
    {
        radius[i] = particles[i].radius;
        position[i] = particles[i].position;
        fixed[i] = particles[i].fixed;
        id[i] = i + 1;
        nFixed += fixed[i];
    }

    IOdictionary out
    (
        IOobject
        (
            "demParticles",
            runTime.constant(),
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    const fileName outFile = runTime.path()/runTime.constant()/"demParticles";
    OFstream os(outFile);
    os.precision(std::numeric_limits<scalar>::max_digits10);
    out.writeHeader(os);
    os.writeEntry("radius", radius);
    os.writeEntry("position", position);
    os.writeEntry("fixed", fixed);
    os.writeEntry("id", id);
    IOobject::writeEndDivider(os);
    if (!os.good())
    {
        FatalErrorInFunction
            << "cannot write " << outFile << exit(FatalError);
    }

    Info<< nl << "Wrote " << particles.size() << " particles (" << nFixed
        << " fixed) to " << outFile << nl << nl << "End" << nl << endl;
}

} // namespace

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Place the particles of a CFD-DEM case from system/placeParticlesDict;"
        " writes constant/demParticles"
    );
    argList::noParallel();
    #include "addDictOption.H"
    #include "setRootCase.H"

    // OpenFOAM's floating-point trap would end the reading of a number that
    // overflows (1e999) with a bare SIGFPE; untrapped, the reader refuses it
    // and the layers check every value before they compute with it
    sigFpe::unset();
    inputErrors::throwWhileReading();
    try
    {
        #include "createTime.H"
        #include "createPolyMesh.H"

        const word dictName("placeParticlesDict");
        #include "setSystemRunTimeDictionaryIO.H"
        const IOdictionary placeDict(dictIO);

        const placementBox box(mesh);
        Info<< "Mesh bounds " << box.bounds << ", periodic (x y z) "
            << box.periodic << nl;

        const dictionary& layersDict = placeDict.subDict("layers");
        const DynamicList<placedParticle> particles = placeLayers(layersDict, box);
        checkInside(particles, box, layersDict);
        checkOverlaps(particles, box, layersDict);
        writeParticles(particles, runTime);

        return 0;
    }
    catch (Foam::error& err)
    {
        inputErrors::exitWith(err);
    }
}

// ************************************************************************* //
