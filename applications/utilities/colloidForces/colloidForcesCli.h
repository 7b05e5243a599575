// colloidForces: the colloid force laws of src/colloid printed as CSV over a
// range of surface separations (the tool behind the paper's Fig 7 study).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace fines::colloidForces
{

//- Run the tool on its arguments (without the program name). Writes the CSV
//  or the help to out, one line naming the bad option to err.
//  Returns the exit status: 0 on success, 1 on bad input.
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

} // namespace fines::colloidForces
