// The cell bookkeeping of the immersed boundary (immersedBoundary.h): which
// lattice cells each sphere covers, with what solid fraction eps_n, the
// weight B_n of each covered cell and each sphere's share of it, and the
// marks of those cells on the lattice. The sweep policy reads it and never
// knows how the fractions were found (as waLBerla keeps
// ParticleAndVolumeFractionMapping apart from PSMSweep).
//
// Per covered cell, with the exact sphere-box overlaps of src/geometry
// (summed over a sphere's periodic images, then over the spheres in sphere
// order, capped at 1):
//     eps_n = min(1, eps_sum),  B_n = partialWeight(weighting, eps_n, tau)
// (Noble and Torczynski's weighting unless setWeighting chose another; tau is
// the lattice's, TRT's tau+)
// and per sphere p touching it one share: B_n eps_p / eps_sum, the rigid-body
// velocity u_s,p = v_p + w_p x (x_n - X_p) at the cell centre and the lever
// x_n - X_p (nearest periodic image), in lattice units.
//
// Storage: a slot per covered cell (slotOf(cell), -1 for none). A slot's
// touches (cell, sphere, fraction) lie together in one bucket, sphere-major in
// sphere order, in room that may exceed them; its shares take the same
// places. update() is incremental (setIncremental): with the same number of
// spheres as before, only the cells of the spheres that changed are worked
// out again, a slot that outgrows its room moving to the end of the bucket;
// many changes, or too much room left behind, make it a full rebuild. Either
// way the numbers are bit for bit those of a full update (a cell's numbers
// depend only on the spheres touching it, summed in sphere order).
#pragma once

#include "lbm/fluidLattice.h"
#include "lbm/units.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace fines::lbm
{

//- A sphere as the immersed boundary sees it (SI)
struct ImmersedSphere
{
    //- Centre [m], any periodic image
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    //- Velocity [m/s] and angular velocity [rad/s]
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();
    //- Radius [m]
    double radius = 0.0;
};

//- Noble and Torczynski's weighting of a cell of solid fraction eps
inline double noblePartialWeight(double eps, double tau)
{
    const double t = tau - 0.5;
    return eps * t / ((1.0 - eps) + t);
}

//- The weighting B_n of the partially saturated cells
enum class PartialWeighting
{
    //- Noble and Torczynski 1998 (the paper's eq (20)): noblePartialWeight
    nobleTorczynski,
    //- fixedPermeabilityWeight: the partial cell's permeability fixed in
    //  cells^2 whatever tau
    fixedPermeability,
    //- nobleTorczynskiTau1Weight: the permeability Noble and Torczynski's
    //  weighting gives at tau 1, held at every tau
    nobleTorczynskiTau1
};

//- The scale s of fixedPermeabilityWeight, measured: with TRT (Lambda 3/16)
//  the Zick & Homsy drag at 8 cells per diameter, phi 0.027-0.216, tau
//  0.6-1.5, is within 2% at tau 0.6 and 4.6% at 1 and 1.5 with s = 1.6; its
//  largest error is 4.8, 4.2, 4.6, 5.9 and 7.4% with s = 1.4, 1.5, 1.6, 1.8
//  and 2 (lbmReference/README.md)
inline constexpr double fixedPermeabilityScale = 1.6;

//- A weighting that holds the partial cell's permeability fixed in cells^2
//  as tau changes. The solid term of eq (20) takes the momentum B rho (u - u_s)
//  from the cell per step (bounce-back of the non-equilibrium part), a Darcy
//  friction of a medium of permeability k = nu/B (lattice units). For k not to
//  depend on tau, B must grow as nu = (tau - 1/2)/3:
//      B = min(1, s eps (tau - 1/2)/(1 - eps))   (k = (1 - eps)/(3 s eps))
//  Noble and Torczynski's weighting has this limit as tau -> 1/2 with s = 1,
//  but its k grows with tau (k = ((1 - eps) + (tau - 1/2))/(3 eps)): the
//  partial cells leak more as tau rises, and the sphere shrinks.
inline double fixedPermeabilityWeight(double eps, double tau)
{
    if (!(eps < 1.0)) return 1.0;
    return std::min(1.0, fixedPermeabilityScale * eps * (tau - 0.5) / (1.0 - eps));
}

//- Noble and Torczynski's partial cells at tau 1, the same at every tau
//  under TRT. A partial cell of weight B under TRT with the bounce-back
//  operator is a TRT cell of its own: its symmetric non-equilibrium part
//  relaxes at (1 - B) omega+, its antisymmetric one at (1 - B) omega- + 2 B
//  (the operator reverses it), it loses the momentum B rho (u - u_s) per step
//  and takes (1 - B) of the body force. A steady Stokes flow is the same at
//  every tau when every cell keeps its Lambda and its viscous, friction and
//  force terms scale alike (Ginzburg's TRT invariance; t^2 in lattice units).
//  So, with B1 Noble and Torczynski's weight at tau 1 and t = tau - 1/2:
//      D = B/(1 - B/2) = 2 t B1/(1 - B1/2)     (the friction of the mid-step
//                                               velocity; the weight below)
//      tau+_cell - 1/2 = (tau+_1 - 1/2) t/(1/2)    (nobleTorczynskiTau1Rates)
//      tau-_cell - 1/2 = (tau-_1 - 1/2) (1/2)/t
//      body force term: (1 - B1) times the bulk's  (SolidCell::forceShare)
//  with tau+_1, tau-_1 the cell's effective relaxation times at tau 1; a
//  fully covered cell too (no symmetric relaxation, the antisymmetric part
//  reversed, B = 4 t/(1 + 2 t)). At tau 1 this is Noble and Torczynski's cell
//  exactly, so everything calibrated there (the near-contact cut-offs)
//  holds, and a sub-cell gap stays as open as it is there (the
//  fixed-permeability weighting closes it). Above tau 1, B exceeds 1 near
//  eps = 1 (4/3 fully covered at tau 1.5): the cell's momentum relative to
//  the sphere then relaxes by the factor 1 - B, inside (-1, 1) for every
//  B = D/(1 + D/2) < 2, and the fluid part's rates come out negative; capped
//  at 1, those cells would turn solid and close a sub-cell gap. Each part is
//  needed: the weight alone moves the drag the other way
//  (lbmReference/README.md).
inline double nobleTorczynskiTau1Weight(double eps, double tau)
{
    const double B1 = noblePartialWeight(std::min(eps, 1.0), 1.0);
    if (tau == 1.0) return B1;
    const double D = 2.0 * (tau - 0.5) * B1 / (1.0 - 0.5 * B1);
    return D / (1.0 + 0.5 * D);
}

//- The rates the fluid part (1 - B) of a nobleTorczynskiTau1 cell collides
//  with under TRT, so that its effective rates are those above (magic: the
//  bulk's Lambda); the bulk's rates where B = 1 and the fluid part has no
//  weight
inline RelaxationRates nobleTorczynskiTau1Rates(double eps, double tau, double magic)
{
    const double B = nobleTorczynskiTau1Weight(eps, tau);
    if (B == 1.0) return {1.0 / tau, trtOmegaMinus(tau, magic)};
    const double t = tau - 0.5;
    const double B1 = noblePartialWeight(std::min(eps, 1.0), 1.0);
    const double tauPlus1 = 1.0 / (1.0 - B1);
    const double tauMinus1 = 1.0 / ((1.0 - B1) * trtOmegaMinus(1.0, magic) + 2.0 * B1);
    const double tauPlus = 0.5 + (tauPlus1 - 0.5) * t / 0.5;
    const double tauMinus = 0.5 + (tauMinus1 - 0.5) * 0.5 / t;
    return {1.0 / tauPlus / (1.0 - B), (1.0 / tauMinus - 2.0 * B) / (1.0 - B)};
}

inline double partialWeight(PartialWeighting w, double eps, double tau)
{
    switch (w)
    {
    case PartialWeighting::fixedPermeability:
        return fixedPermeabilityWeight(eps, tau);
    case PartialWeighting::nobleTorczynskiTau1:
        return nobleTorczynskiTau1Weight(eps, tau);
    default:
        return noblePartialWeight(eps, tau);
    }
}

namespace detail
{

//- One particle's part of a marked cell
struct SolidShare
{
    int particle = 0;
    //- B_n eps_p / eps_sum
    double weight = 0.0;
    //- Rigid-body velocity at the cell centre (lattice units)
    double us[3] = {0.0, 0.0, 0.0};
    //- x_n - X_p, nearest image (lattice units)
    double lever[3] = {0.0, 0.0, 0.0};
};

//- What the policy needs of a marked cell: B_n and its shares
//  (share(first) ... share(first + count - 1))
struct SolidCell
{
    double B = 0.0;
    int first = 0;
    int count = 0;
    //- Whether the fluid part collides with rates of its own
    //  (nobleTorczynskiTau1Rates), those rates, and the share of the body
    //  force's term the cell takes (1 - B at tau 1)
    bool ownRates = false;
    RelaxationRates rates;
    double forceShare = 0.0;
};

} // namespace detail

class SolidCells
{
  public:
    //- The cells of the lattice; origin: SI position of its lower corner
    SolidCells(FluidLattice& lattice, const LatticeUnits& units, const Eigen::Vector3d& origin);

    //- Fractions, weights, shares and marks from the spheres (SI), replacing
    //  the old ones. Throws std::invalid_argument on a radius <= 0 or a
    //  centre that is not finite.
    void update(const std::vector<ImmersedSphere>& spheres);

    //- The weighting B_n (Noble and Torczynski's by default), from the
    //  lattice's tau (TRT's tau+); the next update is a full one
    void setWeighting(PartialWeighting w)
    {
        weighting_ = w;
        built_ = false;
    }
    PartialWeighting weighting() const { return weighting_; }

    void setIncremental(bool on) { incremental_ = on; }
    bool incremental() const { return incremental_; }
    //- Updates that were full ones, and the cells the last update worked out
    std::size_t fullUpdates() const { return fullUpdates_; }
    std::size_t cellsRecomputed() const { return cellsRecomputed_; }

    //- The slot of lattice cell n (Domain::index), -1 when no sphere covers it
    std::int32_t slotOf(std::int64_t n) const { return slot_[std::size_t(n)]; }
    const detail::SolidCell& cell(std::int32_t slot) const { return cells_[std::size_t(slot)]; }
    const detail::SolidShare& share(int k) const { return shares_[std::size_t(k)]; }
    //- eps of a slot
    double solidFraction(std::int32_t slot) const { return eps_[std::size_t(slot)]; }

    //- Sum of eps and of B_n over the covered cells
    double totalSolidFraction() const;
    double totalWeight() const;
    //- Sum over the covered cells of the share of the body force each takes
    //  (1 - B_n, or forceShare with rates of its own)
    double totalForceShare() const;
    //- Covered (marked) cells, and the spheres of the last update
    std::size_t cellCount() const { return cells_.size(); }
    std::size_t sphereCount() const { return nSpheres_; }

  private:
    //- A touch of a cell by a sphere (one periodic image)
    struct Touch
    {
        std::int64_t cell;
        int particle;
        double fraction;
    };

    //- Per sphere: the cells it covered at the last update, with their
    //  fractions. A sphere that has not moved (a fixed bed particle) reuses
    //  them: the overlaps are most of an update's cost, and reuse is exact
    //  (the same centre and radius give the same numbers).
    struct CoveredCells
    {
        Eigen::Vector3d centre = Eigen::Vector3d::Constant(std::nan(""));
        double radius = 0.0;
        //- For the shares' rigid-body velocities: a sphere whose velocity
        //  changed re-does its cells' shares
        Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
        Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();
        std::vector<std::pair<std::int64_t, double>> cells;

        //- Whether these cells were covered for sphere s as it is now
        bool coveredFor(const ImmersedSphere& s) const
        {
            return centre == s.centre && radius == s.radius && velocity == s.velocity
                   && angularVelocity == s.angularVelocity;
        }
    };

    // ---- The full update
    void rebuild(const std::vector<ImmersedSphere>& spheres);
    //- Every slot dropped and every mark of the lattice cleared
    void forgetSlots();
    //- A slot per covered cell in the order first touched, its touches counted
    void countTouches();
    //- The touches bucketed by slot, sphere-major within a slot
    void bucketTouches();

    // ---- The incremental update
    //- The spheres that changed into movedSpheres_ (and changed_); returns
    //  the touches they held
    std::size_t findMoved(const std::vector<ImmersedSphere>& spheres);
    //- The cells the moved spheres covered and cover now into dirtyCells_
    //  (sorted), their new touches into changedTouches_ (by cell)
    void collectDirtyCells(const std::vector<ImmersedSphere>& spheres);
    //- One dirty cell worked out anew from changedTouches_ from ct on;
    //  returns where the next cell's touches start
    std::size_t updateDirtyCell(std::int64_t cell, std::size_t ct,
                                const std::vector<ImmersedSphere>& spheres);
    //- The kept touches of a cell's slot and its new ones, merged by sphere
    //  into merged_; returns the end of the cell's new touches
    std::size_t mergeTouches(std::int32_t slot, std::int64_t cell, std::size_t ct);

    // ---- Both
    //- Overlaps anew for the spheres listed in movedSpheres_
    void coverMoved(const std::vector<ImmersedSphere>& spheres);
    //- eps, B_n and the shares of slot k from its touches in the bucket
    void computeSlot(std::size_t k, const std::vector<ImmersedSphere>& spheres);

    // ---- The slot allocator
    //- A new slot for a cell (marked), and the removal of an empty one
    std::size_t addSlot(std::int64_t cell);
    void removeSlot(std::size_t k);
    //- merged_ as slot k's touches, moved to the end of the bucket if they
    //  outgrow its room
    void placeTouches(std::size_t k);

    FluidLattice& lattice_;
    LatticeUnits units_;
    Eigen::Vector3d origin_;
    PartialWeighting weighting_ = PartialWeighting::nobleTorczynski;

    std::size_t nSpheres_ = 0;
    //- Per lattice cell: its slot, -1 when not covered
    std::vector<std::int32_t> slot_;
    //- Per slot: the cell index, eps, B_n with its shares' place, the
    //  touches held and the room for them
    std::vector<std::int64_t> cellIndex_;
    std::vector<double> eps_;
    std::vector<detail::SolidCell> cells_;
    std::vector<int> slotCount_, slotCapacity_;
    //- The bucket of touches, and the shares in the same places
    std::vector<Touch> touches_;
    std::vector<detail::SolidShare> shares_;
    //- Room in the bucket left behind by slots that moved or went
    std::size_t garbage_ = 0;

    std::vector<CoveredCells> covered_;

    bool incremental_ = true;
    //- Whether the slots describe the spheres of the last update
    bool built_ = false;
    std::size_t fullUpdates_ = 0, cellsRecomputed_ = 0;

    //- Scratch of update(), kept to spare the allocations
    std::vector<std::size_t> movedSpheres_;
    std::vector<int> slotFirst_, slotFill_;
    std::vector<std::uint8_t> changed_;
    std::vector<std::uint32_t> stamp_;
    std::uint32_t epoch_ = 0;
    std::vector<std::int64_t> dirtyCells_;
    std::vector<Touch> changedTouches_, merged_;
};

} // namespace fines::lbm
