#include "dem/demSystem.h"

#include "colloid/constants.h"
#include "colloid/dlvo.h"
#include "colloid/lubrication.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace fines::dem
{

namespace
{

std::string vectorText(const Vector3& v)
{
    std::ostringstream s;
    s << '(' << v.x() << ' ' << v.y() << ' ' << v.z() << ')';
    return s.str();
}

// Hooke normal spring eq (13) with dashpot, and the Cundall-Strack tangential
// spring capped by Coulomb friction (as LIGGGHTS hooke/stiffness with
// tangential history), for a contact of the given overlap [m] with unit normal
// n from the first body to the second. relativeVelocity is the velocity of the
// first body's contact point relative to the second's. Returns the force on
// the first body, sets its tangential part and advances the spring history;
// gamma [kg/s] is the pair's dashpot.
inline Vector3 contactForce(const ContactLaw& law, double gamma, double overlap, const Vector3& n,
                            const Vector3& relativeVelocity, double dt, bool advanceHistory,
                            Vector3& history, Vector3& tangentialForce)
{
    // Normal: positive pushes the bodies apart
    const double approach = relativeVelocity.dot(n);
    const double normal = law.normalStiffness * overlap + gamma * approach;

    // Tangential: the spring displacement grows with the slip and is then
    // projected onto the current tangent plane (as LIGGGHTS does: no rescaling)
    const Vector3 vt = relativeVelocity - approach * n;
    if (advanceHistory)
    {
        history += vt * dt;
        history -= history.dot(n) * n;
    }
    Vector3 ft = -law.tangentialStiffness * history;
    const double limit = law.friction * std::abs(normal);
    const double spring2 = ft.squaredNorm();
    if (spring2 > limit * limit)
    {
        // Sliding: the spring is shortened to the Coulomb limit, no dashpot
        ft *= limit / std::sqrt(spring2);
        history = -ft / law.tangentialStiffness;
    }
    else
    {
        ft -= gamma * vt;
    }
    tangentialForce = ft;
    return -normal * n + ft;
}

//- Spheres of the largest radius around a particle in the step bounds (the
//  kissing number)
constexpr double kissingNumber = 12.0;

//- The corrected lubrication's step bound for a free sphere of radius r and
//  mass [kg] among neighbours of radius rMax and wallAxes walls: its
//  translation with the larger of the normal and tangential dashpots of each
//  neighbour, and its spin (unless locked) with the rotational ones, each
//  m / sum c (I / sum c) [s]
double correctedLubricationBound(const colloid::CorrectedLubricationParameters& c, double r,
                                 double rMax, double mass, int wallAxes, bool rotation)
{
    const colloid::CorrectedLubricationCoefficients pair =
        colloid::correctedLubricationCoefficients(c, r, rMax);
    const colloid::CorrectedLubricationCoefficients wall =
        colloid::correctedLubricationCoefficients(c, r, std::numeric_limits<double>::infinity());
    const double translation = kissingNumber * std::max(pair.normal, pair.tangential)
                               + wallAxes * std::max(wall.normal, wall.tangential);
    double bound = translation > 0.0 ? mass / translation : std::numeric_limits<double>::infinity();
    const double spin = kissingNumber * pair.rotational + wallAxes * wall.rotational;
    if (rotation && spin > 0.0) bound = std::min(bound, 0.4 * mass * r * r / spin);
    return bound;
}

} // namespace

DemSystem::DemSystem(const Box& box, const ForceLaws& laws, bool lockRotation, double neighbourSkin)
    : box_(box), laws_(laws), lockRotation_(lockRotation), neighbours_(0.0, neighbourSkin)
{
    neighbours_ = NeighbourList(pairRange(), neighbourSkin);
    if (laws_.contact && laws_.contact->restitution < 1.0)
    {
        const double lnE = std::log(laws_.contact->restitution);
        const double beta =
            -lnE / std::sqrt(colloid::constants::pi * colloid::constants::pi + lnE * lnE);
        dashpotGammaScale_ = 2.0 * beta * std::sqrt(laws_.contact->normalStiffness);
    }
}

double DemSystem::pairRange() const
{
    double range = 0.0;
    if (laws_.dlvo) range = std::max(range, laws_.dlvo->range);
    if (laws_.lubrication) range = std::max(range, laws_.lubrication->parameters.outerRange);
    return range;
}

void DemSystem::addParticle(const ParticleSpec& spec)
{
    const double mass =
        spec.density * 4.0 / 3.0 * colloid::constants::pi * std::pow(spec.radius, 3);
    particles_.id.push_back(spec.id);
    particles_.radius.push_back(spec.radius);
    particles_.mass.push_back(mass);
    particles_.inertia.push_back(0.4 * mass * spec.radius * spec.radius);
    particles_.fixed.push_back(spec.fixed ? 1 : 0);
    particles_.position.push_back(spec.position);
    const bool translates = !spec.fixed && !spec.lockTranslation;
    particles_.velocity.push_back(spec.fixed ? Vector3::Zero() : spec.velocity);
    particles_.angularVelocity.push_back(spec.fixed || lockRotation_ ? Vector3::Zero()
                                                                     : spec.angularVelocity);
    particles_.image.push_back(Eigen::Vector3i::Zero());
    for (auto* field :
         {&particles_.contactForce, &particles_.dlvoForce, &particles_.lubricationForce,
          &particles_.externalForce, &particles_.externalTorque, &particles_.contactTorque,
          &internalForce_, &internalTorque_})
    {
        field->push_back(Vector3::Zero());
    }
    particles_.appliedForce.push_back(spec.appliedForce);
    particles_.appliedTorque.push_back(spec.appliedTorque);
    anyApplied_ = anyApplied_ || !spec.appliedForce.isZero(0.0) || !spec.appliedTorque.isZero(0.0);
    wallHistory_.resize(6 * particles_.size(), Vector3::Zero());
    // A locked motion is integrated as that of a body of infinite mass or
    // inertia: the kicks skip it, so its velocity stays as it starts (a
    // locked translation drifts at it: a towed particle)
    inverseMass_.push_back(translates ? 1.0 / mass : 0.0);
    inverseInertia_.push_back(spec.fixed || spec.lockRotation ? 0.0
                                                              : 1.0 / particles_.inertia.back());
    // Gravity less buoyancy, eq (10): (rho_p - rho_f) V g
    buoyantWeight_.push_back(Vector3::Zero());
    if (laws_.gravity)
    {
        const double volume = mass / spec.density;
        buoyantWeight_.back() =
            (mass - laws_.gravity->fluidDensity * volume) * laws_.gravity->acceleration;
    }
    forcesReady_ = false;
}

double DemSystem::timeStepBound(double lambda) const
{
    return std::min(contactStepBound(lambda), lubricationStepBound());
}

double DemSystem::contactStepBound(double lambda) const
{
    double minMass = std::numeric_limits<double>::infinity();
    for (std::size_t p = 0; p < particles_.size(); ++p)
    {
        if (!particles_.fixed[p]) minMass = std::min(minMass, particles_.mass[p]);
    }
    if (!laws_.contact || !std::isfinite(minMass))
    {
        return std::numeric_limits<double>::infinity();
    }
    return lambda * std::sqrt(minMass / laws_.contact->normalStiffness);
}

double DemSystem::lubricationStepBound() const
{
    double bound = std::numeric_limits<double>::infinity();
    if (!laws_.lubrication || laws_.lubrication->implicit) return bound;
    const colloid::LubricationParameters& lp = laws_.lubrication->parameters;
    if (!(lp.innerCutoff < lp.outerRange)) return bound;
    double rMax = 0.0;
    for (const double r : particles_.radius) rMax = std::max(rMax, r);
    int wallAxes = 0;
    for (int a = 0; a < 3; ++a) wallAxes += box_.periodic(a) ? 0 : 1;
    const bool corrected = laws_.lubrication->model == LubricationLaw::Model::corrected;
    for (std::size_t p = 0; p < particles_.size(); ++p)
    {
        if (particles_.fixed[p]) continue;
        const double r = particles_.radius[p];
        if (corrected)
        {
            bound = std::min(bound, correctedLubricationBound(laws_.lubrication->corrected(), r,
                                                              rMax, particles_.mass[p], wallAxes,
                                                              !lockRotation_));
            continue;
        }
        // The dashpot coefficients are eq (23)'s force per unit approach
        // speed at the inner cut-off
        const double sumC =
            kissingNumber * colloid::lubricationForceSphereSphere(lp, r, rMax, lp.innerCutoff, 1.0)
            + wallAxes * colloid::lubricationForceSpherePlate(lp, r, lp.innerCutoff, 1.0);
        bound = std::min(bound, particles_.mass[p] / sumC);
    }
    return bound;
}

std::string DemSystem::stepBoundText(double lambda) const
{
    const double contact = contactStepBound(lambda), lub = lubricationStepBound();
    std::ostringstream s;
    if (contact <= lub)
    {
        s << "the bound of eq (14), lambda sqrt(min m / k_n) = " << contact << " s (lambda "
          << lambda << ")";
    }
    else
    {
        const bool corrected = laws_.lubrication->model == LubricationLaw::Model::corrected;
        s << "the lubrication bound, min m / sum c(h_min) = " << lub << " s ("
          << (corrected ? "the corrected lubrication" : "eq (23)")
          << " as a dashpot at the inner cut-off; eq (14) gives " << contact << " s)";
    }
    return s.str();
}

Vector3 DemSystem::separation(const NeighbourPair& pair, const Vector3& length) const
{
    const Particles& P = particles_;
    return pair.shifted ? Vector3(P.position[pair.j] + NeighbourList::shift(pair, length)
                                  - P.position[pair.i])
                        : Vector3(P.position[pair.j] - P.position[pair.i]);
}

Vector3 DemSystem::wrappedPosition(std::size_t p) const
{
    Vector3 x = particles_.position[p];
    const Vector3 length = box_.length();
    for (int a = 0; a < 3; ++a)
    {
        if (box_.periodic(a))
        {
            x[a] -= std::floor((x[a] - box_.lo[a]) / length[a]) * length[a];
        }
    }
    return x;
}

Vector3 DemSystem::unwrappedPosition(std::size_t p) const
{
    const Vector3 length = box_.length();
    const Eigen::Vector3i& image = particles_.image[p];
    return particles_.position[p]
           + Vector3(image.x() * length.x(), image.y() * length.y(), image.z() * length.z());
}

Vector3 DemSystem::totalForce(std::size_t p) const
{
    // The implicit lubrication is solved in the kicks, not summed with the
    // other forces: its record is the force at the current velocities
    const Vector3 sum = internalForce_[p] + particles_.externalForce[p];
    return implicitLubrication() ? Vector3(sum + particles_.lubricationForce[p]) : sum;
}

double DemSystem::kineticEnergy() const
{
    double energy = 0.0;
    for (std::size_t p = 0; p < particles_.size(); ++p)
    {
        if (particles_.fixed[p]) continue;
        energy += 0.5 * particles_.mass[p] * particles_.velocity[p].squaredNorm()
                  + 0.5 * particles_.inertia[p] * particles_.angularVelocity[p].squaredNorm();
    }
    return energy;
}

void DemSystem::resetEnergyLedger()
{
    measureContacts();
    ledger_.energy = kineticEnergy() + springEnergy_;
    ledger_.startEnergy = ledger_.energy;
    ledger_.sourceWork = 0.0;
}

void DemSystem::prepare()
{
    if (forcesReady_) return;
    rebuildNeighbours();
    computeForces(0.0, false);
    if (implicitLubrication())
    {
        listLubricatedGaps();
        recordImplicitLubrication();
    }
    forcesReady_ = true;
    // The ledger starts here, and again after particles were added
    resetEnergyLedger();
}

void DemSystem::step(double dt)
{
    prepare();

    // A restored state lists its gaps anew (they are not saved)
    if (implicitLubrication() && !gapsListed_) listLubricatedGaps();

    // First half kick and drift, which also finds how far the particles have
    // moved since the neighbour list was built
    stepWork_ = stepGrossWork_ = 0.0;
    // The drift without the ledger's terms of absent laws (no loads of
    // arrays that stay zero)
    const bool gravity = laws_.gravity.has_value(), dlvo = laws_.dlvo.has_value();
    kick(0.5 * dt);
    const double moved2 = gravity ? (dlvo ? drift<true, true>(dt) : drift<true, false>(dt))
                                  : (dlvo ? drift<false, true>(dt) : drift<false, false>(dt));
    if (anyApplied_) stepWork_ += appliedWork(dt, stepGrossWork_);
    if (moved2 > 0.25 * neighbours_.skin() * neighbours_.skin())
    {
        rebuildNeighbours();
    }
    const double wallPowerBefore = wallPower_;
    computeForces(dt, true);
    if (implicitLubrication()) listLubricatedGaps();
    // Moving walls are sources: their work over the step by the trapezoidal
    // rule on their power (zero with walls at rest)
    const double wallWork = 0.5 * dt * (wallPowerBefore + wallPower_);
    if (wallWork != 0.0)
    {
        stepWork_ += wallWork;
        stepGrossWork_ += std::abs(wallWork);
    }
    if (dlvo) secondHalfDlvoWork(dt);
    kick(0.5 * dt);
    if (implicitLubrication())
    {
        // The implicit lubrication's wall power at the step's end, over the
        // step
        const double lubricationWallWork = dt * recordImplicitLubrication();
        stepWork_ += lubricationWallWork;
        stepGrossWork_ += std::abs(lubricationWallWork);
    }

    ledger_.sourceWork += stepWork_;
    ledger_.grossWork += stepGrossWork_;
    time_ += dt;
    ++steps_;
    // The state functions of the ledger (kinetic and spring energy) only
    // every few steps: the work has to be summed each step, the energy
    // costs a pass over the particles and contacts
    const bool measure = steps_ % DemChecks::interval == 0;
    if (measure)
    {
        measureContacts();
        ledger_.energy = kineticEnergy() + springEnergy_;
    }
    check(dt, measure);
}

void DemSystem::measureContacts()
{
    springEnergy_ = 0.0;
    if (!laws_.contact) return;
    const ContactLaw& law = *laws_.contact;
    const Particles& P = particles_;
    const Vector3 length = box_.length();
    double energy = 0.0;
    for (const NeighbourPair& pair : neighbours_.pairs())
    {
        const double ri = P.radius[pair.i], rj = P.radius[pair.j];
        const Vector3 d = separation(pair, length);
        const double sum = ri + rj;
        if (d.squaredNorm() >= sum * sum) continue;
        const double overlap = sum - d.norm();
        energy += law.normalStiffness * overlap * overlap
                  + law.tangentialStiffness * pair.tangentialDisplacement.squaredNorm();
    }
    for (const WallCandidate& candidate : wallCandidates_)
    {
        const std::size_t p = candidate.particle;
        const int a = candidate.wall / 2;
        const double r = P.radius[p];
        const double overlap = candidate.wall % 2 == 0 ? box_.lo[a] + r - P.position[p][a]
                                                       : P.position[p][a] + r - box_.hi[a];
        if (overlap <= 0.0) continue;
        energy += law.normalStiffness * overlap * overlap
                  + law.tangentialStiffness
                        * wallHistory_[6 * p + std::size_t(candidate.wall)].squaredNorm();
    }
    springEnergy_ = 0.5 * energy;
}

double DemSystem::dashpot(std::size_t i, std::size_t j) const
{
    const Particles& P = particles_;
    const double effectiveMass = P.fixed[i]   ? P.mass[j]
                                 : P.fixed[j] ? P.mass[i]
                                              : P.mass[i] * P.mass[j] / (P.mass[i] + P.mass[j]);
    return dashpotGammaScale_ * std::sqrt(effectiveMass);
}

double DemSystem::wallDashpot(std::size_t p) const
{
    return dashpotGammaScale_ * std::sqrt(particles_.mass[p]);
}

void DemSystem::rebuildNeighbours()
{
    neighbours_.rebuild(particles_, box_);
    for (NeighbourPair& pair : neighbours_.pairs())
    {
        pair.dashpot = dashpot(std::size_t(pair.i), std::size_t(pair.j));
    }

    // Free particles that may reach a wall before the next build; the others
    // are farther than the range plus half the skin, so none of them touches
    // a wall or keeps a wall contact history
    wallCandidates_.clear();
    const double reach = neighbours_.range() + neighbours_.skin();
    const Particles& P = particles_;
    for (std::size_t p = 0; p < P.size(); ++p)
    {
        if (P.fixed[p]) continue;
        for (int a = 0; a < 3; ++a)
        {
            if (box_.periodic(a)) continue;
            const double r = P.radius[p];
            if (P.position[p][a] - box_.lo[a] - r < reach) wallCandidates_.push_back({p, 2 * a});
            if (box_.hi[a] - P.position[p][a] - r < reach)
                wallCandidates_.push_back({p, 2 * a + 1});
        }
    }
}

void DemSystem::kick(double dt)
{
    // eqs (11)-(12): m a + c_t v = sum F, I alpha + c_r omega = sum T. Fixed
    // particles never move, whatever the force (a non-finite fluid force on
    // one must not turn its state into NaN).
    const double ct = laws_.translationalDamping;
    const double cr = laws_.rotationalDamping;
    Particles& P = particles_;
    for (std::size_t p = 0; p < P.size(); ++p)
    {
        if (inverseMass_[p] == 0.0) continue; // fixed or translation-locked
        Vector3& v = P.velocity[p];
        v += dt * inverseMass_[p] * (internalForce_[p] + P.externalForce[p] - ct * v);
    }
    if (!lockRotation_)
    {
        for (std::size_t p = 0; p < P.size(); ++p)
        {
            if (inverseInertia_[p] == 0.0) continue; // fixed or rotation-locked
            Vector3& w = P.angularVelocity[p];
            w += dt * inverseInertia_[p] * (internalTorque_[p] + P.externalTorque[p] - cr * w);
        }
    }
    if (!implicitLubrication()) return;
    const ImplicitLubrication::Result solve =
        implicitLubrication_.kick(*laws_.lubrication, lubricatedGaps_, inverseMass_,
                                  inverseInertia_, !lockRotation_, box_.wallVelocity, dt, P);
    if (!solve.converged)
    {
        std::ostringstream msg;
        msg << "the implicit lubrication did not converge in " << solve.iterations
            << " conjugate-gradient iterations at t = " << time_ << " s (step " << steps_ << ", "
            << lubricatedGaps_.size() << " gaps, half kick " << dt << " s)";
        throw SimulationError(msg.str());
    }
}

template<bool Gravity, bool Dlvo>
double DemSystem::drift(double drift)
{
    // The ledger's work in the step of the forces that are sources, with the
    // mid-step velocity v(n+1/2) = the drift: external (coupling) and gravity
    // are constant over the step, so F . v dt is their exact work; DLVO is
    // integrated by the trapezoidal rule, half of it with the force at the
    // start (here) and half with the force at the end (secondHalfDlvoWork)
    Particles& P = particles_;
    const std::vector<Vector3>& built = neighbours_.positionsAtBuild();
    double moved2 = 0.0, work = 0.0, gross = 0.0;
    for (std::size_t p = 0; p < P.size(); ++p)
    {
        if (P.fixed[p]) continue;
        // A locked translation is towed at its start velocity
        P.position[p] += drift * P.velocity[p];
        moved2 = std::max(moved2, (P.position[p] - built[p]).squaredNorm());
        if (inverseMass_[p] == 0.0) continue;
        Vector3 source = P.externalForce[p];
        if constexpr (Gravity) source += buoyantWeight_[p];
        if constexpr (Dlvo) source += 0.5 * P.dlvoForce[p];
        const double w = drift * source.dot(P.velocity[p]);
        work += w;
        gross += std::abs(w);
    }
    if (!lockRotation_)
    {
        for (std::size_t p = 0; p < P.size(); ++p)
        {
            if (inverseInertia_[p] == 0.0) continue;
            const double torqueWork = drift * P.externalTorque[p].dot(P.angularVelocity[p]);
            work += torqueWork;
            gross += std::abs(torqueWork);
        }
    }
    stepWork_ += work;
    stepGrossWork_ += gross;
    return moved2;
}

void DemSystem::secondHalfDlvoWork(double fullStep)
{
    const Particles& P = particles_;
    double work = 0.0, gross = 0.0;
    for (std::size_t p = 0; p < P.size(); ++p)
    {
        if (inverseMass_[p] == 0.0) continue;
        const double w = 0.5 * fullStep * P.dlvoForce[p].dot(P.velocity[p]);
        work += w;
        gross += std::abs(w);
    }
    stepWork_ += work;
    stepGrossWork_ += gross;
}

void DemSystem::listLubricatedGaps()
{
    lubricatedGaps_.clear();
    const double range = laws_.lubrication->parameters.outerRange;
    const Vector3 length = box_.length();
    const Particles& P = particles_;
    for (const NeighbourPair& pair : neighbours_.pairs())
    {
        const double ri = P.radius[pair.i], rj = P.radius[pair.j];
        const Vector3 d = separation(pair, length);
        const double reach = ri + rj + range;
        if (d.squaredNorm() >= reach * reach) continue;
        const double distance = d.norm();
        lubricatedGaps_.push_back({pair.i, pair.j, -1, distance - ri - rj, d * (1.0 / distance)});
    }
    for (const WallCandidate& candidate : wallCandidates_)
    {
        const std::size_t p = candidate.particle;
        const int a = candidate.wall / 2;
        const bool lower = candidate.wall % 2 == 0;
        const double r = P.radius[p];
        const double h =
            lower ? P.position[p][a] - box_.lo[a] - r : box_.hi[a] - P.position[p][a] - r;
        if (h >= range) continue;
        Vector3 n = Vector3::Zero();
        n[a] = lower ? -1.0 : 1.0;
        lubricatedGaps_.push_back({int(p), -1, candidate.wall, h, n});
    }
    gapsListed_ = true;
}

double DemSystem::recordImplicitLubrication()
{
    Particles& P = particles_;
    std::fill(P.lubricationForce.begin(), P.lubricationForce.end(), Vector3::Zero());
    lubricationTorque_.assign(P.size(), Vector3::Zero());
    return addLubrication(*laws_.lubrication, P.radius, lubricatedGaps_, P.velocity,
                          P.angularVelocity, box_.wallVelocity, P.lubricationForce,
                          lubricationTorque_);
}

void DemSystem::computeForces(double dt, bool advanceHistory)
{
    // The arrays of laws that are off stay zero
    Particles& P = particles_;
    if (laws_.contact)
    {
        std::fill(P.contactForce.begin(), P.contactForce.end(), Vector3::Zero());
        std::fill(P.contactTorque.begin(), P.contactTorque.end(), Vector3::Zero());
    }
    if (laws_.dlvo) std::fill(P.dlvoForce.begin(), P.dlvoForce.end(), Vector3::Zero());
    worstOverlap_ = OverlapRecord{};
    // The implicit lubrication is not a force of the explicit kicks: the
    // kicks solve for it (kick)
    const bool explicitLubrication = laws_.lubrication && !laws_.lubrication->implicit;
    if (explicitLubrication)
    {
        std::fill(P.lubricationForce.begin(), P.lubricationForce.end(), Vector3::Zero());
    }
    const bool lubricationTorques =
        explicitLubrication && laws_.lubrication->model == LubricationLaw::Model::corrected;
    if (lubricationTorques) lubricationTorque_.assign(P.size(), Vector3::Zero());

    // Choose the pair-loop variant once: a law that is off costs nothing
    const int variant =
        (laws_.contact ? 4 : 0) | (laws_.dlvo ? 2 : 0) | (explicitLubrication ? 1 : 0);
    switch (variant)
    {
    case 0:
        pairForces<false, false, false>(dt, advanceHistory);
        wallForces<false, false, false>(dt, advanceHistory);
        break;
    case 1:
        pairForces<false, false, true>(dt, advanceHistory);
        wallForces<false, false, true>(dt, advanceHistory);
        break;
    case 2:
        pairForces<false, true, false>(dt, advanceHistory);
        wallForces<false, true, false>(dt, advanceHistory);
        break;
    case 3:
        pairForces<false, true, true>(dt, advanceHistory);
        wallForces<false, true, true>(dt, advanceHistory);
        break;
    case 4:
        pairForces<true, false, false>(dt, advanceHistory);
        wallForces<true, false, false>(dt, advanceHistory);
        break;
    case 5:
        pairForces<true, false, true>(dt, advanceHistory);
        wallForces<true, false, true>(dt, advanceHistory);
        break;
    case 6:
        pairForces<true, true, false>(dt, advanceHistory);
        wallForces<true, true, false>(dt, advanceHistory);
        break;
    default:
        pairForces<true, true, true>(dt, advanceHistory);
        wallForces<true, true, true>(dt, advanceHistory);
        break;
    }

    // Sum only the forces of the laws that are on
    internalForce_ = buoyantWeight_;
    const auto add = [&](const std::vector<Vector3>& part) {
        for (std::size_t p = 0; p < P.size(); ++p) internalForce_[p] += part[p];
    };
    if (laws_.contact) add(P.contactForce);
    if (laws_.dlvo) add(P.dlvoForce);
    if (explicitLubrication) add(P.lubricationForce);
    if (laws_.contact) internalTorque_ = P.contactTorque;
    // Without contacts nothing else resets the torque sum
    else if (lubricationTorques || anyApplied_) internalTorque_.assign(P.size(), Vector3::Zero());
    if (lubricationTorques)
    {
        for (std::size_t p = 0; p < P.size(); ++p) internalTorque_[p] += lubricationTorque_[p];
    }
    if (anyApplied_) addApplied();
}

void DemSystem::addApplied()
{
    Particles& P = particles_;
    for (std::size_t p = 0; p < P.size(); ++p)
    {
        internalForce_[p] += P.appliedForce[p];
        internalTorque_[p] += P.appliedTorque[p];
    }
}

double DemSystem::appliedWork(double drift, double& gross) const
{
    // Constant over the step: F . v(n+1/2) dt is the exact work, as for the
    // external force; a locked motion takes none
    const Particles& P = particles_;
    double work = 0.0;
    for (std::size_t p = 0; p < P.size(); ++p)
    {
        double w = 0.0;
        if (inverseMass_[p] != 0.0) w += drift * P.appliedForce[p].dot(P.velocity[p]);
        if (inverseInertia_[p] != 0.0 && !lockRotation_)
        {
            w += drift * P.appliedTorque[p].dot(P.angularVelocity[p]);
        }
        work += w;
        gross += std::abs(w);
    }
    return work;
}

template<bool Contact, bool Dlvo, bool Lubrication>
void DemSystem::pairForces(double dt, bool advanceHistory)
{
    if constexpr (!Contact && !Dlvo && !Lubrication)
    {
        return;
    }
    const Vector3 length = box_.length();
    const double range = neighbours_.range();
    Particles& P = particles_;
    // Raw arrays: the compiler need not reload the vectors after each store
    const double* radius = P.radius.data();
    const Vector3* position = P.position.data();
    const Vector3* velocity = P.velocity.data();
    const Vector3* angularVelocity = P.angularVelocity.data();
    Vector3* contactForce_ = P.contactForce.data();
    Vector3* contactTorque = P.contactTorque.data();
    const ContactLaw contactLaw = laws_.contact ? *laws_.contact : ContactLaw{};
    // The overlap bound, every step: the largest ratio is kept locally (a
    // member store in the loop would make the compiler reload the arrays)
    const double overlapFraction = checks_.maxOverlapFraction > 0.0
                                       ? checks_.maxOverlapFraction
                                       : std::numeric_limits<double>::infinity();
    OverlapRecord worst;
    // The lubrication's reach and the corrected law's lengths in metres, once
    const double lubricationRange = Lubrication ? laws_.lubrication->parameters.outerRange : 0.0;
    const colloid::CorrectedLubricationParameters corrected =
        Lubrication ? laws_.lubrication->correctedOrNone()
                    : colloid::CorrectedLubricationParameters{};

    for (NeighbourPair& pair : neighbours_.pairs())
    {
        const int i = pair.i;
        const int j = pair.j;
        const double ri = radius[i];
        const double rj = radius[j];
        const Vector3 d =
            pair.shifted ? Vector3(position[j] + NeighbourList::shift(pair, length) - position[i])
                         : Vector3(position[j] - position[i]);
        const double reach = ri + rj + range;
        const double distance2 = d.squaredNorm();
        if (distance2 >= reach * reach)
        {
            if constexpr (Contact) pair.tangentialDisplacement.setZero();
            continue;
        }
        const double distance = std::sqrt(distance2);
        const Vector3 n = d * (1.0 / distance);
        const double h = distance - ri - rj;

        if constexpr (Contact)
        {
            if (h < 0.0)
            {
                // The contact point is the middle of the overlap: lever arms
                // r - overlap/2, so that the contact torques conserve angular
                // momentum exactly; velocity of i's contact point relative to j's
                const double ci = ri + 0.5 * h, cj = rj + 0.5 * h;
                const Vector3 relative =
                    velocity[i] - velocity[j]
                    + (ci * angularVelocity[i] + cj * angularVelocity[j]).cross(n);
                Vector3 ft;
                const Vector3 f = contactForce(contactLaw, pair.dashpot, -h, n, relative, dt,
                                               advanceHistory, pair.tangentialDisplacement, ft);
                contactForce_[i] += f;
                contactForce_[j] -= f;
                const Vector3 arm = n.cross(ft);
                contactTorque[i] += ci * arm;
                contactTorque[j] += cj * arm;
                const double allowed = overlapFraction * std::min(ri, rj);
                if (-h > allowed && -h > worst.ratio * allowed)
                {
                    worst = {-h / allowed, -h, std::size_t(i), std::size_t(j), -1};
                }
            }
            else
            {
                pair.tangentialDisplacement.setZero();
            }
        }
        if constexpr (Dlvo)
        {
            const DlvoLaw& law = *laws_.dlvo;
            if (h < law.range)
            {
                const double F =
                    colloid::dlvoForceSphereSphere(law.parameters, ri, rj, law.particlePotential,
                                                   law.particlePotential, h)
                        .total();
                P.dlvoForce[i] -= F * n;
                P.dlvoForce[j] += F * n;
            }
        }
        if constexpr (Lubrication)
        {
            if (h < lubricationRange)
            {
                addGapLubrication(*laws_.lubrication, corrected, P.radius, {i, j, -1, h, n},
                                  P.velocity, P.angularVelocity, box_.wallVelocity,
                                  P.lubricationForce, lubricationTorque_);
            }
        }
    }
    if (worst.ratio > worstOverlap_.ratio) worstOverlap_ = worst;
}

template<bool Contact, bool Dlvo, bool Lubrication>
void DemSystem::wallForces(double dt, bool advanceHistory)
{
    if constexpr (!Contact && !Dlvo && !Lubrication)
    {
        return;
    }
    const double range = neighbours_.range();
    Particles& P = particles_;
    const double overlapFraction = checks_.maxOverlapFraction > 0.0
                                       ? checks_.maxOverlapFraction
                                       : std::numeric_limits<double>::infinity();

    // The lubrication's reach and the corrected law's lengths in metres, once
    const double lubricationRange = Lubrication ? laws_.lubrication->parameters.outerRange : 0.0;
    const colloid::CorrectedLubricationParameters corrected =
        Lubrication ? laws_.lubrication->correctedOrNone()
                    : colloid::CorrectedLubricationParameters{};
    double wallPower = 0.0;
    for (const WallCandidate& candidate : wallCandidates_)
    {
        const std::size_t p = candidate.particle;
        const int a = candidate.wall / 2;
        const bool lower = candidate.wall % 2 == 0;
        // n: unit normal from the particle towards the wall
        Vector3 n = Vector3::Zero();
        n[a] = lower ? -1.0 : 1.0;
        const double r = P.radius[p];
        const double h =
            lower ? P.position[p][a] - box_.lo[a] - r : box_.hi[a] - P.position[p][a] - r;
        Vector3& history = wallHistory_[6 * p + std::size_t(candidate.wall)];
        if (h >= range && h >= 0.0)
        {
            if constexpr (Contact) history.setZero();
            continue;
        }
        if constexpr (Contact)
        {
            if (h < 0.0)
            {
                // The contact point's velocity relative to the wall, which
                // moves in its own plane (Box::wallVelocity)
                const double c = r + 0.5 * h;
                const Vector3& wall = box_.wallVelocity[std::size_t(candidate.wall)];
                const Vector3 relative = P.velocity[p] + (c * P.angularVelocity[p]).cross(n) - wall;
                Vector3 ft;
                P.contactForce[p] += contactForce(*laws_.contact, wallDashpot(p), -h, n, relative,
                                                  dt, advanceHistory, history, ft);
                P.contactTorque[p] += c * n.cross(ft);
                // A moving wall's power on the particle, F . u_wall (the
                // tangential force only), for the energy ledger (step)
                wallPower += ft.dot(wall);
                const double allowed = overlapFraction * r;
                if (-h > allowed) recordOverlap(-h / allowed, -h, p, p, candidate.wall);
            }
            else
            {
                history.setZero();
            }
        }
        if constexpr (Dlvo)
        {
            const DlvoLaw& law = *laws_.dlvo;
            if (h < law.range)
            {
                const double F = colloid::dlvoForceSpherePlate(
                                     law.parameters, r, law.particlePotential, law.wallPotential, h)
                                     .total();
                P.dlvoForce[p] -= F * n;
            }
        }
        if constexpr (Lubrication)
        {
            // A moving wall's power on the particle, F . u_wall (the rest of
            // F . u is the dissipation), for the energy ledger
            if (h < lubricationRange)
            {
                wallPower += addGapLubrication(*laws_.lubrication, corrected, P.radius,
                                               {int(p), -1, candidate.wall, h, n}, P.velocity,
                                               P.angularVelocity, box_.wallVelocity,
                                               P.lubricationForce, lubricationTorque_);
            }
        }
    }
    wallPower_ = wallPower;
}

void DemSystem::check(double dt, bool measured) const
{
    // Fast pass: a NaN or Inf anywhere makes the sum non-finite, and the
    // extremes along the wall axes say whether a centre left the box; only
    // then are the particles searched for the one to name
    const Particles& P = particles_;
    double sum = 0.0;
    Vector3 lowest = box_.lo, highest = box_.hi;
    for (std::size_t p = 0; p < P.size(); ++p)
    {
        sum += P.position[p].sum() + P.velocity[p].sum() + P.angularVelocity[p].sum();
        lowest = lowest.cwiseMin(P.position[p]);
        highest = highest.cwiseMax(P.position[p]);
    }
    bool outside = false;
    for (int a = 0; a < 3; ++a)
    {
        outside =
            outside || (!box_.periodic(a) && (lowest[a] < box_.lo[a] || highest[a] > box_.hi[a]));
    }
    if (!std::isfinite(sum) || outside)
    {
        for (std::size_t p = 0; p < particles_.size(); ++p)
        {
            if (particles_.fixed[p]) continue;
            const Vector3& x = particles_.position[p];
            const Vector3& v = particles_.velocity[p];
            if (!x.allFinite() || !v.allFinite() || !particles_.angularVelocity[p].allFinite())
            {
                std::ostringstream msg;
                msg << "particle id " << particles_.id[p]
                    << " has a non-finite state at t = " << time_ << " s (step " << steps_
                    << "): position " << vectorText(x) << " m, velocity " << vectorText(v)
                    << " m/s, external force " << vectorText(particles_.externalForce[p]) << " N; "
                    << stepText(dt);
                throw SimulationError(msg.str());
            }
            for (int a = 0; a < 3; ++a)
            {
                if (box_.periodic(a)) continue;
                if (x[a] < box_.lo[a] || x[a] > box_.hi[a])
                {
                    const bool lower = x[a] < box_.lo[a];
                    std::ostringstream msg;
                    msg << "particle id " << particles_.id[p] << " left the domain through the "
                        << (lower ? "lower " : "upper ") << "xyz"[a] << " wall at t = " << time_
                        << " s (step " << steps_ << "): position " << vectorText(x)
                        << " m, velocity " << vectorText(v) << " m/s; the wall is at "
                        << "xyz"[a] << " = " << (lower ? box_.lo[a] : box_.hi[a]) << " m";
                    throw SimulationError(msg.str());
                }
            }
        }
    }
    if (worstOverlap_.ratio > 1.0) throwOverlap(dt);
    if (!measured) return;
    if (checks_.energy && ledger_.excess() > checks_.energyTolerance * ledger_.scale())
    {
        throwEnergy(dt);
    }
}

std::string DemSystem::stepText(double dt) const
{
    std::ostringstream s;
    s << "the step dt = " << dt << " s";
    const double period = contactStepBound(1.0);
    if (std::isfinite(period))
    {
        s << " is lambda = " << dt / period << " times sqrt(min m / k_n) = " << period
          << " s (eq (14) asks lambda <= 0.1-0.3)";
    }
    const double lubrication = lubricationStepBound();
    if (std::isfinite(lubrication))
    {
        s << (std::isfinite(period) ? " and " : " is ") << dt / lubrication
          << " times the lubrication bound min m / sum c(h_min) = " << lubrication << " s";
    }
    return s.str();
}

void DemSystem::throwOverlap(double dt) const
{
    const OverlapRecord& o = worstOverlap_;
    const Particles& P = particles_;
    std::ostringstream msg;
    msg << "contact overlap above the bound at t = " << time_ << " s (step " << steps_ << "): ";
    const double smaller = o.wall >= 0 ? P.radius[o.i] : std::min(P.radius[o.i], P.radius[o.j]);
    if (o.wall >= 0)
    {
        const int a = o.wall / 2;
        msg << "particle id " << P.id[o.i] << " at " << vectorText(P.position[o.i])
            << " m overlaps the " << (o.wall % 2 == 0 ? "lower " : "upper ") << "xyz"[a]
            << " wall ("
            << "xyz"[a] << " = " << (o.wall % 2 == 0 ? box_.lo[a] : box_.hi[a]) << " m) by "
            << o.overlap << " m, ";
    }
    else
    {
        msg << "particles id " << P.id[o.i] << " at " << vectorText(P.position[o.i]) << " m and id "
            << P.id[o.j] << " at " << vectorText(P.position[o.j])
            << " m (positions in the box) overlap by " << o.overlap << " m, ";
    }
    msg << 100.0 * o.overlap / smaller << "% of the " << (o.wall >= 0 ? "" : "smaller ")
        << "radius " << smaller << " m, above the limit of " << 100.0 * checks_.maxOverlapFraction
        << "% (DemChecks::maxOverlapFraction): the particles pass through each other. The "
           "contact is too soft for the load (k_n = "
        << (laws_.contact ? laws_.contact->normalStiffness : 0.0)
        << " N/m) or the step too large: " << stepText(dt);
    throw SimulationError(msg.str());
}

void DemSystem::throwEnergy(double dt) const
{
    // Where: the free particle of the largest kinetic energy
    const Particles& P = particles_;
    std::size_t fastest = 0;
    double largest = -1.0;
    for (std::size_t p = 0; p < P.size(); ++p)
    {
        if (P.fixed[p]) continue;
        const double e = P.mass[p] * P.velocity[p].squaredNorm()
                         + P.inertia[p] * P.angularVelocity[p].squaredNorm();
        if (e > largest)
        {
            largest = e;
            fastest = p;
        }
    }
    const EnergyLedger& l = ledger_;
    std::ostringstream msg;
    msg << "energy grew without a source at t = " << time_ << " s (step " << steps_
        << "): the free particles' mechanical energy (kinetic + contact springs) is " << l.energy
        << " J, its start value plus the work of the external, gravity and DLVO "
           "forces "
        << l.startEnergy + l.sourceWork << " J; the excess " << l.excess()
        << " J is above the tolerance " << checks_.energyTolerance
        << " (DemChecks::energyTolerance) of the energy that flowed through, " << l.scale()
        << " J. The most energetic particle is id " << P.id[fastest] << " at "
        << vectorText(P.position[fastest]) << " m, velocity " << vectorText(P.velocity[fastest])
        << " m/s. An explicit contact spring (or lubrication dashpot) stepped above its "
           "stability limit does this: "
        << stepText(dt);
    throw SimulationError(msg.str());
}

} // namespace fines::dem
