#include "dem/subSteps.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace fines::dem
{

double demSubStepCount(double dt, double bound)
{
    if (!std::isfinite(bound) || dt <= bound) return 1.0;
    double n = std::ceil(dt / bound);
    if (std::isfinite(n) && dt / n > bound) n += 1.0;
    return n;
}

int demSubSteps(double dt, double bound)
{
    const double n = demSubStepCount(dt, bound);
    if (!(dt > 0.0) || !(bound > 0.0) || !(n <= double(std::numeric_limits<int>::max())))
    {
        std::ostringstream msg;
        msg << "eq (14) asks for " << n << " DEM sub-steps (more than 2^31 - 1, or none) in a "
            << "coupling step of " << dt << " s with a DEM step bound of " << bound
            << " s: raise the bound (stiffness, lubrication cut-off, mass) or shorten the "
               "coupling step";
        throw std::range_error(msg.str());
    }
    return int(n);
}

} // namespace fines::dem
