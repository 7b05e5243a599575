// SI at the interface, lattice units inside: the conversion between them.
//
// The lattice units are dx (length), dt (time) and rho dx^3 (mass, rho the
// fluid density, so that the lattice density is 1). Eq (19) of the paper ties
// the time step to the viscosity and the relaxation time:
//     nu = (tau - 1/2) dx^2 / (3 dt)                                      (19)
// so a LatticeUnits is made from dx, nu, rho and either tau (dt follows) or dt
// (tau follows). The paper's dx = 0.5 um, tau = 1, nu = 1e-6 m^2/s give
// dt = 4.17e-8 s.
#pragma once

#include <string>
#include <vector>

namespace fines::lbm
{

struct LatticeUnits
{
    //- Lattice spacing dx [m]
    double dx = 0.0;
    //- Time step dt [s]
    double dt = 0.0;
    //- Kinematic viscosity nu [m^2/s]
    double nu = 0.0;
    //- Fluid density [kg/m^3]; lattice density 1
    double rho = 0.0;
    //- BGK relaxation time tau [-]
    double tau = 0.0;

    //- dt from eq (19). Throws std::invalid_argument unless dx, nu, rho > 0
    //  and tau > 1/2.
    static LatticeUnits fromRelaxationTime(double dx, double nu, double tau, double rho);
    //- tau from eq (19). Same checks.
    static LatticeUnits fromTimeStep(double dx, double nu, double dt, double rho);

    //- Lattice viscosity (tau - 1/2)/3
    double latticeViscosity() const { return (tau - 0.5) / 3.0; }
    //- Lattice speed c = dx/dt [m/s] of eq (18)
    double latticeSpeed() const { return dx / dt; }

    // ---- Conversions: *ToLattice takes SI, *ToSI gives SI ----------------

    double lengthToLattice(double m) const { return m / dx; }
    double lengthToSI(double cells) const { return cells * dx; }
    double timeToLattice(double s) const { return s / dt; }
    double timeToSI(double steps) const { return steps * dt; }

    //- Velocity [m/s]
    double velocityToLattice(double u) const { return u * dt / dx; }
    double velocityToSI(double u) const { return u * dx / dt; }

    //- Acceleration of a body force [m/s^2] (FluidLattice::setAcceleration)
    double accelerationToLattice(double g) const { return g * dt * dt / dx; }
    double accelerationToSI(double g) const { return g * dx / (dt * dt); }

    //- Force density [N/m^3] (FluidLattice::setForceDensity)
    double forceDensityToLattice(double f) const { return f * dt * dt / (rho * dx); }
    double forceDensityToSI(double f) const { return f * rho * dx / (dt * dt); }

    //- A pressure gradient dp/dx [Pa/m] as the force density that drives the
    //  same flow: F = -dp/dx (lattice units)
    double pressureGradientToForceDensity(double dpdx) const
    {
        return forceDensityToLattice(-dpdx);
    }

    //- Force [N] on a particle from the lattice momentum it receives per step
    //  (eq (21)), and back
    double forceToSI(double F) const { return F * rho * dx * dx * dx * dx / (dt * dt); }
    double forceToLattice(double F) const { return F * dt * dt / (rho * dx * dx * dx * dx); }
    //- Torque [N m] (eq (22)), and back
    double torqueToSI(double T) const { return T * rho * dx * dx * dx * dx * dx / (dt * dt); }
    double torqueToLattice(double T) const { return T * dt * dt / (rho * dx * dx * dx * dx * dx); }

    //- Density [kg/m^3]
    double densityToSI(double rhoLattice) const { return rhoLattice * rho; }
    double densityToLattice(double rhoSI) const { return rhoSI / rho; }
    //- Pressure [Pa] of eq (18), p = c^2 rho / 3, from the lattice density
    double pressureToSI(double rhoLattice) const
    {
        return rhoLattice * rho * latticeSpeed() * latticeSpeed() / 3.0;
    }

    // ---- Checks --------------------------------------------------------------

    //- Lattice Mach number u_lattice/c_s of a speed u [m/s]
    double machNumber(double u) const;
    //- Throws std::runtime_error, with the numbers and what to change, when
    //  the lattice Mach number of the largest speed uMax [m/s] exceeds limit
    //  (0.3 is a common bound for the weakly compressible BGK scheme)
    void checkMachNumber(double uMax, double limit) const;
    //- Notes on choices that work but are near a limit: tau close to 1/2
    //  (BGK stability) or large (wall position error of bounce-back)
    std::vector<std::string> warnings() const;
    //- One line with dx, dt, nu, rho, tau
    std::string summary() const;
};

} // namespace fines::lbm
