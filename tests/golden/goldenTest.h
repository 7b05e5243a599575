// The golden references in a GoogleTest test: each mismatch is one failure
// message; with FINES_REGENERATE_GOLDEN=1 the reference file is rewritten.
#pragma once

#include "golden.h"

#include <gtest/gtest.h>

#include <string>

namespace fines::golden
{

//- The path of a reference file under tests/reference/
inline std::string referencePath(const std::string& name)
{
    return std::string(FINES_REFERENCE_DIR) + "/" + name;
}

//- Compare reference with its file (or rewrite the file), one failure a mismatch
inline void expectMatchesReference(const Reference& reference)
{
    for (const std::string& message : reference.compareOrWrite())
    {
        ADD_FAILURE() << message;
    }
    if (regenerating())
    {
        std::cout << "golden: wrote " << reference.path() << '\n';
    }
}

} // namespace fines::golden
