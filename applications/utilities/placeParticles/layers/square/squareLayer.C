#include "squareLayer.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace particleLayers
{
    defineTypeNameAndDebug(square, 0);
    addToRunTimeSelectionTable(particleLayer, square, dictionary);
}
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::particleLayers::square::square
(
    const word& name,
    const dictionary& dict,
    const placementBox& box
)
:
    packedLayer(name, dict, box)
{}

// ************************************************************************* //
