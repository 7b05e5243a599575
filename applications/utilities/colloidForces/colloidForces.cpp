// colloidForces: see colloidForcesCli.h and 'colloidForces --help'.
#include "colloidForcesCli.h"

#include "cli/guardedMain.h"

#include <iostream>

int main(int argc, char* argv[])
{
    return fines::cli::guardedMain("colloidForces", [&] {
        return fines::colloidForces::run({argv + 1, argv + argc}, std::cout, std::cerr);
    });
}
