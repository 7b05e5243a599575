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
#include "dem/implicitLubrication.h"
#include "dem/neighbourList.h"
#include "dem/particles.h"

#include <cmath>
#include <iosfwd>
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
    //- Constant driving force [N] and torque [N m]
    Vector3 appliedForce = Vector3::Zero();
    Vector3 appliedTorque = Vector3::Zero();
    //- A translation-locked particle stays put (zero velocity); a
    //  rotation-locked one keeps its angular velocity
    bool lockTranslation = false;
    bool lockRotation = false;
};

//- A run that went wrong: the message says what failed, where and when
struct SimulationError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

//- The run-time checks of DemSystem::step beyond NaN and leaving the box
//  (DemSystem::check), with their thresholds; see DemSystem::setChecks
struct DemChecks
{
    //- The energy check runs every this many steps: the work of the
    //  sources is summed each step, the energy is measured by an extra pass
    //  over the particles and contacts. An instability above eq (14) grows
    //  by a factor 16 in energy per step, so the delay costs no finite
    //  state. The overlap bound is checked every step, in the force loop.
    static constexpr long interval = 8;

    //- Energy ledger: the free particles' mechanical energy E (kinetic,
    //  translational and rotational, plus the elastic energy of the contact
    //  springs, normal and tangential) may not grow beyond its start value
    //  plus the work W supplied by the external (coupling), gravity and DLVO
    //  forces by more than energyTolerance times the energy scale
    //  E_start + sum |dW| (the energy that has flowed through the ledger).
    //  Dissipation (dashpots, friction, lubrication, global damping) only
    //  lowers E - W. A contact spring stepped above the stability limit of
    //  eq (14) gains energy at every oscillation, exponentially; a stable
    //  step keeps velocity Verlet's error near (dt^2 k / 4m) of the spring
    //  energy, a few per cent at lambda = 0.1-0.3 and bounded.
    bool energy = true;
    double energyTolerance = 0.1;
    //- Largest overlap of a contact as a fraction of the smaller radius
    //  (against a wall: of the radius). Above it the contact is too soft for
    //  the load or the step too large: particles pass through each other.
    //  5%: the tutorials' contacts stay below 0.03% (the liberation bed,
    //  the densest), and a Hooke contact of a few per cent is already far
    //  outside the small-overlap regime it models; the stability map's
    //  DLVO cut-off sweep reached 9.2% in resolvedDemFoam, under a 10%
    //  bound. Zero or less switches the check off.
    double maxOverlapFraction = 0.05;
};

//- DemSystem's state in the binary codec (demSystemState.cpp)
struct DemStateCodec;

class DemSystem
{
  public:
    //- neighbourSkin [m]: extra listing distance of the Verlet list
    DemSystem(const Box& box, const ForceLaws& laws, bool lockRotation, double neighbourSkin);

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
    //  wall axis [s]; infinite without a lubrication law. The corrected law
    //  takes the larger of its normal and tangential coefficients at h_min for
    //  c, and bounds the spin the same way, I / sum c_rot, unless rotation is
    //  locked. Infinite with the implicit integration (LubricationLaw::implicit)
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
    //- Whether particle p is free to translate (neither fixed nor
    //  translation-locked) and to rotate (neither fixed nor rotation-locked
    //  itself; the system's lockRotation aside)
    bool translationFree(std::size_t p) const { return inverseMass_[p] != 0.0; }
    bool rotationFree(std::size_t p) const { return inverseInertia_[p] != 0.0; }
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
    //  (the implicit lubrication at the current velocities)
    Vector3 totalForce(std::size_t p) const;

    //- Translational plus rotational kinetic energy of the free particles [J]
    double kineticEnergy() const;

    //- The energy ledger of DemChecks::energy [J]: E = kinetic + contact
    //  spring energy of the free particles at the last step, E at the start
    //  (first prepare), W the work of the external, gravity and DLVO forces
    //  since then, and the scale sum |dW| + E_start the tolerance applies to
    struct EnergyLedger
    {
        double energy = 0.0;
        double startEnergy = 0.0;
        double sourceWork = 0.0;
        double grossWork = 0.0;
        //- E - E_start - W: the energy that came from nowhere [J]
        double excess() const { return energy - startEnergy - sourceWork; }
        double scale() const { return std::abs(startEnergy) + grossWork; }
    };
    const EnergyLedger& energyLedger() const { return ledger_; }
    //- Start the ledger again from the current state: for a caller that
    //  sets velocities or positions itself (not by forces)
    void resetEnergyLedger();

    const DemChecks& checks() const { return checks_; }
    void setChecks(const DemChecks& checks) { checks_ = checks; }

    //- The full state for a restart, binary with a versioned header and exact
    //  doubles: particles (all arrays, periodic images included), the
    //  neighbour list (pairs, tangential histories, positions at the build),
    //  wall histories and candidates, the forces of the last evaluation, time,
    //  step count and the energy ledger. readState restores it into a system
    //  constructed with the same box, laws, rotation lock and skin (checked:
    //  a mismatch throws naming the item); one without particles, or with the
    //  same particle ids in the same order (as built from the same scene).
    //  The restored system continues bit-for-bit as the saved one would.
    //  Errors throw std::runtime_error starting with source.
    void writeState(std::ostream& out) const;
    void readState(std::istream& in, const std::string& source = "DEM state");

  private:
    friend struct DemStateCodec;

    //- Reach beyond contact of the pair forces [m]
    double pairRange() const;
    //- Centre of the pair's j less that of i [m], across a periodic face
    //  where the list says so (length: the box's)
    Vector3 separation(const NeighbourPair& pair, const Vector3& length) const;

    void computeForces(double dt, bool advanceHistory);
    //- The applied forces and torques into the force and torque sums
    void addApplied();
    //- Work [J] of the applied forces and torques in a step of length drift
    //  with the mid-step velocities; adds its magnitude to gross
    double appliedWork(double drift, double& gross) const;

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

    //- Velocities of the free particles advance by dt [s] of acceleration
    //  (eqs (11)-(12)), with the implicit lubrication where it is on
    void kick(double dt);
    //- Positions advance by drift [s] at the current velocities; adds the
    //  work of the source forces to the step's ledger; returns the largest
    //  squared displacement since the last list build
    template<bool Gravity, bool Dlvo>
    double drift(double drift);
    //- The second half of the step's DLVO work (step fullStep [s]) with the
    //  mid-step velocities, into the step's ledger
    void secondHalfDlvoWork(double fullStep);

    bool implicitLubrication() const { return laws_.lubrication && laws_.lubrication->implicit; }
    //- The gaps within the lubrication's range at the current positions
    //  (lubricatedGaps_), for the implicit lubrication
    void listLubricatedGaps();
    //- The implicit lubrication's forces and torques at the current
    //  velocities into the particles' record; returns the walls' power [W]
    double recordImplicitLubrication();

    //- NaN/Inf, leaving through a wall and the overlap bound after a step
    //  of dt [s]; the energy where the step measured it
    void check(double dt, bool measured) const;

    //- The spring energy of the contacts from the current positions and
    //  histories (springEnergy_)
    void measureContacts();

    //- Throw the overlap violation found by the last force evaluation, and
    //  the energy ledger's
    [[noreturn]] void throwOverlap(double dt) const;
    [[noreturn]] void throwEnergy(double dt) const;
    //- What the contact and lubrication bounds are, against dt [s]
    std::string stepText(double dt) const;

    //- Elastic energy of the contact springs at the last measurement [J]
    double springEnergy_ = 0.0;
    //- Largest overlap / allowed overlap of the last force evaluation, with its
    //  contact (wall -1: a particle pair i, j; else the wall of particle i)
    struct OverlapRecord
    {
        double ratio = 0.0;
        double overlap = 0.0;
        std::size_t i = 0, j = 0;
        int wall = -1;
    };
    OverlapRecord worstOverlap_;
    //- Keep the contact of the largest overlap ratio (rare: called only
    //  above the limit)
    void recordOverlap(double ratio, double overlap, std::size_t i, std::size_t j, int wall)
    {
        if (ratio > worstOverlap_.ratio) worstOverlap_ = {ratio, overlap, i, j, wall};
    }
    //- Work of the source forces in the current step, from the kicks [J]
    double stepWork_ = 0.0, stepGrossWork_ = 0.0;
    //- Power of the moving walls on the particles at the last force
    //  computation, sum F . u_wall [W] (zero with walls at rest)
    double wallPower_ = 0.0;
    EnergyLedger ledger_;
    DemChecks checks_;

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
    //- The corrected lubrication's torques of the last evaluation [N m],
    //  summed into internalTorque_ (scratch: empty with eq (23))
    std::vector<Vector3> lubricationTorque_;
    //- The implicit lubrication: its gaps at the last listing, whether they
    //  are those of the current positions, and its solver
    std::vector<LubricatedGap> lubricatedGaps_;
    bool gapsListed_ = false;
    ImplicitLubrication implicitLubrication_;
    //- 1/m and 1/I, zero for fixed particles and for the locked motion of
    //  a locked one
    std::vector<double> inverseMass_, inverseInertia_;
    //- Whether any particle has an applied force or torque (the force sum
    //  and the ledger skip them otherwise)
    bool anyApplied_ = false;
    //- Gravity less buoyancy on each particle [N]
    std::vector<Vector3> buoyantWeight_;
    //- 2 beta sqrt(k_n): the dashpot of a contact is this times sqrt(m_eff)
    double dashpotGammaScale_ = 0.0;
    bool forcesReady_ = false;
    double time_ = 0.0;
    long steps_ = 0;
};

} // namespace fines::dem
