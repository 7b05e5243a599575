// Normal lubrication force between two spheres or a sphere and a plate.
//
// Reference: the project paper, section 3.4, eq (23), after Kim, S., Karrila,
// S. J., 1991. Microhydrodynamics: principles and selected applications.
// Butterworth-Heinemann, and Nguyen, N.-Q., Ladd, A. J. C., 2002. Lubrication
// corrections for lattice-Boltzmann simulations of particle suspensions.
// Phys. Rev. E 66, 046708:
//     F = 6 pi mu (a1 a2 / (a1 + a2))^2 (1/h - 1/h_N) v,
// v the approach speed (u1 - u2) . n12 with n12 pointing from 1 to 2. The
// force is the correction the resolved flow misses below h_N: zero at and
// beyond h_N, and evaluated at max(h, h_min) so that it stays finite at contact.
// Against a plate the reduced radius a1 a2 / (a1 + a2) becomes a1.
//
// Positive forces are repulsive: positive while the surfaces approach.
#pragma once

namespace fines::colloid
{

struct LubricationParameters
{
    //- Dynamic viscosity mu [Pa s]
    double viscosity = 0.0;
    //- Inner cut-off h_min [m]: the force is evaluated at max(h, h_min)
    double innerCutoff = 0.0;
    //- Outer range h_N [m]: the force is zero at and beyond it
    double outerRange = 0.0;
};

//- Eq (23) [N] between spheres of radii a1, a2 [m] at surface separation h [m]
//  approaching at speed approachVelocity [m/s]
double lubricationForceSphereSphere(const LubricationParameters& p, double a1, double a2, double h,
                                    double approachVelocity);

//- Eq (23) [N] between a sphere of radius a [m] and a plate
double lubricationForceSpherePlate(const LubricationParameters& p, double a, double h,
                                   double approachVelocity);

} // namespace fines::colloid
