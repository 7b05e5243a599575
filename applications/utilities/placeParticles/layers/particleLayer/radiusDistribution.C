#include "radiusDistribution.H"
#include "Pair.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::scalar Foam::uniform01(std::mt19937_64& rng)
{
    return scalar(rng() >> 11)*(1.0/9007199254740992.0);
}


Foam::radiusDistribution::radiusDistribution
(
    const dictionary& dict,
    scalar maxRadius
)
:
    min_(0),
    max_(0)
{
    ITstream& is = dict.lookup("radius");
    token t(is);
    if (t.isNumber())
    {
        min_ = max_ = t.number();
    }
    else if (t.isWord() && t.wordToken() == "uniform")
    {
        const Pair<scalar> bounds(is);
        min_ = bounds.first();
        max_ = bounds.second();
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "radius: expected a radius [m] or uniform (rMin rMax), got "
            << t.info() << exit(FatalIOError);
    }
    dict.checkITstream(is, "radius");
    // Written to hold for NaN too
    if (!(min_ > 0) || !(max_ >= min_) || !(max_ <= maxRadius))
    {
        FatalIOErrorInFunction(dict)
            << "radius: expected 0 < rMin <= rMax <= " << maxRadius
            << " m (the mesh's longest side), got " << min_ << " " << max_
            << exit(FatalIOError);
    }
}


Foam::scalar Foam::radiusDistribution::draw(std::mt19937_64& rng) const
{
    return random() ? min_ + (max_ - min_)*uniform01(rng) : max_;
}

// ************************************************************************* //
