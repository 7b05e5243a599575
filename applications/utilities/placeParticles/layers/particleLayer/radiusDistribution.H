/*---------------------------------------------------------------------------*\
Class
    Foam::radiusDistribution

Description
    The radius of a layer's particles: one value, or uniform in [rMin, rMax]
    drawn from the layer's seed with mt19937_64 (fully specified by the
    standard, unlike std::uniform_real_distribution), so a seed gives the
    same particles everywhere.

        radius      2e-6;                       // [m]
        radius      uniform (1.5e-6 2e-6);      // [m]

SourceFiles
    radiusDistribution.C

\*---------------------------------------------------------------------------*/

#ifndef radiusDistribution_H
#define radiusDistribution_H

#include "dictionary.H"

#include <random>

namespace Foam
{

//- Uniform [0, 1) from the top 53 bits of the generator
scalar uniform01(std::mt19937_64& rng);

class radiusDistribution
{
    scalar min_;
    scalar max_;

public:

    //- Read the entry 'radius' of a layer: a positive finite radius, or
    //  uniform (rMin rMax) with 0 < rMin <= rMax, neither above maxRadius
    radiusDistribution(const dictionary& dict, scalar maxRadius);

    //- Drawn from the seed (uniform) rather than one value
    bool random() const
    {
        return max_ > min_;
    }

    //- The largest radius [m]
    scalar max() const
    {
        return max_;
    }

    //- The next radius: the one value, or one draw from rng
    scalar draw(std::mt19937_64& rng) const;
};

} // End namespace Foam

#endif
