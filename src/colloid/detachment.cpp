#include "colloid/detachment.h"

#include "colloid/constants.h"

#include <cmath>

namespace fines::colloid
{

double heleShawDrag(double omega, double mu, double rs, double v, double H)
{
    return omega * constants::pi * mu * rs * rs * v / H;
}

double heleShawLift(double chi, double rho, double mu, double rs, double v, double H)
{
    return chi * rs * rs * rs * std::sqrt(rho * mu * v * v * v / (H * H * H));
}

double wallShearLift(double rho, double shearRate, double rs)
{
    return 0.576 * rho * shearRate * shearRate * rs * rs * rs * rs;
}

double stokesDragCoefficient(double mu, double rs)
{
    return 6.0 * constants::pi * mu * rs;
}

double stokesRotationalDragCoefficient(double mu, double rs)
{
    return 8.0 * constants::pi * mu * rs * rs * rs;
}

double sphereVolume(double rs)
{
    return 4.0 / 3.0 * constants::pi * rs * rs * rs;
}

double buoyantWeight(double rs, double densityDifference, double g)
{
    return sphereVolume(rs) * densityDifference * g;
}

double bondNumber(double electrostaticForce, double gravityForce)
{
    return std::abs(electrostaticForce) / gravityForce;
}

double channelShearRate(double maxVelocity, double channelHeight)
{
    return maxVelocity / (0.5 * channelHeight);
}

double pecletNumber(double mu, double shearRate, double rs, double temperature)
{
    return 6.0 * constants::pi * mu * shearRate * rs * rs * rs
           / (constants::boltzmann * temperature);
}

double dislodgementNumber(double mu, double rs, double u, double H, double normalForce)
{
    return mu * rs * rs * u / (H * normalForce);
}

double erosionRate(double massChange, double planeArea, double interval)
{
    return massChange / (planeArea * interval);
}

} // namespace fines::colloid
