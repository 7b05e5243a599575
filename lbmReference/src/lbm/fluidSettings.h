// The "fluid" section of a scene file (src/dem/sceneFormat.md, section
// `fluid`): what lbmDem runs, read and checked in one place so that lbmDem and
// the scene check (applications/utilities/sceneCheck) see the same lattice,
// units, drive and limits.
#pragma once

#include "dem/scene.h"
#include "lbm/domain.h"
#include "lbm/immersedBoundary.h"
#include "lbm/units.h"

#include <Eigen/Core>

namespace fines::lbm
{

//- What the "fluid" section asks for
struct FluidSettings
{
    LatticeUnits units;
    Domain domain;
    enum class Drive
    {
        none,
        bodyForce,
        pressureGradient
    } drive = Drive::none;
    //- bodyForce [m/s^2] or pressureGradient [Pa/m]
    Eigen::Vector3d driveValue = Eigen::Vector3d::Zero();
    //- The solid collision operator of the partially saturated cells
    SolidCollision collision = SolidCollision::bounceBackNonEquilibrium;
    //- The fluid's collision (BGK or TRT) and TRT's magic parameter Lambda
    CollisionKind fluidCollision = CollisionKind::bgk;
    double magic = trtMagicDefault;
    //- The weighting B_n: Noble and Torczynski's under BGK (the paper's), the
    //  fixed-permeability one under TRT, unless fluid.solidWeighting says
    PartialWeighting solidWeighting = PartialWeighting::nobleTorczynski;
    double maxMach = 0.1;
    //- [s]; 0: no field output
    double vtkInterval = 0.0;
    //- 0: from eq (14)
    int demSubSteps = 0;
    //- The driving pressure gradient acts on the particles' volume too
    bool driveOnParticles = true;
    //- k of fluid.inertiaScale: every density times k, so units carry rho k
    //  and nu / k (mu kept) and the lattice step is k times longer; the forces
    //  keep their values (dem::scaleInertia does the particles' part)
    double inertiaScale = 1.0;

    //- The fluid's density as the scene gives it, before the inertia scale
    //  [kg/m^3]
    double physicalDensity() const { return units.rho / inertiaScale; }
    //- -grad p standing behind the drive [N/m^3]: rho g for a body force
    //  (rho unscaled), -dp/dx for a pressure gradient, zero without a drive.
    //  The force density on the fluid, and (with driveOnParticles) the force
    //  per particle volume.
    Eigen::Vector3d drivingForceDensity() const;
    //- The acceleration the drive gives the (scaled) fluid [m/s^2]:
    //  drivingForceDensity / (rho k), g / k for a body force
    Eigen::Vector3d fluidAcceleration() const { return drivingForceDensity() / units.rho; }
};

//- Whether the scene has a "fluid" section (lbmDem runs DEM only without one)
bool hasFluid(const dem::Scene& scene);

//- Reads and checks the fluid section. The scene's time step must be absent
//  or equal the lattice's. Throws dem::SceneError ("file: fluid.key: ...")
//  for bad input, a missing section included, and when the start-up estimate
//  of the lattice Mach number (poiseuilleEstimate) exceeds fluid.maxMach.
FluidSettings readFluid(const dem::Scene& scene);

//- Start-up estimate of the peak velocity: plane Poiseuille flow between the
//  closest pair of walls, u_max = g H^2 / (8 nu), g the driving acceleration
//  along the periodic axes (an upper bound for a duct and for a channel with
//  spheres). valid is false without walls, periodic axes or a drive along them.
struct PeakVelocityEstimate
{
    bool valid = false;
    //- u_max [m/s]
    double velocity = 0.0;
    //- g along the periodic axes [m/s^2]
    double acceleration = 0.0;
    //- Distance of the closest walls [m]
    double gap = 0.0;
    //- Lattice Mach number of u_max [-]
    double mach = 0.0;
};
PeakVelocityEstimate poiseuilleEstimate(const dem::Scene& scene, const FluidSettings& settings);

} // namespace fines::lbm
