#include "colloid/vanDerWaals.h"

#include <cmath>

namespace fines::colloid
{

double hamakerCombined(double A11, double A22, double A33)
{
    const double s3 = std::sqrt(A33);
    return (std::sqrt(A11) - s3) * (std::sqrt(A22) - s3);
}

double vanDerWaalsEnergySphereSphere(double A132, double r1, double r2, double h)
{
    const double x = h / (2.0 * r1);
    const double y = r2 / r1;
    const double X1 = x * x + x * y + x;
    const double X2 = X1 + y;
    // ln(X1/X2) = -log1p(y/X1) keeps digits when X1 and X2 are close
    return -A132 / 12.0 * (y / X1 + y / X2 - 2.0 * std::log1p(y / X1));
}

double vanDerWaalsForceSphereSphere(double A132, double r1, double r2, double h)
{
    const double D1 = 2.0 * r1;
    const double x = h / D1;
    const double y = r2 / r1;
    const double X1 = x * x + x * y + x;
    const double X2 = X1 + y;
    const double magnitude = A132 / (12.0 * D1) * (2.0 * x + y + 1.0)
                             * (y / (X1 * X1) + y / (X2 * X2) + 2.0 / X2 - 2.0 / X1);
    return -magnitude;
}

double vanDerWaalsEnergySpherePlate(double A132, double r, double h)
{
    const double x = h / (2.0 * r);
    return -A132 / 12.0 * (1.0 / x + 1.0 / (x + 1.0) - 2.0 * std::log1p(1.0 / x));
}

double vanDerWaalsEnergySpherePlateZ(double A132, double r, double h)
{
    const double Z = h / r;
    return -A132 / 6.0 * (2.0 * (1.0 + Z) / (Z * (2.0 + Z)) + std::log(Z / (2.0 + Z)));
}

double vanDerWaalsForceSpherePlate(double A132, double r, double h)
{
    const double D = 2.0 * r;
    const double hD = h * (h + D);
    return -A132 * D * D * D / (12.0 * hD * hD);
}

} // namespace fines::colloid
