// The force laws a DEM scene switches on. An absent law is off and costs
// nothing in the pair loop (see DemSystem::computeForces).
//
// Reference: the project paper, section 3.1 (eqs 11-14) for the DEM, and the
// laws of src/colloid for DLVO and lubrication.
#pragma once

#include "colloid/dlvo.h"
#include "colloid/lubrication.h"

#include <Eigen/Core>

#include <algorithm>
#include <optional>

namespace fines::dem
{

//- Linear Hooke normal spring, eq (13), with a Cundall-Strack tangential spring
//  capped by Coulomb friction, and linear dashpots set from a restitution
//  coefficient (the same model as LIGGGHTS hooke/stiffness, tangential history)
struct ContactLaw
{
    //- Normal stiffness k_n [N/m]
    double normalStiffness = 0.0;
    //- Tangential stiffness k_t [N/m]
    double tangentialStiffness = 0.0;
    //- Coulomb friction coefficient [-]
    double friction = 0.0;
    //- Normal coefficient of restitution e in (0, 1]; 1 means no dashpot.
    //  The normal dashpot of a pair is gamma_n = 2 beta sqrt(m_eff k_n) with
    //  beta = -ln e / sqrt(pi^2 + ln^2 e), which makes a head-on collision
    //  rebound with exactly e; the tangential dashpot uses the same gamma.
    double restitution = 1.0;
};

//- DLVO attraction and repulsion between particles and with walls
struct DlvoLaw
{
    colloid::DlvoParameters parameters;
    //- Surface potential of the particles [V]
    double particlePotential = 0.0;
    //- Surface potential of the walls [V]
    double wallPotential = 0.0;
    //- Separation [m] beyond which the force is neglected
    double range = 0.0;
};

//- Lubrication between particles and with walls: the paper's eq (23), normal
//  only, or the corrected law with the resolved part removed (normal and
//  tangential, force and torque; src/colloid/lubrication.h)
struct LubricationLaw
{
    enum class Model
    {
        paper,
        corrected
    };
    //- viscosity, innerCutoff and, for eq (23), outerRange h_N; for the
    //  corrected model outerRange is its reach, the larger cut-off [m]
    colloid::LubricationParameters parameters;
    Model model = Model::paper;
    //- Integrated implicitly (backward Euler in each half kick,
    //  dem/implicitLubrication.h: no step bound of its own) or explicitly at
    //  the mid-step velocity (the paper's velocity Verlet, bounded by
    //  DemSystem::lubricationStepBound)
    bool implicit = false;
    //- The corrected model's lengths in cells (src/colloid/lubrication.h)
    using CorrectedCells = colloid::CorrectedLubricationLengths;
    //- The corrected model's lengths in cells of cellSize [m]; unused by eq (23)
    CorrectedCells cells = {};
    double cellSize = 0.0;

    //- The corrected model's parameters, lengths in metres
    colloid::CorrectedLubricationParameters corrected() const
    {
        colloid::CorrectedLubricationParameters c;
        static_cast<colloid::CorrectedLubricationLengths&>(c) = cells.scaled(cellSize);
        c.viscosity = parameters.viscosity;
        c.innerCutoff = parameters.innerCutoff;
        return c;
    }
    //- corrected() for the corrected model, else unused defaults (no cell
    //  size to scale by)
    colloid::CorrectedLubricationParameters correctedOrNone() const
    {
        return model == Model::corrected ? corrected() : colloid::CorrectedLubricationParameters{};
    }
    //- Makes it the corrected model, lengths in cells of cell [m], with
    //  outerRange its reach
    void setCorrected(const CorrectedCells& lengths, double cell)
    {
        model = Model::corrected;
        cells = lengths;
        cellSize = cell;
        const colloid::CorrectedLubricationParameters c = corrected();
        parameters.outerRange =
            std::max({c.normalCutoff, c.tangentialCutoffOf(1), c.tangentialCutoffOf(2),
                      c.pocketDeficit > 0.0 ? c.pocketRange : 0.0});
    }
};

//- Gravity less buoyancy, eq (10)
struct GravityLaw
{
    //- Gravitational acceleration [m/s^2]
    Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
    //- Density of the surrounding fluid [kg/m^3]
    double fluidDensity = 0.0;
};

struct ForceLaws
{
    std::optional<ContactLaw> contact;
    std::optional<DlvoLaw> dlvo;
    std::optional<LubricationLaw> lubrication;
    std::optional<GravityLaw> gravity;
    //- Global viscous damping c_t of eq (11) [kg/s]
    double translationalDamping = 0.0;
    //- Global viscous damping c_r of eq (12) [N m s]
    double rotationalDamping = 0.0;
};

} // namespace fines::dem
