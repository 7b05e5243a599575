#include "lbm/units.h"

#include "lbm/d3q15.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fines::lbm
{

namespace
{

void requirePositive(const char* what, double value)
{
    if (!(value > 0.0) || !std::isfinite(value))
    {
        std::ostringstream msg;
        msg << "lbm::LatticeUnits: " << what << " = " << value << " must be positive";
        throw std::invalid_argument(msg.str());
    }
}

void requireTau(double tau)
{
    if (!(tau > 0.5) || !std::isfinite(tau))
    {
        std::ostringstream msg;
        msg << "lbm::LatticeUnits: relaxation time tau = " << tau
            << " must be above 1/2: eq (19), nu = (tau - 1/2) dx^2/(3 dt), needs it for a "
               "positive viscosity";
        throw std::invalid_argument(msg.str());
    }
}

} // namespace

LatticeUnits LatticeUnits::fromRelaxationTime(double dx, double nu, double tau, double rho)
{
    requirePositive("lattice spacing dx [m]", dx);
    requirePositive("kinematic viscosity nu [m^2/s]", nu);
    requirePositive("fluid density rho [kg/m^3]", rho);
    requireTau(tau);
    LatticeUnits u;
    u.dx = dx;
    u.nu = nu;
    u.rho = rho;
    u.tau = tau;
    u.dt = (tau - 0.5) * dx * dx / (3.0 * nu); // eq (19)
    return u;
}

LatticeUnits LatticeUnits::fromTimeStep(double dx, double nu, double dt, double rho)
{
    requirePositive("lattice spacing dx [m]", dx);
    requirePositive("kinematic viscosity nu [m^2/s]", nu);
    requirePositive("time step dt [s]", dt);
    requirePositive("fluid density rho [kg/m^3]", rho);
    const double tau = 0.5 + 3.0 * nu * dt / (dx * dx); // eq (19)
    requireTau(tau);
    LatticeUnits u;
    u.dx = dx;
    u.nu = nu;
    u.rho = rho;
    u.tau = tau;
    u.dt = dt;
    return u;
}

double LatticeUnits::machNumber(double u) const
{
    return std::abs(velocityToLattice(u)) / std::sqrt(d3q15::cs2);
}

void LatticeUnits::checkMachNumber(double uMax, double limit) const
{
    const double ma = machNumber(uMax);
    if (ma > limit)
    {
        std::ostringstream msg;
        msg << "lbm::LatticeUnits: lattice Mach number " << ma << " (u_max = " << uMax
            << " m/s = " << velocityToLattice(uMax) << " dx/dt, c_s = 1/sqrt(3) dx/dt) is above "
            << "the limit " << limit
            << ": the BGK scheme's compressibility error and stability suffer. Reduce dt "
               "(tau closer to 1/2 at this dx and nu) or the driving force.";
        throw std::runtime_error(msg.str());
    }
}

std::vector<std::string> LatticeUnits::warnings() const
{
    std::vector<std::string> notes;
    if (tau < 0.55)
    {
        std::ostringstream msg;
        msg << "warning: tau = " << tau
            << " is close to 1/2: the BGK scheme loses stability there (Sterling and Chen "
               "1996); keep the lattice Mach number small or increase tau";
        notes.push_back(msg.str());
    }
    if (tau > 2.0)
    {
        std::ostringstream msg;
        msg << "warning: tau = " << tau
            << " is large: the effective wall position of bounce-back moves with tau (Pan et "
               "al. 2006), so wall-bounded flows lose accuracy";
        notes.push_back(msg.str());
    }
    return notes;
}

std::string LatticeUnits::summary() const
{
    std::ostringstream msg;
    msg << "dx = " << dx << " m, dt = " << dt << " s, nu = " << nu << " m^2/s, rho = " << rho
        << " kg/m^3, tau = " << tau << " (lattice nu = " << latticeViscosity() << ")";
    return msg.str();
}

} // namespace fines::lbm
