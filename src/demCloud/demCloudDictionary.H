/*---------------------------------------------------------------------------*\
Description
    Checked reading of the cloud's dictionaries (constant/demCloudProperties):
    numbers that must be positive, and the rejection of keys a dictionary does
    not know (a misspelt optional key would otherwise fall back silently to
    its default). Errors are FatalIOErrors naming the file, the line and the
    keyword. The checks and defaults mirror the JSON scene reader
    (src/dem/scene.cpp, src/dem/sceneFormat.md).

SourceFiles
    demCloudDictionary.C

\*---------------------------------------------------------------------------*/

#ifndef demCloudDictionary_H
#define demCloudDictionary_H

#include "dictionary.H"
#include "vector.H"

#include <Eigen/Core>

#include <initializer_list>

namespace Foam
{
namespace demCloudDictionary
{

//- Required number; what: its meaning and unit, for the message
scalar number(const dictionary& dict, const word& key, const char* what);

//- Required number that must be > 0
scalar positive(const dictionary& dict, const word& key, const char* what);

//- Optional number that must be > 0
scalar positive
(
    const dictionary& dict, const word& key, const char* what, scalar deflt
);

//- Optional number that must be >= 0
scalar nonNegative
(
    const dictionary& dict, const word& key, const char* what, scalar deflt
);

//- FatalIOError for each key of dict (FoamFile aside) not in the list
void allowOnly(const dictionary& dict, std::initializer_list<const char*> keys);

//- Conversions between OpenFOAM and Eigen vectors
inline Eigen::Vector3d toEigen(const vector& v)
{
    return Eigen::Vector3d(v.x(), v.y(), v.z());
}

inline vector toFoam(const Eigen::Vector3d& v)
{
    return vector(v.x(), v.y(), v.z());
}

} // End namespace demCloudDictionary
} // End namespace Foam

#endif
