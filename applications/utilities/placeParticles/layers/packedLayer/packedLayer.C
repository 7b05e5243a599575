#include "packedLayer.H"
#include "Switch.H"

#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::particleLayers::packedLayer::packedLayer
(
    const word& name,
    const dictionary& dict,
    const placementBox& box
)
:
    particleLayer
    (
        name,
        dict,
        box,
        {"type", "radius", "layers", "axis", "fixed", "gap",
         "firstLayerCentre", "seed"}
    ),
    radius_(dict, box.longestSide()),
    nLayers_(dict.get<label>("layers")),
    fixed_(false),
    gap_(0),
    firstCentreGiven_(dict.found("firstLayerCentre")),
    firstCentre_(0),
    seed_(0)
{
    if (nLayers_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "layers: expected a number of layers >= 1, got " << nLayers_
            << exit(FatalIOError);
    }
    const label axis = readAxis();
    fixed_ = dict.get<Switch>("fixed");
    gap_ = dict.getOrDefault<scalar>("gap", 0);
    if (!(gap_ >= 0 && gap_ <= box.longestSide()))
    {
        FatalIOErrorInFunction(dict)
            << "gap: expected a surface gap from 0 to " << box.longestSide()
            << " m (the mesh's longest side), got " << gap_
            << exit(FatalIOError);
    }
    lattice_ = tiling(axis);
    if (firstCentreGiven_)
    {
        firstCentre_ = dict.get<scalar>("firstLayerCentre");
        if (!std::isfinite(firstCentre_))
        {
            FatalIOErrorInFunction(dict)
                << "firstLayerCentre: expected a height [m], got "
                << firstCentre_ << exit(FatalIOError);
        }
    }
    seed_ = readSeed(radius_.random());
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::label Foam::particleLayers::packedLayer::readAxis() const
{
    const word a = dict_.get<word>("axis");
    if (a == "x") return 0;
    if (a == "y") return 1;
    if (a == "z") return 2;
    FatalIOErrorInFunction(dict_)
        << "axis: expected x, y or z (the wall-normal axis the layers stack "
        << "along), got " << a << exit(FatalIOError);
    return -1;
}


Foam::siteLattice
Foam::particleLayers::packedLayer::tiling(label axis) const
{
    if (box_.periodic[axis])
    {
        FatalIOErrorInFunction(dict_)
            << "axis: the layers stack along the wall-normal axis, but "
            << dict_.get<word>("axis") << " is periodic in the mesh"
            << exit(FatalIOError);
    }
    siteLattice lat;
    lat.valid = true;
    lat.axis = axis;
    lat.b = (axis + 1) % 3;
    lat.c = (axis + 2) % 3;
    for (const label a : {lat.b, lat.c})
    {
        if (!box_.periodic[a])
        {
            FatalIOErrorInFunction(dict_)
                << "axis: the in-plane axis " << "xyz"[a] << " of a "
                << dict_.get<word>("type") << " layer must be periodic (cyclic "
                << "patches) for the layer to tile it" << exit(FatalIOError);
        }
    }
    lat.distance = 2*radius_.max() + gap_;
    lat.nb = sitesAlong(lat.b, lat.distance);
    lat.nc = sitesAlong(lat.c, lat.distance);
    lat.sb = box_.length[lat.b]/lat.nb;
    lat.sc = box_.length[lat.c]/lat.nc;
    if (scalar(lat.nb)*lat.nc*nLayers_ > maxParticles())
    {
        FatalIOErrorInFunction(dict_)
            << "radius, gap, layers: " << lat.nb << " x " << lat.nc
            << " sites in " << nLayers_ << " layers, more than the "
            << maxParticles() << " particles placeParticles places"
            << exit(FatalIOError);
    }
    return lat;
}


Foam::label Foam::particleLayers::packedLayer::sitesAlong
(
    label axis,
    scalar distance
) const
{
    // A length that is a whole multiple of the distance (to round-off) tiles;
    // counted as a scalar, as a label it could overflow
    const scalar length = box_.length[axis];
    const scalar n = std::floor(length/distance*(1 + 1e-9));
    if (n < 1)
    {
        FatalIOErrorInFunction(dict_)
            << "radius, gap: a site distance of " << distance
            << " m does not fit in the period along " << "xyz"[axis]
            << " (" << length << " m)" << exit(FatalIOError);
    }
    if (n > maxParticles())
    {
        FatalIOErrorInFunction(dict_)
            << "radius, gap: a site distance of " << distance
            << " m gives " << n << " sites along " << "xyz"[axis]
            << ", more than the " << maxParticles()
            << " particles placeParticles places" << exit(FatalIOError);
    }
    return label(n);
}


void Foam::particleLayers::packedLayer::firstLayer
(
    const siteLattice& lattice,
    scalar& height,
    label& parity
) const
{
    height = 0;
    parity = 0;
    const siteLattice& lat = lattice_;
    if (firstCentreGiven_)
    {
        height = firstCentre_;
    }
    else if (lattice.valid)
    {
        if
        (
            lattice.axis != lat.axis || lattice.nb != lat.nb
         || lattice.nc != lat.nc
         || mag(lattice.distance - lat.distance) > 1e-9*lat.distance
        )
        {
            FatalIOErrorInFunction(dict_)
                << "firstLayerCentre: missing, and this layer's lattice "
                << "(axis, radius, gap) differs from the layers below, so it "
                << "cannot rest on them; give firstLayerCentre"
                << exit(FatalIOError);
        }
        height = lattice.height + rise();
        parity = lattice.parity + parityStep();
    }
    else
    {
        height = box_.bounds.min()[lat.axis] + radius_.max() + gap_;
    }
}


void Foam::particleLayers::packedLayer::place
(
    DynamicList<placedParticle>& particles,
    siteLattice& lattice
) const
{
    scalar height = 0;
    label parity = 0;
    firstLayer(lattice, height, parity);

    std::mt19937_64 rng(seed_);
    siteLattice lat = lattice_;
    for (label layer = 0; layer < nLayers_; ++layer)
    {
        const label par = parity + parityStep()*layer;
        const scalar h = height + layer*rise();
        for (const vector& site : lat.layerSites(box_.bounds, h, par))
        {
            particles.append({radius_.draw(rng), site, fixed_, name_});
        }
        lat.height = h;
        lat.parity = par;
    }
    lattice = lat;
}

// ************************************************************************* //
