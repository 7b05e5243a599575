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

    The keywords of a layer (examples/ holds the paper's configurations):

        fcc, square
            radius            2e-6; or uniform (rMin rMax);  [m]
            seed              1;    required with uniform radii
            layers            2;    number of layers
            axis              z;    wall-normal axis the layers stack along
            fixed             yes;  all its layers fixed (the bounding layer)
            gap               0;    optional: surface gap between neighbours
                                    and to the wall [m], default 0
            firstLayerCentre  2e-6; optional [m]: the first layer's centre
                                    along axis; default: on the packed layer
                                    before this one (same lattice) if there
                                    is one, else rMax + gap above the wall
        sparse
            radius, seed      as above; seed required (choice of sites)
            count 8; or fraction 0.25;   of the hollow sites filled
            fixed             no;   optional, default no
        explicit
            radius, seed      as above
            positions         ((x y z) ...);  [m]
            fixed             no;

Usage
    placeParticles [-case dir] [-dict file]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "polyMesh.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "cyclicPolyPatch.H"
#include "wallPolyPatch.H"
#include "Pair.H"
#include "Switch.H"

#include <cmath>
#include <limits>
#include <numeric>
#include <random>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

struct Particle
{
    scalar radius;
    vector position;
    bool fixed;
    //- Name of the layer that placed it, for messages
    word layer;
};

//- Radius of a layer: one value, or uniform in [min, max] from the seed
struct RadiusSpec
{
    scalar min = 0;
    scalar max = 0;
    bool random() const { return max > min; }
};

//- The site lattice of the last packed layers, for the layers above
struct Lattice
{
    bool valid = false;
    label axis = -1;
    //- In-plane axes and their site counts and spacings [m]
    label b = -1, c = -1;
    label nb = 0, nc = 0;
    scalar sb = 0, sc = 0;
    //- Smallest centre distance 2 rMax + gap [m]
    scalar distance = 0;
    //- Centre height of the last layer along axis [m] and its in-plane
    //  offset parity (odd layers sit half a spacing over)
    scalar height = 0;
    label parity = 0;
};

//- Uniform [0, 1) from the top 53 bits: mt19937_64 is fully specified by
//  the standard, std::uniform_real_distribution is not
scalar uniform01(std::mt19937_64& rng)
{
    return scalar(rng() >> 11)*(1.0/9007199254740992.0);
}

RadiusSpec readRadius(const dictionary& dict)
{
    ITstream& is = dict.lookup("radius");
    RadiusSpec r;
    token t(is);
    if (t.isNumber())
    {
        r.min = r.max = t.number();
    }
    else if (t.isWord() && t.wordToken() == "uniform")
    {
        const Pair<scalar> bounds(is);
        r.min = bounds.first();
        r.max = bounds.second();
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "radius: expected a radius [m] or uniform (rMin rMax), got "
            << t.info() << exit(FatalIOError);
    }
    dict.checkITstream(is, "radius");
    if (!(r.min > 0) || !(r.max >= r.min))
    {
        FatalIOErrorInFunction(dict)
            << "radius: expected 0 < rMin <= rMax [m], got " << r.min << " "
            << r.max << exit(FatalIOError);
    }
    return r;
}

label readAxis(const dictionary& dict)
{
    const word a = dict.get<word>("axis");
    if (a == "x") return 0;
    if (a == "y") return 1;
    if (a == "z") return 2;
    FatalIOErrorInFunction(dict)
        << "axis: expected x, y or z (the wall-normal axis the layers stack "
        << "along), got " << a << exit(FatalIOError);
    return -1;
}

void allowOnly(const dictionary& dict, const wordList& keys)
{
    for (const entry& e : dict)
    {
        if (!keys.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "unknown keyword " << e.keyword() << " in a layer of type "
                << dict.get<word>("type") << "; valid keywords: " << keys
                << exit(FatalIOError);
        }
    }
}

//- Positive number of sites of spacing >= distance that tile a period
label sitesAlong(const dictionary& dict, scalar length, scalar distance, char axisName)
{
    // A length that is a whole multiple of the distance (to round-off) tiles
    const label n = label(std::floor(length/distance*(1 + 1e-9)));
    if (n < 1)
    {
        FatalIOErrorInFunction(dict)
            << "radius, gap: a site distance of " << distance
            << " m does not fit in the period along " << axisName
            << " (" << length << " m)" << exit(FatalIOError);
    }
    return n;
}

//- Height between a layer and one resting in its hollows; 0 when the
//  in-plane spacing is too wide for the layer to rest on the one below
scalar hollowHeight(const Lattice& lat)
{
    const scalar h2 = sqr(lat.distance) - 0.25*(sqr(lat.sb) + sqr(lat.sc));
    return h2 > 0 ? std::sqrt(h2) : 0;
}

//- Sites of one layer of the lattice at the given height and parity
List<vector> layerSites(const Lattice& lat, const boundBox& bounds, scalar height, label parity)
{
    List<vector> sites(lat.nb*lat.nc);
    label k = 0;
    // Even layers at lo + (i + 1/2) s, odd ones half a spacing over, at
    // lo + i s: both inside [lo, hi) of the period
    const scalar shift = (parity % 2) ? 0.0 : 0.5;
    for (label i = 0; i < lat.nb; ++i)
    {
        for (label j = 0; j < lat.nc; ++j)
        {
            vector p;
            p[lat.axis] = height;
            p[lat.b] = bounds.min()[lat.b] + (i + shift)*lat.sb;
            p[lat.c] = bounds.min()[lat.c] + (j + shift)*lat.sc;
            sites[k++] = p;
        }
    }
    return sites;
}

scalar drawRadius(const RadiusSpec& r, std::mt19937_64& rng)
{
    return r.random() ? r.min + (r.max - r.min)*uniform01(rng) : r.max;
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
    #include "createTime.H"
    #include "createPolyMesh.H"

    const word dictName("placeParticlesDict");
    #include "setSystemRunTimeDictionaryIO.H"
    const IOdictionary placeDict(dictIO);

    // Box and boundaries from the mesh: cyclic patches make an axis
    // periodic, anything else bounds it (walls)
    const boundBox& bounds = mesh.bounds();
    const vector length = bounds.span();
    boolList periodic(3, false);
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (isA<cyclicPolyPatch>(pp) && pp.size())
        {
            const vector n = cmptMag(mesh.faceAreas()[pp.start()]);
            periodic[findMax(n)] = true;
        }
    }
    Info<< "Mesh bounds " << bounds << ", periodic (x y z) " << periodic << nl;

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    DynamicList<Particle> particles;
    Lattice lattice;
    const dictionary& layersDict = placeDict.subDict("layers");
    if (layersDict.empty())
    {
        FatalIOErrorInFunction(layersDict)
            << "layers: no layers given" << exit(FatalIOError);
    }

    for (const entry& layerEntry : layersDict)
    {
        if (!layerEntry.isDict())
        {
            FatalIOErrorInFunction(layersDict)
                << "layers: entry " << layerEntry.keyword()
                << " is not a dictionary { type fcc|square|sparse|explicit; ... }"
                << exit(FatalIOError);
        }
        const dictionary& dict = layerEntry.dict();
        const word name = layerEntry.keyword();
        const word type = dict.get<word>("type");
        const label start = particles.size();

        if (type == "fcc" || type == "square")
        {
            allowOnly
            (
                dict,
                {"type", "radius", "layers", "axis", "fixed", "gap",
                 "firstLayerCentre", "seed"}
            );
            const RadiusSpec radius = readRadius(dict);
            const label nLayers = dict.get<label>("layers");
            if (nLayers < 1)
            {
                FatalIOErrorInFunction(dict)
                    << "layers: expected a number of layers >= 1, got " << nLayers
                    << exit(FatalIOError);
            }
            const label axis = readAxis(dict);
            const bool fixed = dict.get<Switch>("fixed");
            const scalar gap = dict.getOrDefault<scalar>("gap", 0);
            if (gap < 0)
            {
                FatalIOErrorInFunction(dict)
                    << "gap: expected a surface gap >= 0 [m], got " << gap
                    << exit(FatalIOError);
            }
            if (periodic[axis])
            {
                FatalIOErrorInFunction(dict)
                    << "axis: the layers stack along the wall-normal axis, but "
                    << dict.get<word>("axis") << " is periodic in the mesh"
                    << exit(FatalIOError);
            }

            Lattice lat;
            lat.valid = true;
            lat.axis = axis;
            lat.b = (axis + 1) % 3;
            lat.c = (axis + 2) % 3;
            for (const label a : {lat.b, lat.c})
            {
                if (!periodic[a])
                {
                    FatalIOErrorInFunction(dict)
                        << "axis: the in-plane axis " << "xyz"[a] << " of a "
                        << type << " layer must be periodic (cyclic patches) for "
                        << "the layer to tile it" << exit(FatalIOError);
                }
            }
            lat.distance = 2*radius.max + gap;
            lat.nb = sitesAlong(dict, length[lat.b], lat.distance, "xyz"[lat.b]);
            lat.nc = sitesAlong(dict, length[lat.c], lat.distance, "xyz"[lat.c]);
            lat.sb = length[lat.b]/lat.nb;
            lat.sc = length[lat.c]/lat.nc;
            const scalar hFcc = hollowHeight(lat);
            if (type == "fcc" && nLayers > 1 && !(hFcc > 0))
            {
                FatalIOErrorInFunction(dict)
                    << "layers: the site spacing (" << lat.sb << ", " << lat.sc
                    << ") m is too wide for a layer to rest in the hollows of the one"
                    << " below; use one layer, type square, or a larger radius"
                    << exit(FatalIOError);
            }
            const scalar rise = type == "fcc" ? hFcc : lat.distance;

            // First layer: given, on the previous packed layers, or on the wall
            scalar height = 0;
            label parity = 0;
            if (dict.found("firstLayerCentre"))
            {
                height = dict.get<scalar>("firstLayerCentre");
            }
            else if (lattice.valid)
            {
                if
                (
                    lattice.axis != axis || lattice.nb != lat.nb || lattice.nc != lat.nc
                 || mag(lattice.distance - lat.distance) > 1e-9*lat.distance
                )
                {
                    FatalIOErrorInFunction(dict)
                        << "firstLayerCentre: missing, and this layer's lattice "
                        << "(axis, radius, gap) differs from the layers below, so it "
                        << "cannot rest on them; give firstLayerCentre" << exit(FatalIOError);
                }
                height = lattice.height + rise;
                parity = lattice.parity + (type == "fcc" ? 1 : 0);
            }
            else
            {
                height = bounds.min()[axis] + radius.max + gap;
            }

            std::mt19937_64 rng(dict.getOrDefault<label>("seed", 0));
            if (radius.random() && !dict.found("seed"))
            {
                FatalIOErrorInFunction(dict)
                    << "seed: random radii (uniform) need a seed" << exit(FatalIOError);
            }
            for (label layer = 0; layer < nLayers; ++layer)
            {
                const label par = parity + (type == "fcc" ? layer : 0);
                const scalar h = height + layer*rise;
                for (const vector& site : layerSites(lat, bounds, h, par))
                {
                    particles.append({drawRadius(radius, rng), site, fixed, name});
                }
                lat.height = h;
                lat.parity = par;
            }
            lattice = lat;
        }
        else if (type == "sparse")
        {
            allowOnly
            (
                dict, {"type", "radius", "count", "fraction", "fixed", "seed"}
            );
            if (!lattice.valid)
            {
                FatalIOErrorInFunction(dict)
                    << "type: a sparse layer sits on packed (fcc or square) layers;"
                    << " none comes before it" << exit(FatalIOError);
            }
            const scalar hFcc = hollowHeight(lattice);
            if (!(hFcc > 0))
            {
                FatalIOErrorInFunction(dict)
                    << "type: the site spacing of the layers below is too wide for a"
                    << " sparse layer to rest in their hollows" << exit(FatalIOError);
            }
            const RadiusSpec radius = readRadius(dict);
            const bool fixed = dict.getOrDefault<Switch>("fixed", false);
            const List<vector> sites =
                layerSites(lattice, bounds, lattice.height + hFcc, lattice.parity + 1);

            label count = 0;
            if (dict.found("count") == dict.found("fraction"))
            {
                FatalIOErrorInFunction(dict)
                    << "count, fraction: give one of the two (how many of the "
                    << sites.size() << " hollow sites to fill)" << exit(FatalIOError);
            }
            if (dict.found("count"))
            {
                count = dict.get<label>("count");
                if (count < 0 || count > sites.size())
                {
                    FatalIOErrorInFunction(dict)
                        << "count: expected 0 to " << sites.size() << " sites, got "
                        << count << exit(FatalIOError);
                }
            }
            else
            {
                const scalar f = dict.get<scalar>("fraction");
                if (!(f >= 0 && f <= 1))
                {
                    FatalIOErrorInFunction(dict)
                        << "fraction: expected a number in [0, 1], got " << f
                        << exit(FatalIOError);
                }
                count = label(std::round(f*sites.size()));
            }

            // Partial Fisher-Yates shuffle from the seed: which sites, in
            // which order
            std::mt19937_64 rng(dict.get<label>("seed"));
            labelList order(identity(sites.size()));
            for (label k = 0; k < count; ++k)
            {
                const label j = k + label(uniform01(rng)*(sites.size() - k));
                Swap(order[k], order[j]);
            }
            for (label k = 0; k < count; ++k)
            {
                particles.append({drawRadius(radius, rng), sites[order[k]], fixed, name});
            }
        }
        else if (type == "explicit")
        {
            allowOnly(dict, {"type", "radius", "positions", "fixed", "seed"});
            const RadiusSpec radius = readRadius(dict);
            const bool fixed = dict.get<Switch>("fixed");
            const List<vector> positions(dict.lookup("positions"));
            if (radius.random() && !dict.found("seed"))
            {
                FatalIOErrorInFunction(dict)
                    << "seed: random radii (uniform) need a seed" << exit(FatalIOError);
            }
            std::mt19937_64 rng(dict.getOrDefault<label>("seed", 0));
            for (const vector& p : positions)
            {
                particles.append({drawRadius(radius, rng), p, fixed, name});
            }
        }
        else
        {
            FatalIOErrorInFunction(dict)
                << "type: unknown layer type " << type
                << "; valid types: (fcc square sparse explicit)" << exit(FatalIOError);
        }
        Info<< "    layer " << name << " (" << type << "): "
            << particles.size() - start << " particles" << nl;
    }

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //
    // Checks: inside the mesh, between the walls, no overlaps

    auto layerDict = [&](const Particle& p) -> const dictionary&
    {
        return layersDict.subDict(p.layer);
    };
    forAll(particles, i)
    {
        const Particle& p = particles[i];
        for (label a = 0; a < 3; ++a)
        {
            const scalar x = p.position[a];
            const scalar lo = bounds.min()[a], hi = bounds.max()[a];
            const scalar tol = 1e-9*p.radius;
            const bool outside = periodic[a]
                ? (x < lo || x >= hi)
                : (x - p.radius < lo - tol || x + p.radius > hi + tol);
            if (outside)
            {
                FatalIOErrorInFunction(layerDict(p))
                    << "layers/" << p.layer << ": particle " << i + 1 << " at "
                    << p.position << " (radius " << p.radius << " m) "
                    << (periodic[a] ? "has its centre outside" : "does not fit between the walls of")
                    << " the mesh along " << "xyz"[a] << " (" << lo << " to " << hi
                    << " m); check firstLayerCentre, layers, positions"
                    << exit(FatalIOError);
            }
        }
    }
    forAll(particles, i)
    {
        for (label j = i + 1; j < particles.size(); ++j)
        {
            const Particle &p = particles[i], &q = particles[j];
            vector d = q.position - p.position;
            for (label a = 0; a < 3; ++a)
            {
                if (periodic[a]) d[a] -= length[a]*std::round(d[a]/length[a]);
            }
            const scalar overlap = p.radius + q.radius - mag(d);
            if (overlap > 1e-9*(p.radius + q.radius))
            {
                FatalIOErrorInFunction(layerDict(q))
                    << "layers/" << q.layer << ": particle " << j + 1 << " at "
                    << q.position << " overlaps particle " << i + 1 << " (layer "
                    << p.layer << ", at " << p.position << ") by " << overlap
                    << " m (periodic images included); check radius, gap, "
                    << "firstLayerCentre, positions" << exit(FatalIOError);
            }
        }
    }

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //
    // constant/demParticles at full precision: the DEM starts from exactly
    // these numbers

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

    return 0;
}

// ************************************************************************* //
