#include "sparseLayer.H"
#include "addToRunTimeSelectionTable.H"
#include "Switch.H"

#include <cmath>

namespace Foam
{
namespace particleLayers
{
    defineTypeNameAndDebug(sparse, 0);
    addToRunTimeSelectionTable(particleLayer, sparse, dictionary);
}
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::particleLayers::sparse::sparse
(
    const word& name,
    const dictionary& dict,
    const placementBox& box
)
:
    particleLayer
    (
        name, dict, box, {"type", "radius", "count", "fraction", "fixed", "seed"}
    ),
    radius_(dict, box.longestSide()),
    fixed_(dict.getOrDefault<Switch>("fixed", false)),
    countGiven_(dict.found("count")),
    count_(0),
    fraction_(0),
    seed_(0)
{
    if (countGiven_ == dict.found("fraction"))
    {
        FatalIOErrorInFunction(dict)
            << "count, fraction: give one of the two (how many of the hollow "
            << "sites to fill)" << exit(FatalIOError);
    }
    if (countGiven_)
    {
        count_ = dict.get<label>("count");
    }
    else
    {
        fraction_ = dict.get<scalar>("fraction");
        if (!(fraction_ >= 0 && fraction_ <= 1))
        {
            FatalIOErrorInFunction(dict)
                << "fraction: expected a number in [0, 1], got " << fraction_
                << exit(FatalIOError);
        }
    }
    seed_ = dict.get<label>("seed");
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::label Foam::particleLayers::sparse::count(label nSites) const
{
    if (!countGiven_)
    {
        return label(std::round(fraction_*nSites));
    }
    if (count_ < 0 || count_ > nSites)
    {
        FatalIOErrorInFunction(dict_)
            << "count: expected 0 to " << nSites << " sites, got " << count_
            << exit(FatalIOError);
    }
    return count_;
}


void Foam::particleLayers::sparse::place
(
    DynamicList<placedParticle>& particles,
    siteLattice& lattice
) const
{
    if (!lattice.valid)
    {
        FatalIOErrorInFunction(dict_)
            << "type: a sparse layer sits on packed (fcc or square) layers;"
            << " none comes before it" << exit(FatalIOError);
    }
    const scalar hFcc = lattice.hollowHeight();
    if (!(hFcc > 0))
    {
        FatalIOErrorInFunction(dict_)
            << "type: the site spacing of the layers below is too wide for a"
            << " sparse layer to rest in their hollows" << exit(FatalIOError);
    }
    const List<vector> sites =
        lattice.layerSites(box_.bounds, lattice.height + hFcc, lattice.parity + 1);
    const label n = count(sites.size());

    // Partial Fisher-Yates shuffle from the seed: which sites, in which order
    std::mt19937_64 rng(seed_);
    labelList order(identity(sites.size()));
    for (label k = 0; k < n; ++k)
    {
        const label j = k + label(uniform01(rng)*(sites.size() - k));
        Swap(order[k], order[j]);
    }
    for (label k = 0; k < n; ++k)
    {
        particles.append({radius_.draw(rng), sites[order[k]], fixed_, name_});
    }
}

// ************************************************************************* //
