#include "colloid/electricDoubleLayer.h"

#include "colloid/constants.h"

#include <cmath>

namespace fines::colloid
{

double inverseDebyeLength(const std::vector<IonSpecies>& ions)
{
    double sum = 0.0;
    for (const IonSpecies& ion : ions)
    {
        sum += ion.concentration * ion.valence * ion.valence;
    }
    return 0.73e8 * std::sqrt(sum);
}

double inverseDebyeLengthSymmetricSalt(double concentration, double valence)
{
    return inverseDebyeLength({{concentration, valence}, {concentration, valence}});
}

double derjaguinRadius(double r1, double r2)
{
    return r1 * r2 / (r1 + r2);
}

double edlForceZhangSphereSphere(double permittivity, double kappa, double r1, double r2,
                                 double psi1, double psi2, double h)
{
    return 4.0 * constants::pi * permittivity * kappa * derjaguinRadius(r1, r2) * psi1 * psi2
           * std::exp(-kappa * h);
}

double edlEnergyZhangSphereSphere(double permittivity, double kappa, double r1, double r2,
                                  double psi1, double psi2, double h)
{
    return 4.0 * constants::pi * permittivity * derjaguinRadius(r1, r2) * psi1 * psi2
           * std::exp(-kappa * h);
}

double edlForceZhangSpherePlate(double permittivity, double kappa, double r, double psiSphere,
                                double psiPlate, double h)
{
    return 4.0 * constants::pi * permittivity * kappa * r * psiSphere * psiPlate
           * std::exp(-kappa * h);
}

double edlEnergyZhangSpherePlate(double permittivity, double kappa, double r, double psiSphere,
                                 double psiPlate, double h)
{
    return 4.0 * constants::pi * permittivity * r * psiSphere * psiPlate * std::exp(-kappa * h);
}

double edlEnergyHHF(double permittivity, double kappa, double rs, double psi1, double psi2,
                    double h)
{
    const double E = std::exp(-kappa * h);
    // ln((1 + E)/(1 - E)) and ln(1 - E^2) through log1p, exact as E -> 0
    const double lnRatio = std::log1p(E) - std::log1p(-E);
    const double lnOneMinusE2 = std::log1p(-E * E);
    return permittivity * rs / 4.0
           * (2.0 * psi1 * psi2 * lnRatio - (psi1 * psi1 + psi2 * psi2) * lnOneMinusE2);
}

double edlForceHHF(double permittivity, double kappa, double rs, double psi1, double psi2, double h)
{
    const double E = std::exp(-kappa * h);
    return permittivity * rs * kappa * E / (2.0 * (1.0 - E * E))
           * (2.0 * psi1 * psi2 + (psi1 * psi1 + psi2 * psi2) * E);
}

} // namespace fines::colloid
