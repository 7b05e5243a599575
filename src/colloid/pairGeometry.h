// Where two surfaces face each other: the unit normal and the surface
// separation of a sphere pair or a sphere and a plate. The scalar laws of this
// library act along that normal; these helpers turn them into vectors.
//
// Periodic images are the caller's business: pass the image of the second
// centre that is nearest the first.
#pragma once

#include <Eigen/Core>

namespace fines::colloid
{

struct SurfaceGap
{
    //- Unit vector from the first body towards the second [-]
    Eigen::Vector3d normal;
    //- Surface separation h [m]; negative when the bodies overlap
    double separation;
};

//- Gap between spheres centred at c1, c2 [m] with radii r1, r2 [m]
inline SurfaceGap sphereSphereGap(const Eigen::Vector3d& c1, double r1, const Eigen::Vector3d& c2,
                                  double r2)
{
    const Eigen::Vector3d d = c2 - c1;
    const double distance = d.norm();
    return {d / distance, distance - r1 - r2};
}

//- Gap between a sphere centred at c [m] with radius r [m] and the plane
//  through planePoint whose unit normal planeNormal points into the fluid
inline SurfaceGap spherePlaneGap(const Eigen::Vector3d& c, double r,
                                 const Eigen::Vector3d& planePoint,
                                 const Eigen::Vector3d& planeNormal)
{
    return {-planeNormal, (c - planePoint).dot(planeNormal) - r};
}

//- Approach speed [m/s] (u1 - u2) . n: positive while the surfaces close in
inline double approachVelocity(const SurfaceGap& gap, const Eigen::Vector3d& u1,
                               const Eigen::Vector3d& u2)
{
    return (u1 - u2).dot(gap.normal);
}

//- Force [N] on the first body from a normal force F [N] (positive repulsive);
//  the second body feels its opposite
inline Eigen::Vector3d forceOnFirst(const SurfaceGap& gap, double normalForce)
{
    return -normalForce * gap.normal;
}

} // namespace fines::colloid
