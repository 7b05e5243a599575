#include "demCloudDictionary.H"
#include "error.H"

#include <string>

Foam::scalar Foam::demCloudDictionary::number
(
    const dictionary& dict,
    const word& key,
    const char* what
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "missing entry '" << key << "' (" << what << ") in "
            << dict.name() << exit(FatalIOError);
    }
    return dict.get<scalar>(key, keyType::LITERAL);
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
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' (" << what << ") in " << dict.name()
            << " must be positive, got " << value << exit(FatalIOError);
    }
    return value;
}


Foam::scalar Foam::demCloudDictionary::positive
(
    const dictionary& dict,
    const word& key,
    const char* what,
    scalar deflt
)
{
    return dict.found(key, keyType::LITERAL) ? positive(dict, key, what) : deflt;
}


Foam::scalar Foam::demCloudDictionary::nonNegative
(
    const dictionary& dict,
    const word& key,
    const char* what,
    scalar deflt
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    const scalar value = dict.get<scalar>(key, keyType::LITERAL);
    if (!(value >= 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' (" << what << ") in " << dict.name()
            << " must not be negative, got " << value << exit(FatalIOError);
    }
    return value;
}


void Foam::demCloudDictionary::allowOnly
(
    const dictionary& dict,
    std::initializer_list<const char*> keys
)
{
    for (const word& key : dict.toc())
    {
        bool known = (key == "FoamFile");
        for (const char* allowed : keys)
        {
            known = known || key == allowed;
        }
        if (!known)
        {
            std::string list;
            for (const char* allowed : keys)
            {
                list += std::string(list.empty() ? "" : " ") + allowed;
            }
            FatalIOErrorInFunction(dict)
                << "unknown entry '" << key << "' in " << dict.name()
                << "; valid entries: (" << list.c_str() << ")"
                << exit(FatalIOError);
        }
    }
}
