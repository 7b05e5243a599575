/*---------------------------------------------------------------------------*\
Description
    Checked reading of the cloud's dictionaries (constant/demCloudProperties,
    system/lbmDict, the solver's controlDict keys): every number is checked
    for being finite and in its valid range before any arithmetic on it, and
    a dictionary rejects keys it does not know (a misspelt optional key would
    otherwise fall back silently to its default). Errors are FatalIOErrors
    naming the file, the line, the keyword and what was expected. The checks
    and defaults mirror the JSON scene reader (src/dem/scene.cpp,
    src/dem/sceneFormat.md).

    dictionaryLookup is the OpenFOAM side of fines::dem::SectionLookup: the
    section readers written once in src/dem (the DLVO law) read a dictionary
    through it.

SourceFiles
    demCloudDictionary.C

\*---------------------------------------------------------------------------*/

#ifndef demCloudDictionary_H
#define demCloudDictionary_H

#include "dictionary.H"
#include "vector.H"
#include "wordList.H"

#include "dem/scene.h"

#include <Eigen/Core>

#include <initializer_list>

namespace Foam
{
namespace demCloudDictionary
{

//- Required finite number; what: its meaning and unit, for the message
scalar number(const dictionary& dict, const word& key, const char* what);

//- Optional finite number
scalar number
(
    const dictionary& dict, const word& key, const char* what, scalar deflt
);

//- Required finite number that must be > 0
scalar positive(const dictionary& dict, const word& key, const char* what);

//- Optional finite number that must be > 0
scalar positive
(
    const dictionary& dict, const word& key, const char* what, scalar deflt
);

//- Optional finite number that must be >= 0
scalar nonNegative
(
    const dictionary& dict, const word& key, const char* what, scalar deflt
);

//- Optional finite number that must be > lower
scalar above
(
    const dictionary& dict,
    const word& key,
    const char* what,
    scalar lower,
    scalar deflt
);

//- FatalIOError for each key of dict (FoamFile aside) not in the list
void allowOnly(const dictionary& dict, std::initializer_list<const char*> keys);
void allowOnly(const dictionary& dict, const wordList& keys);

//- A dictionary read through the scene's section interface: the messages
//  are FatalIOErrors naming the dictionary's file, line and entry
class dictionaryLookup
:
    public fines::dem::SectionLookup
{
    const dictionary& dict_;

public:

    explicit dictionaryLookup(const dictionary& dict) : dict_(dict) {}

    void allowOnly(std::initializer_list<const char*> keys) const override
    {
        demCloudDictionary::allowOnly(dict_, keys);
    }
    bool has(const std::string& key) const override
    {
        return dict_.found(key, keyType::LITERAL);
    }
    double number(const std::string& key, const std::string& what) const override
    {
        return demCloudDictionary::number(dict_, key, what.c_str());
    }
    double positive(const std::string& key, const std::string& what) const override
    {
        return demCloudDictionary::positive(dict_, key, what.c_str());
    }
    double nonNegative(const std::string& key, const std::string& what) const override
    {
        demCloudDictionary::number(dict_, key, what.c_str());
        return demCloudDictionary::nonNegative(dict_, key, what.c_str(), 0);
    }
    std::string oneOf(std::initializer_list<const char*> keys) const override;
    std::string word
    (
        const std::string& key, std::initializer_list<const char*> allowed
    ) const override;
    void fail(const std::string& key, const std::string& message) const override;
};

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
