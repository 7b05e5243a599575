#include "explicitLayer.H"
#include "addToRunTimeSelectionTable.H"
#include "Switch.H"

#include <cmath>

namespace Foam
{
namespace particleLayers
{
    defineTypeNameAndDebug(explicitPositions, 0);
    addToRunTimeSelectionTable(particleLayer, explicitPositions, dictionary);
}
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::particleLayers::explicitPositions::explicitPositions
(
    const word& name,
    const dictionary& dict,
    const placementBox& box
)
:
    particleLayer
    (
        name, dict, box, {"type", "radius", "positions", "fixed", "seed"}
    ),
    radius_(dict, box.longestSide()),
    fixed_(dict.get<Switch>("fixed")),
    positions_(dict.lookup("positions")),
    seed_(readSeed(radius_.random()))
{
    forAll(positions_, i)
    {
        const vector& p = positions_[i];
        if (!(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())))
        {
            FatalIOErrorInFunction(dict)
                << "positions: position " << i + 1 << " " << p
                << " is not finite" << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

void Foam::particleLayers::explicitPositions::place
(
    DynamicList<placedParticle>& particles,
    siteLattice&
) const
{
    std::mt19937_64 rng(seed_);
    for (const vector& p : positions_)
    {
        particles.append({radius_.draw(rng), p, fixed_, name_});
    }
}

// ************************************************************************* //
