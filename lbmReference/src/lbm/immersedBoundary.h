// The immersed moving boundary of Noble and Torczynski (partially saturated
// cells) for spheres: the paper's eqs (20)-(22), as a policy of the marked-cell
// hook (markedCells.h), so that the fluid's fused sweep is not changed for it.
//
// References:
//     the project paper, section 3.3, eqs (20)-(22);
//     Noble, D. R., Torczynski, J. R., 1998. A lattice-Boltzmann method for
//     partially saturated computational cells. Int. J. Mod. Phys. C 9,
//     1189-1201 (the weighting B_n and the bounce-back of the non-equilibrium
//     part);
//     Holdych, D. J., 2003. Lattice Boltzmann methods for diffuse and mobile
//     interfaces. PhD thesis, University of Illinois, and Owen, D. R. J.,
//     Leonardi, C. R., Feng, Y. T., 2011. An efficient framework for
//     fluid-structure interaction using the lattice Boltzmann method and
//     immersed moving boundaries. Int. J. Numer. Meth. Eng. 87, 66-95, eqs
//     (28)-(29) (the superposition operator; waLBerla's PSMSweep names it so).
//
// Per cell n, with eps_n its solid fraction (the exact sphere-box overlap of
// src/geometry, summed over the particles touching it, capped at 1) and
// omega = 1/tau, all in lattice units:
//     B_n = eps_n (tau - 1/2) / ((1 - eps_n) + (tau - 1/2))          (N&T 1998)
//     f_i* = f_i - (1 - B_n) omega (f_i - f_i^eq(rho, u)) + (1 - B_n) S_i
//            + B_n Omega^s_i                                        (20)
// with S_i Guo's forcing term when the lattice has a body force (collision.h)
// and rho, u the cell's density and velocity as the sweep hands them
// (markedCells.h, with Guo's half-force shift). The solid collision operator,
// chosen by SolidCollision (a template parameter of the policy, so the choice
// is made once per sweep), for the rigid-body velocity u_s at the cell centre:
//     bounceBackNonEquilibrium:
//         Omega^s_i = f_{-i} - f_i + f_i^eq(rho, u_s) - f_{-i}^eq(rho, u)
//     superposition:
//         Omega^s_i = f_i^eq(rho, u_s) - f_i + (1 - omega)(f_i - f_i^eq(rho, u))
// Both conserve mass (sum_i Omega^s_i = 0).
//
// With the TRT collision (collision.h; the lattice's setCollision) the fluid
// part is (1 - B_n) times the TRT update of both parities with its split
// Guo term, B_n is taken from tau+ = tau (as TCLB's d3q27_PSM and waLBerla's
// lbmpy PSM take it), and the superposition operator's (1 - omega)(f_i -
// f_i^eq) becomes TRT's relaxed non-equilibrium part: its symmetric part times
// (1 - omega+), its antisymmetric part times (1 - omega-). The weighting itself
// is Noble and Torczynski's, the fixed-permeability one, or Noble and
// Torczynski's tau-1 cells, which with the bounce-back operator also give the
// fluid part rates of its own and the body force's tau-1 share (solidCells.h,
// setWeighting). With several particles p in one
// cell, each with its share eps_p of the cell (sum_p eps_p = eps_sum),
//     B_n Omega^s_i = sum_p B_n (eps_p / eps_sum) Omega^s_i(u_s,p)
// (eps_sum = eps_n unless the cap at 1 applied), and
//     u_s,p = v_p + w_p x (x_n - X_p)
// with x_n - X_p the nearest periodic image.
//
// Force and torque on particle p, eqs (21)-(22). The fluid of cell n gains
// the momentum sum_i B_n (eps_p/eps_sum) Omega^s_i c_i per step from particle
// p; the particle receives the opposite (a fixed sphere in a flow feels a drag
// along the flow, tests/lbm/testImmersedBoundary.cpp checks it):
//     F_p = - sum_n B_n (eps_p/eps_sum) sum_i Omega^s_i c_i             (21)
//     T_p = - sum_n (x_n - X_p) x B_n (eps_p/eps_sum) sum_i Omega^s_i c_i (22)
// (the paper's eqs (21), (22) state the fluid's side). They are the force and
// torque of one time step, accumulated during the sweep in per-thread
// accumulators and reduced after it, and returned in SI (N, N m).
//
// The cells each sphere covers, their solid fractions, weights and shares are
// kept by SolidCells (solidCells.h); this class is the sweep's side: the
// policy, the force and torque accumulators and their reduction.
//
// Use:
//     FluidLattice lattice(domain, units.tau);
//     ImmersedBoundary ib(lattice, units, SolidCollision::bounceBackNonEquilibrium);
//     for each step:
//         ib.update(spheres);       // or ib.update(demParticles)
//         ib.step();                // lattice.step(policy), then the reduction
//         ib.forces(), ib.torques() // SI, per sphere, for the DEM's externalForce
// ib.step() is
//     auto p = ib.policy<SolidCollision::...>(); lattice.step(p); ib.reduce();
// (policy() zeroes the accumulators); all three are public for a caller that
// drives the sweep itself.
//
// Accuracy (tests/lbm/testImmersedBoundary.cpp, Zick & Homsy's periodic
// array; table in lbmReference/README.md): with Noble and Torczynski's
// weighting the sphere is hydrodynamically smaller than its radius by an
// amount that grows with tau. At 8 cells per diameter the bounce-back operator
// is within 4% of the drag up to solid fraction 0.216 at tau = 0.55, but low
// by 11-29% at tau = 1; the superposition operator is lower still; TRT with
// this weighting is no better. TRT with the fixed-permeability weighting holds
// the drag nearly independent of tau (README).
//
// Geometry: lattice cell (ix, iy, iz) is the box origin + [ix, ix+1] dx (etc.)
// with its node at the centre (domain.h); origin is the SI position of the
// lattice's lower corner (a constructor argument, zero by default). Periodic
// axes of the Domain are periodic for the spheres too (positions need no
// wrapping); on a wall axis the part of a sphere beyond the box is lost.
#pragma once

#include "lbm/collision.h"
#include "lbm/d3q15.h"
#include "lbm/fluidLattice.h"
#include "lbm/markedCells.h"
#include "lbm/solidCells.h"
#include "lbm/units.h"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fines::dem
{
struct Particles;
}

namespace fines::lbm
{

enum class SolidCollision
{
    //- Noble and Torczynski 1998: bounce-back of the non-equilibrium part
    bounceBackNonEquilibrium,
    //- Holdych 2003 / Owen et al. 2011: superposition
    superposition
};

class ImmersedBoundary
{
  public:
    //- The immersed boundary of the lattice; units must have the lattice's tau.
    //  origin: SI position of the lattice's lower corner. Throws
    //  std::invalid_argument when units.tau differs from the lattice's.
    ImmersedBoundary(FluidLattice& lattice, const LatticeUnits& units,
                     SolidCollision collision = SolidCollision::bounceBackNonEquilibrium,
                     const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());

    //- Solid fractions, marks and rigid-body velocities from the spheres (SI).
    //  Replaces the old marks. Throws std::invalid_argument on a radius <= 0.
    //  Incremental (the default, setIncremental): with the same number of
    //  spheres as the last update, only the cells of the spheres that changed
    //  (centre, radius, velocity or angular velocity; where they were and
    //  where they are) are worked out again, the others keep theirs; the
    //  result is bit-for-bit that of a full update (a cell's numbers depend
    //  only on the spheres touching it, summed in sphere order either way).
    //  A full update clears every mark of the lattice.
    void update(const std::vector<ImmersedSphere>& spheres);
    //- The same from the DEM's particles (unwrapped positions are not needed)
    void update(const dem::Particles& particles);

    //- Incremental updates on (default) or every update a full one (for
    //  comparison: the benchmark and the bit-for-bit test)
    //- The weighting B_n (solidCells.h): Noble and Torczynski's by default;
    //  the next update is a full one
    void setWeighting(PartialWeighting w) { solid_.setWeighting(w); }
    PartialWeighting weighting() const { return solid_.weighting(); }
    void setIncremental(bool on) { solid_.setIncremental(on); }
    bool incremental() const { return solid_.incremental(); }
    //- The marked cells in batches where the solid operator allows it
    //  (Policy::batched; the default) or all one by one (for comparison: the
    //  benchmark and the bit-for-bit test); the same numbers either way
    void setBatchedCells(bool on) { batchedCells_ = on; }
    bool batchedCells() const { return batchedCells_; }
    //- Updates since construction that were full ones, and the cells the
    //  last update worked out (all marked cells for a full one)
    std::size_t fullUpdates() const { return solid_.fullUpdates(); }
    std::size_t cellsRecomputed() const { return solid_.cellsRecomputed(); }

    //- One lattice step with the immersed boundary, then reduce()
    void step();
    //- The lattice step alone (step() without reduce())
    void sweep();

    //- The policy of the marked cells (markedCells.h) for lattice.step(); call
    //  reduce() after the step
    template<SolidCollision S>
    class Policy;
    template<SolidCollision S>
    Policy<S> policy();
    //- Sums the per-thread force and torque accumulators of the last step
    void reduce();

    //- Force [N] and torque [N m] on each sphere in the last step, eqs (21), (22)
    const std::vector<Eigen::Vector3d>& forces() const { return forces_; }
    const std::vector<Eigen::Vector3d>& torques() const { return torques_; }
    //- The same in lattice units (momentum per step)
    const std::vector<Eigen::Vector3d>& latticeForces() const { return latticeForces_; }
    const std::vector<Eigen::Vector3d>& latticeTorques() const { return latticeTorques_; }

    //- Solid fraction eps and weight B_n of a cell (0 for an unmarked cell)
    double solidFraction(int ix, int iy, int iz) const;
    double weight(int ix, int iy, int iz) const;
    //- Sum of eps over the cells (solid volume in cells)
    double totalSolidFraction() const { return solid_.totalSolidFraction(); }
    //- Sum of B_n over the cells
    double totalWeight() const { return solid_.totalWeight(); }
    //- Sum over the covered cells of the body force's share each takes
    double totalForceShare() const { return solid_.totalForceShare(); }

    SolidCollision collision() const { return collision_; }
    std::size_t particleCount() const { return nParticles_; }
    //- Cells the spheres touch (marked cells, eps > 0)
    std::size_t cellCount() const { return solid_.cellCount(); }
    //- The cell bookkeeping: which cells each sphere covers, and how much
    const SolidCells& solidCells() const { return solid_; }

  private:
    //- Zeroes the per-thread accumulators (sized for omp_get_max_threads())
    void clearAccumulators();
    //- Forces zeroed and the accumulators sized after an update
    void finishUpdate(std::size_t nSpheres);
    //- The lattice step with the policy of S, batched or cell by cell
    template<SolidCollision S>
    void sweepWith();

    FluidLattice& lattice_;
    LatticeUnits units_;
    SolidCollision collision_;
    bool batchedCells_ = true;

    std::size_t nParticles_ = 0;
    SolidCells solid_;
    //- Scratch of update(dem::Particles), kept to spare the allocations
    std::vector<ImmersedSphere> sphereScratch_;

    //- Per thread: 6 doubles per particle (force, torque), padded
    int threads_ = 1;
    std::size_t threadStride_ = 0;
    std::vector<double> accumulators_;

    std::vector<Eigen::Vector3d> latticeForces_, latticeTorques_, forces_, torques_;
};

// ---- The policy -----------------------------------------------------------------

template<SolidCollision S>
class ImmersedBoundary::Policy
{
  public:
    explicit Policy(ImmersedBoundary& ib) : ib_(ib) {}

    void operator()(const MarkedCell& cell, double (&fPost)[d3q15::q]) const
    {
        using namespace d3q15;
        const SolidCells& solid = ib_.solid_;
        const std::int32_t slot = solid.slotOf(cell.index);
        // Fluid part: (1 - B) times the bulk's update (BGK or TRT) with Guo's
        // term, or with the cell's own rates (nobleTorczynskiTau1)
        double fluidPost[q];
        if (slot < 0)
        {
            collideMarked(cell, fPost);
            return;
        }
        const detail::SolidCell& sc = solid.cell(slot);
        const double fluid = 1.0 - sc.B;
        if (sc.ownRates && S == SolidCollision::bounceBackNonEquilibrium)
        {
            const MarkedCell bare = unforced(cell);
            collideOwnRates(bare, sc.rates, fluidPost);
            for (int i = 0; i < q; ++i) fPost[i] = cell.f[i] + fluid * (fluidPost[i] - cell.f[i]);
            if (cell.forced) addForceTerm(cell, bare, sc.forceShare, fPost);
        }
        else if (fluid == 0.0)
        {
            // A fully covered cell: its fluid part has no weight, and
            // f + 0 (f* - f) is f, bit for bit, without the collision
            for (int i = 0; i < q; ++i) fPost[i] = cell.f[i];
        }
        else
        {
            collideMarked(cell, fluidPost);
            for (int i = 0; i < q; ++i) fPost[i] = cell.f[i] + fluid * (fluidPost[i] - cell.f[i]);
        }

        double feqU[q];
        equilibrium(cell.rho, cell.u, feqU);
        // Superposition: the fluid's non-equilibrium part after its collision
        double neqPost[q];
        if constexpr (S == SolidCollision::superposition)
        {
            const RelaxationRates rates{cell.omega, cell.omegaMinus};
            if (cell.trt) relaxedNonEquilibrium<Trt>(cell.f, feqU, rates, neqPost);
            else relaxedNonEquilibrium<Bgk>(cell.f, feqU, rates, neqPost);
        }
        double* acc = threadAccumulators();
        for (int k = 0; k < sc.count; ++k)
        {
            const detail::SolidShare& s = solid.share(sc.first + k);
            double feqS[q];
            equilibrium(cell.rho, s.us, feqS);
            double d[q];
            for (int i = 0; i < q; ++i)
            {
                d[i] = s.weight * solidOperator(cell.f, feqU, feqS, neqPost, i);
                fPost[i] += d[i];
            }
            const double m[3] = {momentum<0>(d), momentum<1>(d), momentum<2>(d)};
            accumulate(acc, s, m);
        }
    }

    //- The bounce-back operator's cells in batches. The superposition
    //  operator's stay cell by cell: batched, GCC 12 at -O3 gave some of its
    //  populations another last bit than operator() (not at -O2), and it is
    //  not the operator a moving contact wants
    static constexpr bool batched = S == SolidCollision::bounceBackNonEquilibrium;

    //- A batch of marked cells (markedCells.h). The cells with one sphere's
    //  share and the bulk's rates, the most, run vectorised across the
    //  lanes, the others one by one through operator(). A lane's numbers are
    //  those of operator(): the same operations in the same order. The
    //  forces are summed in the order of the lanes.
    template<class Collision, bool withForce>
    void batch(const MarkedBatch& b, MarkedBatchPost& post) const
    {
        static_assert(batched, "the sweep batches the bounce-back operator only");
        constexpr int width = MarkedBatch::width;
        LaneShares lanes;
        lanes.gather(ib_.solid_, b);
        alignas(64) double m[3][width];
        const RelaxationRates rates{b.omega, b.omegaMinus};
#pragma omp simd
        for (int k = 0; k < width; ++k)
            batchLane<Collision, withForce>(b, lanes, rates, k, post, m);
        double* acc = threadAccumulators();
        for (int k = 0; k < b.count; ++k)
        {
            if (lanes.share[k] >= 0)
            {
                const double mk[3] = {m[0][k], m[1][k], m[2][k]};
                accumulate(acc, ib_.solid_.share(lanes.share[k]), mk);
                continue;
            }
            double one[d3q15::q];
            (*this)(b.cell(k), one);
            for (int i = 0; i < d3q15::q; ++i) post.f[i][k] = one[i];
        }
    }

  private:
    //- Per lane of a batch: the share it runs vectorised with (-1: one by
    //  one), its fluid part 1 - B, the share's weight and rigid-body velocity
    struct LaneShares
    {
        static constexpr int width = MarkedBatch::width;
        int share[width];
        alignas(64) double fluid[width];
        alignas(64) double weight[width];
        alignas(64) double us[3][width];

        void gather(const SolidCells& solid, const MarkedBatch& b)
        {
            for (int k = 0; k < width; ++k)
            {
                share[k] = -1;
                fluid[k] = 1.0;
                weight[k] = 0.0;
                us[0][k] = us[1][k] = us[2][k] = 0.0;
                if (k >= b.count) continue;
                const std::int32_t slot = solid.slotOf(b.index[k]);
                if (slot < 0) continue;
                const detail::SolidCell& sc = solid.cell(slot);
                if (sc.count != 1 || sc.ownRates) continue;
                const detail::SolidShare& sh = solid.share(sc.first);
                share[k] = sc.first;
                fluid[k] = 1.0 - sc.B;
                weight[k] = sh.weight;
                for (int a = 0; a < 3; ++a) us[a][k] = sh.us[a];
            }
        }
    };

    //- Lane k of a batch, as operator() works a cell with one share: its
    //  post-collision populations into post, the momentum its share gives
    //  the fluid into m (the bounce-back operator, see batched)
    template<class Collision, bool withForce>
    FINES_LBM_KERNEL static void
    batchLane(const MarkedBatch& b, const LaneShares& lanes, const RelaxationRates& rates, int k,
              MarkedBatchPost& post, double (&m)[3][MarkedBatch::width])
    {
        using namespace d3q15;
        double f[q];
#pragma GCC unroll 15
        for (int i = 0; i < q; ++i) f[i] = b.f[i][k];
        const double rho = b.rho[k];
        const double j[3] = {b.j[0][k], b.j[1][k], b.j[2][k]};
        const double F[3] = {b.F[0][k], b.F[1][k], b.F[2][k]};
        const double u[3] = {b.u[0][k], b.u[1][k], b.u[2][k]};
        const double fluid = lanes.fluid[k];
        double fluidPost[q];
        collide<Collision, withForce>(f, rho, j, F, rates, fluidPost);
        // A fully covered cell (fluid 0) gets f + 0 (f* - f), which is f bit
        // for bit, as operator() gives it; no branch, so the lanes vectorise
        double out[q];
#pragma GCC unroll 15
        for (int i = 0; i < q; ++i) out[i] = f[i] + fluid * (fluidPost[i] - f[i]);
        double feqU[q];
        equilibrium(rho, u, feqU);
        const double us[3] = {lanes.us[0][k], lanes.us[1][k], lanes.us[2][k]};
        double feqS[q];
        equilibrium(rho, us, feqS);
        double d[q];
#pragma GCC unroll 15
        for (int i = 0; i < q; ++i)
        {
            d[i] = lanes.weight[k] * bounceBackOperator(f, feqU, feqS, i);
            out[i] += d[i];
        }
        m[0][k] = momentum<0>(d);
        m[1][k] = momentum<1>(d);
        m[2][k] = momentum<2>(d);
#pragma GCC unroll 15
        for (int i = 0; i < q; ++i) post.f[i][k] = out[i];
    }

    //- Omega^s_i of eq (20) for the operator S (the top of this file)
    FINES_LBM_KERNEL static double solidOperator(const double (&f)[d3q15::q],
                                                 const double (&feqU)[d3q15::q],
                                                 const double (&feqS)[d3q15::q],
                                                 const double (&neqPost)[d3q15::q], int i)
    {
        if constexpr (S == SolidCollision::bounceBackNonEquilibrium)
            return bounceBackOperator(f, feqU, feqS, i);
        else return feqS[i] - f[i] + neqPost[i];
    }

    //- Noble and Torczynski's Omega^s_i: the non-equilibrium part bounced back
    FINES_LBM_KERNEL static double bounceBackOperator(const double (&f)[d3q15::q],
                                                      const double (&feqU)[d3q15::q],
                                                      const double (&feqS)[d3q15::q], int i)
    {
        const int o = d3q15::opposite[i];
        return f[o] - f[i] + feqS[i] - feqU[o];
    }

    //- This thread's force and torque accumulators
    double* threadAccumulators() const
    {
#ifdef _OPENMP
        const int thread = omp_get_thread_num();
#else
        const int thread = 0;
#endif
        return ib_.accumulators_.data() + std::size_t(thread) * ib_.threadStride_;
    }

    //- The particle of share s receives the opposite of the momentum m its
    //  share gave the fluid, and its torque about the centre
    static void accumulate(double* acc, const detail::SolidShare& s, const double (&m)[3])
    {
        double* a = acc + 6 * std::size_t(s.particle);
        a[0] -= m[0];
        a[1] -= m[1];
        a[2] -= m[2];
        a[3] -= s.lever[1] * m[2] - s.lever[2] * m[1];
        a[4] -= s.lever[2] * m[0] - s.lever[0] * m[2];
        a[5] -= s.lever[0] * m[1] - s.lever[1] * m[0];
    }

    //- sum_i d_i c_ia, added in the order of i as d_i c_ia would be, its
    //  zero terms left out and its unit ones added or subtracted: the same
    //  bits (x + 0 is x, m + d (-1) is m - d) without the conversions and
    //  multiplications, and a shorter chain of dependent additions
    template<int a>
    FINES_LBM_KERNEL static double momentum(const double (&d)[d3q15::q])
    {
        double m = 0.0;
#pragma GCC unroll 15
        for (int i = 0; i < d3q15::q; ++i)
        {
            if (d3q15::c[i][a] > 0) m += d[i];
            else if (d3q15::c[i][a] < 0) m -= d[i];
        }
        return m;
    }

    //- The cell without the body force: unforced, its momentum without
    //  Guo's half-force shift (a collision of it conserves momentum)
    static MarkedCell unforced(const MarkedCell& cell)
    {
        MarkedCell bare = cell;
        bare.forced = false;
        if (!cell.forced) return bare;
        for (int k = 0; k < 3; ++k)
        {
            bare.j[k] = cell.j[k] - 0.5 * cell.F[k];
            bare.u[k] = bare.j[k] / cell.rho;
        }
        return bare;
    }

    //- The collision of an unforced cell with rates of its own
    static void collideOwnRates(const MarkedCell& bare, const RelaxationRates& rates,
                                double (&fPost)[d3q15::q])
    {
        MarkedCell own = bare;
        own.omega = rates.omega;
        own.omegaMinus = rates.omegaMinus;
        collideMarked(own, fPost);
    }

    //- share times the bulk's body-force term: its collision of the cell less
    //  that of the cell without the force, bare (the momentum F per step)
    static void addForceTerm(const MarkedCell& cell, const MarkedCell& bare, double share,
                             double (&fPost)[d3q15::q])
    {
        double withForce[d3q15::q], without[d3q15::q];
        collideMarked(cell, withForce);
        collideMarked(bare, without);
        for (int i = 0; i < d3q15::q; ++i) fPost[i] += share * (withForce[i] - without[i]);
    }

    //- The non-equilibrium part f_i - f_i^eq(rho, u) relaxed by the bulk's
    //  collision, without the force: (1 - omega)(f_i - f_i^eq) by BGK, each
    //  pair's symmetric part by (1 - omega+) and antisymmetric part by
    //  (1 - omega-) by TRT
    template<class Collision>
    FINES_LBM_KERNEL static void
    relaxedNonEquilibrium(const double (&f)[d3q15::q], const double (&feqU)[d3q15::q],
                          const RelaxationRates& rates, double (&neqPost)[d3q15::q])
    {
        using namespace d3q15;
        if constexpr (!std::is_same_v<Collision, Trt>)
        {
            for (int i = 0; i < q; ++i) neqPost[i] = (1.0 - rates.omega) * (f[i] - feqU[i]);
        }
        else
        {
            const double keepPlus = 1.0 - rates.omega, keepMinus = 1.0 - rates.omegaMinus;
            neqPost[0] = keepPlus * (f[0] - feqU[0]);
            for (int i = 1; i < q; i += 2)
            {
                const double a = f[i] - feqU[i], b = f[i + 1] - feqU[i + 1];
                const double plus = keepPlus * 0.5 * (a + b), minus = keepMinus * 0.5 * (a - b);
                neqPost[i] = plus + minus;
                neqPost[i + 1] = plus - minus;
            }
        }
    }

    ImmersedBoundary& ib_;
};

template<SolidCollision S>
ImmersedBoundary::Policy<S> ImmersedBoundary::policy()
{
    clearAccumulators();
    return Policy<S>(*this);
}

} // namespace fines::lbm
