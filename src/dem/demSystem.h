// A DEM system: spheres moved by Newton-Euler with the global damping of
// eqs (11)-(12) and velocity Verlet, under the force laws of ForceLaws.
//
// Reference: the project paper, section 3.1; Cundall, P. A., Strack, O. D. L.,
// 1979. A discrete numerical model for granular assemblies. Geotechnique 29 (1),
// 47-65. The contact model follows LIGGGHTS' hooke/stiffness with tangential
// history so that the two engines can be compared contact for contact.
#pragma once

#include "dem/box.h"
#include "dem/forceLaws.h"
#include "dem/neighbourList.h"
#include "dem/particles.h"

#include <stdexcept>
#include <string>

namespace fines::dem
{

//- What a user gives for one particle
struct ParticleSpec
{
    long id = 0;
    //- [m]
    double radius = 0.0;
    //- [kg/m^3]
    double density = 0.0;
    Vector3 position = Vector3::Zero();
    Vector3 velocity = Vector3::Zero();
    Vector3 angularVelocity = Vector3::Zero();
    bool fixed = false;
};

//- A run that went wrong: the message says what failed, where and when
struct SimulationError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

class DemSystem
{
public:
    //- neighbourSkin [m]: extra listing distance of the Verlet list
    DemSystem(const Box& box, const ForceLaws& laws, bool lockRotation,
              double neighbourSkin);

    void addParticle(const ParticleSpec& spec);

    //- The largest stable DEM step [s]: the smaller of contactStepBound and
    //  lubricationStepBound; infinite without either law or free particles
    double timeStepBound(double lambda) const;
    //- The bound of eq (14), lambda sqrt(min m / k_n) over the free
    //  particles [s]; infinite without a contact law or free particles
    double contactStepBound(double lambda) const;
    //- Lubrication, eq (23), is a dashpot of coefficient
    //  c = 6 pi mu a*^2 (1/h_min - 1/h_N) at the inner cut-off, stiff when
    //  h_min is small; the explicit step with dashpots of total coefficient
    //  sum c on a particle of mass m is stable for dt < 2 m / sum c. The bound
    //  is half that, min over the free particles of m / sum c, sum c for 12
    //  neighbours (the kissing number) of the largest radius, plus a wall per
    //  wall axis [s]; infinite without a lubrication law
    double lubricationStepBound() const;
    //- What timeStepBound is, for messages: "the bound of eq (14), ... = x s"
    //  or "the lubrication bound, ... = y s (eq (14): x s)"
    std::string stepBoundText(double lambda) const;

    //- Build the neighbour list and evaluate the forces of the current state
    //  (done by the first step otherwise; call it to see the forces at t = 0)
    void prepare();

    //- Advance by dt [s]. Throws SimulationError when a free particle's state
    //  is not finite or its centre leaves the box through a wall; the state is
    //  then that of the failed step.
    void step(double dt);

    double time() const { return time_; }
    long stepCount() const { return steps_; }

    const Particles& particles() const { return particles_; }
    //- For a coupling to set the external force and torque of each particle
    Particles& particles() { return particles_; }

    const Box& box() const { return box_; }
    const ForceLaws& laws() const { return laws_; }
    bool rotationLocked() const { return lockRotation_; }
    const NeighbourList& neighbours() const { return neighbours_; }

    //- Position of particle p inside the box [m]
    Vector3 wrappedPosition(std::size_t p) const;
    //- Position of particle p counting the periodic images crossed [m]
    Vector3 unwrappedPosition(std::size_t p) const;

    //- Total force on particle p [N] at the last evaluation, external included
    Vector3 totalForce(std::size_t p) const;

    //- Translational plus rotational kinetic energy of the free particles [J]
    double kineticEnergy() const;

private:
    //- Reach beyond contact of the pair forces [m]
    double pairRange() const;

    void computeForces(double dt, bool advanceHistory);

    template<bool Contact, bool Dlvo, bool Lubrication>
    void pairForces(double dt, bool advanceHistory);

    template<bool Contact, bool Dlvo, bool Lubrication>
    void wallForces(double dt, bool advanceHistory);

    //- Contact dashpot gamma = 2 beta sqrt(m_eff k_n) of a pair and of a
    //  particle against a wall [kg/s]
    double dashpot(std::size_t i, std::size_t j) const;
    double wallDashpot(std::size_t p) const;

    //- Rebuild the neighbour list and set the pairs' dashpots
    void rebuildNeighbours();

    //- Velocities advance by dt of acceleration, then positions by drift [s];
    //  returns the largest squared displacement since the last list build
    double kick(double dt, double drift);

    void check() const;

    Box box_;
    ForceLaws laws_;
    bool lockRotation_;
    Particles particles_;
    NeighbourList neighbours_;
    //- Contact histories with the walls, 6 slots a particle (lower and upper
    //  wall of each axis)
    std::vector<Vector3> wallHistory_;
    //- A free particle near a wall (0 lower x, 1 upper x, 2 lower y, ...),
    //  listed at each neighbour-list build
    struct WallCandidate
    {
        std::size_t particle;
        int wall;
    };
    std::vector<WallCandidate> wallCandidates_;
    //- Force [N] and torque [N m] of the last evaluation, external excluded
    std::vector<Vector3> internalForce_, internalTorque_;
    //- 1/m and 1/I, zero for fixed particles
    std::vector<double> inverseMass_, inverseInertia_;
    //- Gravity less buoyancy on each particle [N]
    std::vector<Vector3> buoyantWeight_;
    //- 2 beta sqrt(k_n): the dashpot of a contact is this times sqrt(m_eff)
    double dashpotGammaScale_ = 0.0;
    bool forcesReady_ = false;
    double time_ = 0.0;
    long steps_ = 0;
};

} // namespace fines::dem
