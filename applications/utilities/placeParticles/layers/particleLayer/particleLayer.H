/*---------------------------------------------------------------------------*\
Class
    Foam::particleLayer

Description
    Run-time selectable layer of placeParticles: one sub-dictionary of
    'layers' in system/placeParticlesDict, its kind chosen by the entry
    'type'. A layer reads and checks its own keywords when it is built, and
    appends its particles when it is placed, in the order of the layers (a
    packed layer leaves its site lattice for the layers above it).

    Adding a kind is a class derived from this one, in its own folder under
    layers/, with TypeName, addToRunTimeSelectionTable and a line in
    Make/files.

SourceFiles
    particleLayer.C

\*---------------------------------------------------------------------------*/

#ifndef particleLayer_H
#define particleLayer_H

#include "placement.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class particleLayer
{
    //- FatalIOError unless every keyword of the layer is one of keys
    void allowOnly(const wordList& keys) const;

protected:

    //- The layer's name (its keyword in 'layers')
    const word name_;

    //- The layer's sub-dictionary
    const dictionary& dict_;

    //- The box the particles fill
    const placementBox& box_;

    //- The entry 'seed': required when required is true, else 0 by default
    label readSeed(bool required) const;

public:

    //- Runtime type information
    TypeName("particleLayer");

    declareRunTimeSelectionTable
    (
        autoPtr,
        particleLayer,
        dictionary,
        (
            const word& name,
            const dictionary& dict,
            const placementBox& box
        ),
        (name, dict, box)
    );

    //- The most particles placeParticles places: the overlap check is
    //  pairwise, N^2/2 distances (9870 particles: 4 s, 10^5: 5 minutes, on
    //  a shared 2-core machine)
    static label maxParticles()
    {
        return 10000;
    }

    //- A layer whose keywords are all among keywords (else FatalIOError)
    particleLayer
    (
        const word& name,
        const dictionary& dict,
        const placementBox& box,
        const wordList& keywords
    );

    virtual ~particleLayer() = default;

    //- The layer of the kind named by the entry 'type' of dict; the error
    //  for an unknown kind lists the valid ones
    static autoPtr<particleLayer> New
    (
        const word& name,
        const dictionary& dict,
        const placementBox& box
    );

    //- Append the layer's particles; lattice: the site lattice of the last
    //  packed layers, which a packed layer replaces by its own
    virtual void place
    (
        DynamicList<placedParticle>& particles,
        siteLattice& lattice
    ) const = 0;
};

} // End namespace Foam

#endif
