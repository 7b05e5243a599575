#include "particleLayer.H"
#include "error.H"

namespace Foam
{
    defineTypeNameAndDebug(particleLayer, 0);
    defineRunTimeSelectionTable(particleLayer, dictionary);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::particleLayer::particleLayer
(
    const word& name,
    const dictionary& dict,
    const placementBox& box,
    const wordList& keywords
)
:
    name_(name),
    dict_(dict),
    box_(box)
{
    allowOnly(keywords);
}


Foam::autoPtr<Foam::particleLayer> Foam::particleLayer::New
(
    const word& name,
    const dictionary& dict,
    const placementBox& box
)
{
    const word type(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);

    if (!cstrIter.found())
    {
        std::string valid;
        for (const word& kind : dictionaryConstructorTablePtr_->sortedToc())
        {
            if (!valid.empty())
            {
                valid += ' ';
            }
            valid += kind;
        }
        FatalIOErrorInFunction(dict)
            << "type: unknown layer type " << type << "; valid types: ("
            << valid.c_str() << ")" << exit(FatalIOError);
    }

    return autoPtr<particleLayer>(cstrIter()(name, dict, box));
}


void Foam::particleLayer::allowOnly(const wordList& keys) const
{
    for (const entry& e : dict_)
    {
        if (!keys.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict_)
                << "unknown keyword " << e.keyword() << " in a layer of type "
                << dict_.get<word>("type") << "; valid keywords: " << keys
                << exit(FatalIOError);
        }
    }
}


Foam::label Foam::particleLayer::readSeed(bool required) const
{
    if (required && !dict_.found("seed"))
    {
        FatalIOErrorInFunction(dict_)
            << "seed: random radii (uniform) need a seed" << exit(FatalIOError);
    }
    return dict_.getOrDefault<label>("seed", 0);
}

// ************************************************************************* //
