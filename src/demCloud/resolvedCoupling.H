/*---------------------------------------------------------------------------*\
Class
    Foam::resolvedCoupling

Description
    Resolved (particles larger than cells) coupling of the DEM cloud and an
    incompressible flow on a uniform box mesh, a fictitious-domain method:
    the fluid fills the whole box, the particles' volume included, and is
    held at the particles' rigid-body velocity U_p + omega x r where they
    cover it.

    - epsilonSolid: the solid fraction of each cell, the exact sphere-box
      overlap of src/geometry (the same as the lattice Boltzmann reference),
      periodic images included, several spheres added and capped at 1.
    - The rigid velocity is imposed inside the momentum equation, as a
      penalty (Brinkman) term chi (U - U_rigid), chi = c nu/h^2 eps/(1 - eps)
      [1/s] (h the smallest cell edge, c = coupling.penalty, capped at
      1e6 nu/h^2): fully covered cells follow the particle, partly covered
      ones are held in proportion. Being implicit in the PIMPLE solve (it is
      part of the matrix diagonal, so of rAU in the pressure equation too),
      the forcing is consistent with the pressure correction, the flow stays
      divergence-free, and the result does not depend on the time step. The
      post-solve blending of cfdemSolverIB, U <- (1-eps) U + eps U_rigid
      followed by a Poisson correction, holds the covered fluid only at the
      end of each step: at steps above the viscous time of a cell dx^2/nu
      the fluid leaks through the particle during the solve.
    - Hydrodynamic force on a particle, the momentum exchange of the
      penalty plus the inertia of the fluid inside the particle:
          F = rho sum_cells chi (U - U_rigid) V_c + d/dt sum_cells rho f U V_c,
          T = rho sum_cells r x chi (U - U_rigid) V_c + d/dt sum_cells r x rho f U V_c,
      f the particle's covered fraction of the cell, the time derivative
      over the last fluid step (coupling.internalFluid integrated, the
      default: Kempe & Froehlich 2012, J. Comput. Phys. 231, 3663). With
      internalFluid rigid the fluid inside is taken to move with the
      particle, rho V_p dU_p/dt and rho I_p/rho_p domega/dt (Uhlmann 2005,
      J. Comput. Phys. 209, 448): that term, from the particle's own last
      acceleration, feeds back with gain rho_f/rho_p and turns a particle
      lighter than the fluid launched into fluid at rest back
      (benchmarks/stabilityMap, density sweep); the integrated one follows
      the fluid, whose inside is held by the implicit penalty.
      r from the particle centre (minimum image) to the cell centre. The
      body force of the fluid (fvOptions, the mean pressure gradient) acts
      on the covered cells too, so F holds the particle's share of it, the
      buoyancy rho V_p g of the driving: a fixed sphere of a periodic array
      at steady state carries F = rho g V_box, as in Zick & Homsy (1982).
    - Parallel: each processor sums its own cells, then the sums are
      reduced, so every processor holds the same forces.

    The mesh must be a uniform box of axis-aligned hexahedra (blockMesh);
    the constructor checks it.

    - Implicit drag (coupling.implicitDrag, default true): the force is
      computed at the particle's old velocity, and an explicit update is
      unstable once the fluid step exceeds about twice the particle
      relaxation time m / C (C the drag coefficient, 6 pi mu a K). The force
      held over the DEM step is therefore that of a backward-Euler drag,
          F_held = F - C dt (F + F_dem) / (m + C dt),
      F_dem the DEM's own forces at the step start, so that the velocity
      change is dt (F + F_dem)/(m + C dt) (stable for any step when the
      estimate of C is above C/2; the steady state is unchanged, F + F_dem =
      0 there). C is estimated per particle from the change of force with
      velocity over the last step (secant), between 1 and 100 times the
      Stokes 6 pi mu a (rotation: 8 pi mu a^3), and held at least at Stokes'
      plus the added mass's 0.5 rho V_p/dt: the force is computed at the
      old velocity and so misses the fluid's reaction to the particle's
      change of velocity within the step, which for a particle lighter than
      the fluid launched into fluid at rest overshot and turned it back
      (benchmarks/stabilityMap, density sweep). Fixed particles are not
      affected; the written fHydro of a free particle is F_held.
    - Momentum: F - F_held, the momentum the implicit drag held back from
      the particles, is given to the fluid in the next step as a uniform
      acceleration (in the covered cells the penalty would hand it straight
      back to the particle, the explicit feedback again), so the particles
      and the fluid outside them exchange momentum exactly and a periodic
      box keeps its total.

    Controls, optional, in constant/demCloudProperties:
        coupling
        {
            penalty 25; penaltyCap 1000; implicitDrag true;
            internalFluid integrated;   // or rigid
        }

SourceFiles
    resolvedCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef resolvedCoupling_H
#define resolvedCoupling_H

#include "demCloud.H"
#include "volFields.H"
#include "fvMatrices.H"

#include "geometry/sphereCellOverlap.h"

namespace Foam
{

class resolvedCoupling
{
public:

    //- The coupling's memory between steps; with the DEM state and the
    //  fluid fields it makes the state a run continues from
    struct State
    {
        //- Particle velocities and momentum-exchange forces at the last
        //  force evaluation (the rigid internal-fluid term, the secant drag
        //  coefficients)
        vectorList lastVelocity;
        vectorList lastOmega;
        vectorList lastForce;
        vectorList lastTorque;
        //- The fluid's momentum and angular momentum inside each particle
        //  then (the integrated internal-fluid term)
        vectorList lastInternalMomentum;
        vectorList lastInternalAngularMomentum;
        //- Force the implicit drag held back from each particle in the last
        //  step, F - F_held [N], given back to the fluid in the next
        vectorList momentumDeficit;
        scalar lastTime = 0;
        bool haveLast = false;
        //- Estimated drag coefficients -dF/dU_p [kg/s], -dT/domega [kg m^2/s]
        scalarList dragCoefficient;
        scalarList rotationalDragCoefficient;
    };


private:

    //- A cell covered (partly) by a particle
    struct Cover
    {
        label cell;
        label particle;
        scalar fraction;
    };

    const fvMesh& mesh_;

    demCloud& cloud_;

    //- Fluid density [kg/m^3] and kinematic viscosity [m^2/s]
    const scalar rho_;
    const scalar nu_;

    //- The mesh as a uniform grid, and the local cell of each grid index
    //  (-1 when on another processor)
    fines::geometry::UniformGrid grid_;
    labelList cellOfIndex_;

    //- Penalty rate per unit eps/(1-eps) [1/s], and its cap
    scalar chiScale_;
    scalar chiMax_;

    volScalarField epsilonSolid_;
    volScalarField chi_;
    volVectorField Urigid_;
    //- The implicit drag's momentum deficit of the last step, as an
    //  acceleration of the fluid in the covered cells [m/s^2]
    volVectorField deficitAcceleration_;

    DynamicList<Cover> covers_;

    //- The memory between steps (velocities, forces, internal momenta,
    //  momentum deficit and drag coefficients of the last force evaluation)
    State memory_;

    //- Treat the drag implicitly in the DEM step (coupling.implicitDrag)
    bool implicitDrag_;

    //- How the inertia of the fluid inside a particle enters its force
    //  (coupling.internalFluid)
    enum class internalFluidInertia { integrated, rigid };
    internalFluidInertia internalFluid_;

    void checkAndMapMesh();

    //- The coupling sub-dictionary of demCloudProperties: the penalty, its
    //  cap, the implicit drag and the internal-fluid term
    void readControls();

    //- Stokes' and Kirchhoff's drag coefficients, the secant's first guess
    void startWithStokesCoefficients();

    //- From the particle's centre to the cell's (minimum image across the
    //  periodic sides)
    vector arm(const Cover& c) const;

    //- Read the memory written by writeState at the current time
    void readState();

    //- Per particle: the momentum exchange of the penalty (force, torque)
    //  and the fluid's momentum and angular momentum inside it
    struct Exchange
    {
        vectorList force;
        vectorList torque;
        vectorList internalMomentum;
        vectorList internalAngularMomentum;
    };

    //- The exchange summed over this processor's covered cells
    Exchange momentumExchange(const volVectorField& U) const;

    //- The exchange summed over all processors, on every processor
    void sumOverProcessors(Exchange& e) const;

    //- Add the inertia of the fluid inside each particle over the last
    //  step dt (coupling.internalFluid) to force and torque
    void addInternalFluidInertia
    (
        const Exchange& e,
        const vectorList& velocity,
        const vectorList& omega,
        scalar dt,
        vectorList& force,
        vectorList& torque
    ) const;

    //- The secant estimates of the drag coefficients from the change of the
    //  exchange with the particle velocities since the last step
    void updateDragCoefficients
    (
        const Exchange& e,
        const vectorList& velocity,
        const vectorList& omega
    );

    //- Backward-Euler drag over the coming DEM step: holds back from force
    //  and torque of each free particle what the implicit drag does not
    //  pass, and keeps the force held back as the momentum deficit
    void holdImplicitDrag(vectorList& force, vectorList& torque);

public:

    //- Runtime type information
    ClassName("resolvedCoupling");

    resolvedCoupling(const fvMesh& mesh, demCloud& cloud, scalar rho, scalar nu);

    //- Solid fraction, penalty and rigid velocity from the particles' current
    //  positions and velocities
    void update();

    //- The penalty term, to add to the left-hand side of the momentum
    //  equation: chi U - chi U_rigid
    tmp<fvVectorMatrix> penalty(volVectorField& U) const;

    //- Hydrodynamic force and torque of each particle from the solved U,
    //  set in the cloud for its next evolve
    void setForces(const volVectorField& U);

    const volScalarField& epsilonSolid() const { return epsilonSolid_; }

    //- The penalty rate chi [1/s] of the covered cells
    const volScalarField& chi() const { return chi_; }

    //- The implicit drag's momentum deficit given back to the fluid in this
    //  step, as an acceleration [m/s^2]
    const volVectorField& deficitAcceleration() const
    {
        return deficitAcceleration_;
    }

    //- The particles' rigid-body velocity U_p + omega x r in the cells they
    //  cover (zero elsewhere)
    const volVectorField& Urigid() const { return Urigid_; }

    //- Whether the drag is implicit in the DEM step (coupling.implicitDrag)
    bool implicitDrag() const { return implicitDrag_; }

    //- The memory between steps, and setting it back (last good state,
    //  restart)
    State state() const;
    void setState(const State& state);

    //- The file of the coupling's memory at the current time
    fileName statePath() const;

    //- Write the memory to statePath() (binary, exact), at the write times
    //  beside the cloud's DEM state; a restarted cloud's coupling reads it
    //  back in the constructor (FatalError when missing)
    void writeState() const;

    //- Solid volume over the mesh [m^3], all processors
    scalar solidVolume() const;
};

} // End namespace Foam

#endif
