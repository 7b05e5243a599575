#include "demCloudDictionary.H"
#include "error.H"

#include <cmath>
#include <cstdlib>
#include <string>

namespace
{

using Foam::dictionary;
using Foam::scalar;
using Foam::word;

[[noreturn]] void refuse
(
    const dictionary& dict,
    const word& key,
    const char* what,
    const std::string& expected,
    scalar value
)
{
    FatalIOErrorInFunction(dict)
        << "entry '" << key << "' (" << what << ") in " << dict.name()
        << " must be " << expected.c_str() << ", got " << value
        << Foam::exit(Foam::FatalIOError);
    std::abort();  // FatalIOError exits; the compiler does not know it
}


//- The entry's value when present: a finite number (the parser caps a
//  literal at 1e300, so this also holds for a value set in code)
bool finiteEntry
(
    const dictionary& dict,
    const word& key,
    const char* what,
    scalar& value
)
{
    if (!dict.readIfPresent(key, value, Foam::keyType::LITERAL))
    {
        return false;
    }
    if (!std::isfinite(value))
    {
        refuse(dict, key, what, "a finite number", value);
    }
    return true;
}

//- The entry's value when present, else deflt; a value that fails the
//  test is refused, with what was expected
template<class Test>
scalar checkedOptional
(
    const dictionary& dict,
    const word& key,
    const char* what,
    const scalar deflt,
    const Test& valid,
    const std::string& expected
)
{
    scalar value = deflt;
    if (finiteEntry(dict, key, what, value) && !valid(value))
    {
        refuse(dict, key, what, expected, value);
    }
    return value;
}

} // End anonymous namespace


Foam::scalar Foam::demCloudDictionary::number
(
    const dictionary& dict,
    const word& key,
    const char* what
)
{
    scalar value = 0;
    if (!finiteEntry(dict, key, what, value))
    {
        FatalIOErrorInFunction(dict)
            << "missing entry '" << key << "' (" << what << ") in "
            << dict.name() << exit(FatalIOError);
    }
    return value;
}


Foam::scalar Foam::demCloudDictionary::number
(
    const dictionary& dict,
    const word& key,
    const char* what,
    scalar deflt
)
{
    scalar value = deflt;
    finiteEntry(dict, key, what, value);
    return value;
}


Foam::scalar Foam::demCloudDictionary::positive
(
    const dictionary& dict,
    const word& key,
    const char* what
)
{
    const scalar value = number(dict, key, what);
    if (!(value > 0))
    {
        refuse(dict, key, what, "positive", value);
    }
    return value;
}


Foam::scalar Foam::demCloudDictionary::positive
(
    const dictionary& dict, const word& key, const char* what, scalar deflt
)
{
    return checkedOptional
    (
        dict, key, what, deflt, [](scalar v) { return v > 0; }, "positive"
    );
}


Foam::scalar Foam::demCloudDictionary::nonNegative
(
    const dictionary& dict, const word& key, const char* what, scalar deflt
)
{
    return checkedOptional
    (
        dict, key, what, deflt, [](scalar v) { return v >= 0; }, "not negative"
    );
}


Foam::scalar Foam::demCloudDictionary::above
(
    const dictionary& dict,
    const word& key,
    const char* what,
    scalar lower,
    scalar deflt
)
{
    return checkedOptional
    (
        dict, key, what, deflt, [lower](scalar v) { return v > lower; },
        "above " + std::string(Foam::name(lower))
    );
}


void Foam::demCloudDictionary::allowOnly
(
    const dictionary& dict,
    const wordList& keys
)
{
    for (const word& key : dict.toc())
    {
        if (key != "FoamFile" && !keys.found(key))
        {
            std::string list;
            for (const word& allowed : keys)
            {
                list += (list.empty() ? "" : " ") + allowed;
            }
            FatalIOErrorInFunction(dict)
                << "unknown entry '" << key << "' in " << dict.name()
                << "; valid entries: (" << list.c_str() << ")"
                << exit(FatalIOError);
        }
    }
}


void Foam::demCloudDictionary::allowOnly
(
    const dictionary& dict,
    std::initializer_list<const char*> keys
)
{
    wordList list;
    for (const char* key : keys)
    {
        list.append(key);
    }
    allowOnly(dict, list);
}


// * * * * * * * * * * * * * * * dictionaryLookup  * * * * * * * * * * * * * //

std::string Foam::demCloudDictionary::dictionaryLookup::oneOf
(
    std::initializer_list<const char*> keys
) const
{
    std::string found, list;
    label count = 0;
    for (const char* key : keys)
    {
        list += std::string(list.empty() ? "'" : " and '") + key + "'";
        if (dict_.found(key, keyType::LITERAL))
        {
            found = key;
            ++count;
        }
    }
    if (count != 1)
    {
        FatalIOErrorInFunction(dict_)
            << "give exactly one of " << list.c_str() << " in " << dict_.name()
            << exit(FatalIOError);
    }
    return found;
}


std::string Foam::demCloudDictionary::dictionaryLookup::word
(
    const std::string& key,
    std::initializer_list<const char*> allowed
) const
{
    const Foam::word value(dict_.get<Foam::word>(key, keyType::LITERAL));
    wordList list;
    for (const char* name : allowed)
    {
        list.append(name);
    }
    if (!list.found(value))
    {
        std::string valid;
        for (const Foam::word& name : list)
        {
            valid += (valid.empty() ? "" : " ") + name;
        }
        FatalIOErrorInFunction(dict_)
            << "entry '" << key.c_str() << "' in " << dict_.name()
            << ": unknown '" << value << "'; valid: (" << valid.c_str() << ")"
            << exit(FatalIOError);
    }
    return value;
}


void Foam::demCloudDictionary::dictionaryLookup::fail
(
    const std::string& key,
    const std::string& message
) const
{
    FatalIOErrorInFunction(dict_)
        << "entry '" << key.c_str() << "' in " << dict_.name() << ": "
        << message.c_str() << exit(FatalIOError);
}
