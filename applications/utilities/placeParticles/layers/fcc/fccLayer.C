#include "fccLayer.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace particleLayers
{
    defineTypeNameAndDebug(fcc, 0);
    addToRunTimeSelectionTable(particleLayer, fcc, dictionary);
}
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::particleLayers::fcc::fcc
(
    const word& name,
    const dictionary& dict,
    const placementBox& box
)
:
    packedLayer(name, dict, box)
{
    if (nLayers_ > 1 && !(lattice_.hollowHeight() > 0))
    {
        FatalIOErrorInFunction(dict)
            << "layers: the site spacing (" << lattice_.sb << ", "
            << lattice_.sc << ") m is too wide for a layer to rest in the "
            << "hollows of the one below; use one layer, type square, or a "
            << "larger radius" << exit(FatalIOError);
    }
}


Foam::scalar Foam::particleLayers::fcc::rise() const
{
    return lattice_.hollowHeight();
}

// ************************************************************************* //
