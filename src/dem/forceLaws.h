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
    //- The corrected model's cut-offs in cells of cellSize [m] (0: that part
    //  off); unused by eq (23)
    double normalCutoffCells = 0.0;
    double tangentialCutoffCells = 0.0;
    //- The widened-gap form's widening per sphere surface in cells (0: the
    //  cut-off form; src/colloid/lubrication.h)
    double normalGapOffsetCells = 0.0;
    //- The tangential cut-off between two spheres in cells; unset:
    //  tangentialCutoffCells
    std::optional<double> pairTangentialCutoffCells = std::nullopt;
    double cellSize = 0.0;

    //- The corrected model's parameters, cut-offs in metres
    colloid::CorrectedLubricationParameters corrected() const
    {
        colloid::CorrectedLubricationParameters c{
            parameters.viscosity, parameters.innerCutoff, normalCutoffCells * cellSize,
            tangentialCutoffCells * cellSize, normalGapOffsetCells * cellSize};
        if (pairTangentialCutoffCells)
            c.pairTangentialCutoff = *pairTangentialCutoffCells * cellSize;
        return c;
    }
    //- Makes it the corrected model, cut-offs and gap offset in cells of
    //  cell [m], with outerRange its reach
    void setCorrected(double normalCells, double tangentialCells, double cell,
                      double gapOffsetCells = 0.0,
                      std::optional<double> pairTangentialCells = std::nullopt)
    {
        model = Model::corrected;
        normalCutoffCells = normalCells;
        tangentialCutoffCells = tangentialCells;
        normalGapOffsetCells = gapOffsetCells;
        pairTangentialCutoffCells = pairTangentialCells;
        cellSize = cell;
        const colloid::CorrectedLubricationParameters c = corrected();
        parameters.outerRange =
            std::max({c.normalCutoff, c.tangentialCutoffOf(1), c.tangentialCutoffOf(2)});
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
