#include "colloid/lubrication.h"

#include "colloid/constants.h"

#include <algorithm>

namespace fines::colloid
{

namespace
{

double lubrication(const LubricationParameters& p, double reducedRadius, double h,
                   double approachVelocity)
{
    if (h >= p.outerRange)
    {
        return 0.0;
    }
    const double hEff = std::max(h, p.innerCutoff);
    return 6.0 * constants::pi * p.viscosity * reducedRadius * reducedRadius
           * (1.0 / hEff - 1.0 / p.outerRange) * approachVelocity;
}

} // namespace

double lubricationForceSphereSphere(const LubricationParameters& p, double a1, double a2, double h,
                                    double approachVelocity)
{
    return lubrication(p, a1 * a2 / (a1 + a2), h, approachVelocity);
}

double lubricationForceSpherePlate(const LubricationParameters& p, double a, double h,
                                   double approachVelocity)
{
    return lubrication(p, a, h, approachVelocity);
}

} // namespace fines::colloid
