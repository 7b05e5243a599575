// Electric double layer (EDL) repulsion between like-charged surfaces.
//
// Reference: the project paper, section 2.1.3:
//  - eq (7a), the Hogg-Healy-Fuerstenau form used by Bedrikovetsky et al.
//    (2011) and Khilar and Fogler (1998), implemented literally (prefactor
//    epsilon r_s / 4, minus sign before the second term). It is a sphere-plate
//    law with r_s the sphere radius; for two spheres r_s is the Derjaguin
//    radius r1 r2 / (r1 + r2).
//  - eq (7b), the inverse Debye length from the salinity.
//  - eq (8), the sphere-sphere force of Zhang, J.-F., Zhang, Q.-H., 2011.
//    Lattice Boltzmann simulation of the flocculation process of cohesive
//    sediment due to differential settling. Continental Shelf Research 31,
//    94-105. For unequal surface potentials psi^2 becomes psi1 psi2 (linear
//    superposition); the sphere-plate form is its limit r2 -> infinity.
//
// Positive forces are repulsive. Permittivities are absolute,
// epsilon = epsilon_0 epsilon_r [F/m]; potentials in V; lengths in m.
#pragma once

#include <vector>

namespace fines::colloid
{

//- One ion species of the brine: molar concentration [mol/m^3] and valence [-]
struct IonSpecies
{
    double concentration;
    double valence;
};

//- Inverse Debye length kappa [1/m], eq (7b): kappa = 0.73e8 sqrt(sum C_i z_i^2)
//  with C_i in mol/m^3 over all ion species.
double inverseDebyeLength(const std::vector<IonSpecies>& ions);

//- Eq (7b) for a symmetric z:z salt of concentration C [mol/m^3]: both ions
//  are counted, sum C_i z_i^2 = 2 C z^2.
double inverseDebyeLengthSymmetricSalt(double concentration, double valence);

//- Derjaguin (reduced) radius r1 r2 / (r1 + r2) [m]
double derjaguinRadius(double r1, double r2);

//- Eq (8) force [N] between two spheres; psi1 psi2 replaces psi^2.
double edlForceZhangSphereSphere(double permittivity, double kappa, double r1, double r2,
                                 double psi1, double psi2, double h);

//- Energy [J] whose -dV/dh is eq (8): 4 pi epsilon R psi1 psi2 exp(-kappa h).
double edlEnergyZhangSphereSphere(double permittivity, double kappa, double r1, double r2,
                                  double psi1, double psi2, double h);

//- Eq (8) in its limit r2 -> infinity: sphere of radius r against a plate.
double edlForceZhangSpherePlate(double permittivity, double kappa, double r, double psiSphere,
                                double psiPlate, double h);

double edlEnergyZhangSpherePlate(double permittivity, double kappa, double r, double psiSphere,
                                 double psiPlate, double h);

//- Eq (7a) energy [J] with effective radius rs [m] (sphere radius against a
//  plate, Derjaguin radius for two spheres).
double edlEnergyHHF(double permittivity, double kappa, double rs, double psi1, double psi2,
                    double h);

//- Force [N] of eq (7a), -dV/dh:
//  F = epsilon rs kappa E / (2 (1 - E^2)) (2 psi1 psi2 + (psi1^2 + psi2^2) E),
//  E = exp(-kappa h).
double edlForceHHF(double permittivity, double kappa, double rs, double psi1, double psi2,
                   double h);

} // namespace fines::colloid
