#include "colloid/lubrication.h"

#include "colloid/constants.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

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

namespace
{

//- The dimensionless coefficients of the corrected law on sphere 1 (see the
//  header): normal; translation force and torque; rotation force from omega1
//  and omega2, rotation torque from omega1 and omega2
struct CorrectedCoefficients
{
    double normal, translationForce, translationTorque;
    double rotationForce1, rotationForce2, rotationTorque1, rotationTorque2;
    //- Sphere surfaces in the gap, whose widening the resolved flow sees
    int leakySurfaces;
};

CorrectedCoefficients sphereSphereCoefficients(double kappa)
{
    const double k = kappa, k1 = 1.0 + kappa;
    return {k * k / (k1 * k1),
            -4.0 * k * (2.0 + k + 2.0 * k * k) / (15.0 * k1 * k1 * k1),
            -k * (4.0 + k) / (10.0 * k1 * k1),
            2.0 * k * (k + 4.0) / (15.0 * k1 * k1),
            2.0 * k * k * (1.0 + 4.0 * k) / (15.0 * k1 * k1),
            2.0 * k / (5.0 * k1),
            k * k / (10.0 * k1),
            2};
}

//- kappa -> infinity; the wall does not spin
constexpr CorrectedCoefficients wallCoefficients{1.0, -8.0 / 15.0, -1.0 / 10.0, 2.0 / 15.0,
                                                 0.0, 2.0 / 5.0,   0.0,         1};

//- The normal part's gap function [1/m] at hEff < h_c: 1/h - 1/h_c, or in the
//  widened-gap form 1/h - 1/(h + n g) less its value at h_c
double normalGapFunction(const CorrectedLubricationParameters& p, int leakySurfaces, double hEff)
{
    const double hc = p.normalCutoff;
    if (!(p.normalGapOffset > 0.0)) return 1.0 / hEff - 1.0 / hc;
    const double g = leakySurfaces * p.normalGapOffset;
    return (1.0 / hEff - 1.0 / (hEff + g)) - (1.0 / hc - 1.0 / (hc + g));
}

//- The pocket term's gap function [-] at hEff (the header): between two spheres below its range
double pocketGapFunction(const CorrectedLubricationParameters& p, int leakySurfaces, double a1,
                         double hEff)
{
    if (leakySurfaces != 2 || !(p.pocketDeficit > 0.0) || !(hEff < p.pocketRange)) return 0.0;
    return p.pocketDeficit / a1 * (std::sqrt(a1 / hEff) - std::sqrt(a1 / p.pocketRange));
}

//- The normal part's resistance on sphere 1 per unit approach speed [kg/s] at hEff
double normalResistance(const CorrectedLubricationParameters& p, const CorrectedCoefficients& c,
                        double a1, double hEff)
{
    double gap = pocketGapFunction(p, c.leakySurfaces, a1, hEff);
    if (hEff < p.normalCutoff) gap += a1 * normalGapFunction(p, c.leakySurfaces, hEff);
    return 6.0 * constants::pi * p.viscosity * a1 * c.normal * gap;
}

ForceTorque corrected(const CorrectedLubricationParameters& p, const CorrectedCoefficients& c,
                      double a1, double h, const Eigen::Vector3d& n, const Eigen::Vector3d& u12,
                      const Eigen::Vector3d& omega1, const Eigen::Vector3d& omega2)
{
    ForceTorque out;
    const double hEff = std::max(h, p.innerCutoff);
    const double forceScale = 6.0 * constants::pi * p.viscosity * a1;
    out.force = normalResistance(p, c, a1, hEff) * u12.dot(n) * n;
    const double tangentialCutoff = p.tangentialCutoffOf(c.leakySurfaces);
    if (hEff < tangentialCutoff)
    {
        const double L = std::log(hEff / tangentialCutoff);
        const Eigen::Vector3d sliding = u12 - u12.dot(n) * n;
        const Eigen::Vector3d spin = c.rotationForce1 * omega1 + c.rotationForce2 * omega2;
        out.force += forceScale * L * (c.translationForce * sliding + a1 * spin.cross(n));
        const Eigen::Vector3d turn = c.rotationTorque1 * omega1 + c.rotationTorque2 * omega2;
        const double torqueScale = 8.0 * constants::pi * p.viscosity * a1 * a1;
        out.torque =
            torqueScale * L * (c.translationTorque * n.cross(u12) + a1 * (turn - turn.dot(n) * n));
    }
    return out;
}

} // namespace

ForceTorque correctedLubricationSphereSphere(const CorrectedLubricationParameters& p, double a1,
                                             double a2, double h, const Eigen::Vector3d& n12,
                                             const SphereMotion& sphere1,
                                             const SphereMotion& sphere2)
{
    return corrected(p, sphereSphereCoefficients(a2 / a1), a1, h, n12,
                     sphere2.velocity - sphere1.velocity, sphere1.angularVelocity,
                     sphere2.angularVelocity);
}

ForceTorque correctedLubricationSphereWall(const CorrectedLubricationParameters& p, double a,
                                           double h, const Eigen::Vector3d& n,
                                           const SphereMotion& sphere,
                                           const Eigen::Vector3d& wallVelocity)
{
    return corrected(p, wallCoefficients, a, h, n, wallVelocity - sphere.velocity,
                     sphere.angularVelocity, Eigen::Vector3d::Zero());
}

CorrectedLubricationCoefficients
correctedLubricationCoefficients(const CorrectedLubricationParameters& p, double a1, double a2)
{
    const CorrectedCoefficients c =
        std::isinf(a2) ? wallCoefficients : sphereSphereCoefficients(a2 / a1);
    const double h = p.innerCutoff;
    const double viscous = constants::pi * p.viscosity * a1;
    CorrectedLubricationCoefficients out;
    out.normal = normalResistance(p, c, a1, h);
    const double tangentialCutoff = p.tangentialCutoffOf(c.leakySurfaces);
    if (h < tangentialCutoff)
    {
        const double logRatio = std::log(tangentialCutoff / h);
        out.tangential = -6.0 * viscous * c.translationForce * logRatio;
        out.rotational = 8.0 * viscous * a1 * a1 * c.rotationTorque1 * logRatio;
    }
    return out;
}

} // namespace fines::colloid
