/*---------------------------------------------------------------------------*\
Class
    Foam::particleLayers::fcc

Description
    Packed layers on a square site lattice, each layer resting in the
    hollows of the one below, half a spacing over (face-centred cubic). The
    keywords are packedLayer's; firstLayerCentre defaults to resting in the
    hollows of the packed layers before this one.

        bed
        {
            type        fcc;
            radius      1e-6;
            layers      2;
            axis        z;
            fixed       yes;
        }

SourceFiles
    fccLayer.C

\*---------------------------------------------------------------------------*/

#ifndef particleLayers_fcc_H
#define particleLayers_fcc_H

#include "packedLayer.H"

namespace Foam
{
namespace particleLayers
{

class fcc
:
    public packedLayer
{
protected:

    scalar rise() const override;

    label parityStep() const override
    {
        return 1;
    }

public:

    //- Runtime type information
    TypeName("fcc");

    fcc(const word& name, const dictionary& dict, const placementBox& box);
};

} // End namespace particleLayers
} // End namespace Foam

#endif
