// Detachment and attachment forces of an attached fine, and the dimensionless
// numbers the paper uses to classify a scene.
//
// Reference: the project paper, eqs (9), (10), (24), (25), (27), (28); eq (9)
// after Al-Abduwani et al. (2005) and Bedrikovetsky et al. (2011). SI units.
#pragma once

namespace fines::colloid
{

//- Hele-Shaw drag [N], eq (9): omega pi mu r_s^2 v / H, with dynamic viscosity
//  mu [Pa s], particle radius r_s [m], flow velocity v [m/s], channel width H [m]
double heleShawDrag(double omega, double mu, double rs, double v, double H);

//- Hele-Shaw lift [N], eq (9): chi r_s^3 sqrt(rho mu v^3 / H^3), fluid
//  density rho [kg/m^3]
double heleShawLift(double chi, double rho, double mu, double rs, double v, double H);

//- Inertial lift [N] on a sphere of radius r_s [m] touching a plane wall in
//  a linear shear flow of rate gammaDot [1/s], away from the wall: 0.576 rho
//  gammaDot^2 r_s^4 (Leighton and Acrivos 1985, Z. angew. Math. Phys. 36,
//  174; at small shear Reynolds number gammaDot r_s^2 / nu). It grows with
//  the fluid density, so an inertia scale k multiplies it by k.
double wallShearLift(double rho, double shearRate, double rs);

//- Stokes drag coefficient of a sphere [kg/s]: 6 pi mu r_s, the drag per unit
//  slip velocity in unbounded creeping flow; a particle's relaxation time is
//  its mass over it
double stokesDragCoefficient(double mu, double rs);

//- Stokes (Kirchhoff) rotational drag coefficient of a sphere [kg m^2/s]:
//  8 pi mu r_s^3, the torque per unit spin in creeping flow
double stokesRotationalDragCoefficient(double mu, double rs);

//- Volume of a sphere of radius r_s [m^3]: 4/3 pi r_s^3
double sphereVolume(double rs);

//- Gravity less buoyancy [N], eq (10): 4/3 pi r_s^3 (rho_p - rho_f) g
double buoyantWeight(double rs, double densityDifference, double g);

//- Cohesive Bond number, eq (24): |F_elect| / F_gravity
double bondNumber(double electrostaticForce, double gravityForce);

//- Shear rate of channel flow [1/s] as the paper takes it for eq (25):
//  maximum velocity over half the channel height
double channelShearRate(double maxVelocity, double channelHeight);

//- Peclet number, eq (25): 6 pi mu gammaDot r_s^3 / (k_B T), T in K
double pecletNumber(double mu, double shearRate, double rs, double temperature);

//- Dislodgement number, eq (27): mu r_s^2 u / (H F_N), F_N [N] the normal
//  (retaining) force
double dislodgementNumber(double mu, double rs, double u, double H, double normalForce);

//- Erosion rate [kg/(m^2 s)], eq (28): mass change dm [kg] above the erosion
//  plane of area A [m^2] over the interval dt [s]
double erosionRate(double massChange, double planeArea, double interval);

} // namespace fines::colloid
