/*---------------------------------------------------------------------------*\
Class
    Foam::particleLayers::square

Description
    Packed layers straight above each other, a centre distance apart (simple
    cubic). The keywords are packedLayer's; firstLayerCentre defaults to
    straight above the packed layers before this one.

        bed
        {
            type        square;
            radius      1e-6;
            layers      2;
            axis        z;
            fixed       yes;
        }

SourceFiles
    squareLayer.C

\*---------------------------------------------------------------------------*/

#ifndef particleLayers_square_H
#define particleLayers_square_H

#include "packedLayer.H"

namespace Foam
{
namespace particleLayers
{

class square
:
    public packedLayer
{
protected:

    scalar rise() const override
    {
        return lattice_.distance;
    }

    label parityStep() const override
    {
        return 0;
    }

public:

    //- Runtime type information
    TypeName("square");

    square(const word& name, const dictionary& dict, const placementBox& box);
};

} // End namespace particleLayers
} // End namespace Foam

#endif
