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

#include <Eigen/Core>

#include <initializer_list>
#include <optional>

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

// Corrected lubrication with the resolved part removed, normal and tangential,
// force and torque.
//
// References: Simeonov, J. A., Calantoni, J., 2012. Modeling mechanical contact
// and lubrication in direct numerical simulations of colliding particles.
// Int. J. Multiphase Flow 46, 38-53; Rettinger, C., Ruede, U., 2022. An
// efficient four-way coupled lattice Boltzmann - discrete element method for
// fully resolved simulations of particle-laden flows. J. Comput. Phys. 453,
// 110942 (the forms of waLBerla's lbm_mesapd_coupling LubricationCorrectionKernel);
// signs and directions fixed against Goldman, R. G., Cox, R. G., Brenner, H.,
// 1967. Slow viscous motion of a sphere parallel to a plane wall - I. Motion
// through a quiescent fluid. Chem. Eng. Sci. 22, 637-651.
//
// Sphere 1 (radius a1) and sphere 2 (radius a2) at surface gap h, n12 the unit
// normal from 1 to 2, kappa = a2/a1, eps = h/a1, u12 = u2 - u1 and, with
// L = ln(h/h_c) (negative below the cut-off h_c), on sphere 1:
//   normal       F  = 6 pi mu a1 kappa^2/(1+kappa)^2 (1/eps - 1/eps_c) (u12.n12) n12
//   translation  F  = 6 pi mu a1 (-4 kappa (2+kappa+2 kappa^2)/(15 (1+kappa)^3)) L u12_t
//                T  = 8 pi mu a1^2 (-kappa (4+kappa)/(10 (1+kappa)^2)) L (n12 x u12)
//   rotation     F  = 6 pi mu a1^2 (2 kappa^2/(15 (1+kappa)^2)) L
//                     ((omega1 + omega2 + 4/kappa omega1 + 4 kappa omega2) x n12)
//                T  = 8 pi mu a1^3 (2 kappa/(5 (1+kappa))) L (omega1 + kappa omega2/4)_t
// (_t: the part normal to n12), and on sphere 2 the same with 1 and 2 swapped:
// F2 = -F1 and the torques balance about the gap (angular momentum). A sphere
// at a plane wall is kappa -> infinity (the wall at rest in its frame, moving in
// its own plane at u2, not spinning):
//   normal 6 pi mu a (1/eps - 1/eps_c) (u12.n) n; translation F = 6 pi mu a
//   (-8/15) L u12_t, T = 8 pi mu a^2 (-1/10) L (n x u12); rotation
//   F = 6 pi mu a^2 (2/15) L (omega x n), T = 8 pi mu a^3 (2/5) L omega_t.
// Each part is the leading term minus its value at its cut-off: zero at and
// beyond h_c, continuous there.
//
// The widened-gap form of the normal part (normalGapOffset g > 0): a method
// whose partially covered cells leak resolves a gap as if each sphere surface
// stood g further off, so it carries the normal resistance of the gap h + n g
// (n = 2 sphere surfaces between two spheres, 1 at a wall, whose lattice or
// mesh boundary is sharp), not of a wider cut-off. The normal part is then
//   (1/eps - 1/(eps + n g/a1)) - (1/eps_c - 1/(eps_c + n g/a1))
// in place of (1/eps - 1/eps_c): the same 1/eps at contact, and it goes on
// adding the deficit n g/eps^2 of the resolved range up to h_c, where it is
// zero and continuous (benchmarks/nearContact: 3% over 0.01-2 a where the
// cut-off form is 14% off at 0.2 a). g -> infinity is the cut-off form. The gap is clamped from
// below at h_min, so the law keeps its value at h_min for every h <= h_min, overlap (h < 0)
// included (the contact law acts there; waLBerla drops the correction at overlap, which would
// switch a large dashpot off in one step). The normal rotation (spin about n12) has no log term and
// is left out, as in the references. The forces oppose the relative sliding and approach, the
// torques the relative spin: the power
// -(F1.u1 + T1.omega1 + F2.u2 + T2.omega2) is never negative.
//
// The pocket term (pocketDeficit l > 0, between two spheres only): a fine seated among
// several bed spheres draws the fluid under it through the sub-cell gaps of all its contacts
// at once, and the lattice resolves that collective flow less the coarser its cell: lifted
// off its pocket (tutorials/detachment/convergence/liftOff, 8 to 20 cells per diameter,
// gaps 0.015-0.09 a) the resistance falls short of its converged value by an amount
// proportional to the cell and to eps^(-1/2) at every gap. The term adds that shortfall,
//   6 pi mu a1 kappa^2/(1+kappa)^2 (l/a1) (eps^(-1/2) - eps_r^(-1/2)) (u12.n12) n12,
// l proportional to the cell, eps_r = h_r/a1 its range (pocketRange h_r, zero and continuous
// there). It is a closure of the pocket, not of one contact: two lone spheres approaching each
// other do not lack it (benchmarks/nearContact meets Brenner's series without it), so a scene
// whose spheres meet in pairs leaves it off.

//- The corrected law's lengths, all in one unit: metres in the law
//  (CorrectedLubricationParameters), cells where a scene or a dictionary
//  gives them (scaled converts)
struct CorrectedLubricationLengths
{
    //- Cut-off h_c of the normal part; 0 switches it off
    double normalCutoff = 0.0;
    //- Cut-off h_c of the tangential parts, translation and rotation; 0
    //  switches them off
    double tangentialCutoff = 0.0;
    //- Widening g of the gap per sphere surface the resolved flow sees (the
    //  widened-gap form above); 0: the cut-off form
    double normalGapOffset = 0.0;
    //- Cut-off of the tangential parts between two spheres, unset:
    //  tangentialCutoff. A gap between two leaky sphere surfaces is resolved
    //  less far than a sphere's gap at a sharp wall, so it may want its own
    //  (benchmarks/nearContact: 0.30 cells for a towed sliding pair where
    //  the wall wants 0.15)
    std::optional<double> pairTangentialCutoff = std::nullopt;
    //- Length l of the pocket term between two spheres (above); 0 switches it off
    double pocketDeficit = 0.0;
    //- Range h_r of the pocket term: zero at and beyond it
    double pocketRange = 0.0;

    //- Every length times scale (cells times the cell size: metres)
    CorrectedLubricationLengths scaled(double scale) const
    {
        CorrectedLubricationLengths l = *this;
        for (double* v : {&l.normalCutoff, &l.tangentialCutoff, &l.normalGapOffset,
                          &l.pocketDeficit, &l.pocketRange})
            *v *= scale;
        if (l.pairTangentialCutoff) *l.pairTangentialCutoff *= scale;
        return l;
    }

    //- The tangential cut-off of a gap with leakySurfaces sphere surfaces
    //  (2: two spheres, 1: a sphere at a wall)
    double tangentialCutoffOf(int leakySurfaces) const
    {
        return leakySurfaces == 2 ? pairTangentialCutoff.value_or(tangentialCutoff)
                                  : tangentialCutoff;
    }
};

//- The corrected law's parameters: its lengths in metres [m]
struct CorrectedLubricationParameters : CorrectedLubricationLengths
{
    //- Dynamic viscosity mu [Pa s]
    double viscosity = 0.0;
    //- Inner cut-off h_min [m]: the law is evaluated at max(h, h_min)
    double innerCutoff = 0.0;
};

//- Force [N] and torque [N m] on one sphere
struct ForceTorque
{
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

//- The motion of a sphere: velocity [m/s] and angular velocity [1/s]
struct SphereMotion
{
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();
};

//- The corrected law on sphere 1 [N, N m]: radii a1, a2 [m], gap h [m], n12 the
//  unit normal from 1 to 2; sphere 2 gets the same call with 1 and 2 swapped
//  and -n12
ForceTorque correctedLubricationSphereSphere(const CorrectedLubricationParameters& p, double a1,
                                             double a2, double h, const Eigen::Vector3d& n12,
                                             const SphereMotion& sphere1,
                                             const SphereMotion& sphere2);

//- The corrected law on a sphere of radius a [m] at gap h [m] from a plane
//  wall, n the unit normal from the sphere to the wall, the wall moving at
//  wallVelocity [m/s] in its plane
ForceTorque correctedLubricationSphereWall(const CorrectedLubricationParameters& p, double a,
                                           double h, const Eigen::Vector3d& n,
                                           const SphereMotion& sphere,
                                           const Eigen::Vector3d& wallVelocity);

//- Damping coefficients of the corrected law at h_min, for the explicit step
//  bound: normal and tangential translation force per unit relative speed
//  [kg/s] and rotation torque per unit spin [N m s] on sphere 1 (a2 infinite:
//  a wall)
struct CorrectedLubricationCoefficients
{
    double normal = 0.0;
    double tangential = 0.0;
    double rotational = 0.0;
};
CorrectedLubricationCoefficients
correctedLubricationCoefficients(const CorrectedLubricationParameters& p, double a1, double a2);

} // namespace fines::colloid
