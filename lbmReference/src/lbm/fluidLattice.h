// The fluid of the lattice Boltzmann reference: D3Q15 populations on a
// Domain, advanced by the BGK scheme of eq (15) (or, chosen by setCollision,
// the two-relaxation-time scheme of collision.h) with Guo's body force, all in
// lattice units (units.h converts from and to SI).
//
// Storage: structure of arrays, one plane of nx ny nz doubles per direction
// (plus padding), so that the sweep streams 15 planes in and 15 out with unit
// stride. Scheme (chosen at construction):
//     - aaPattern (default): one array, updated in place. Even steps read a
//       cell's populations and write the post-collision ones back into the
//       same cell, in the opposite slots; odd steps read from the neighbours
//       and write to the neighbours the same 15 locations they read. Every
//       cache line that is written has just been read, so a cell update moves
//       240 bytes (15 doubles in, 15 out) and no write costs a read for
//       ownership. Bailey, P., Myre, J., Walsh, S. D. C., Lilja, D. J.,
//       Saar, M. O., 2009. Accelerating lattice Boltzmann fluid flow
//       simulations using graphics processors. ICPP 2009, 550-557.
//     - twoArrays: the textbook pull scheme, reading array A and writing
//       array B, then swapping. Each write to B costs a read for ownership
//       (about 360 bytes per cell update); kept as the reference the AA
//       pattern is tested against and measured against.
// Both give the same bits.
//
// Boundaries: periodic, or halfway bounce-back walls (domain.h), built into
// the sweep's offsets. A moving wall (Domain::wallVelocity) adds Ladd's
// momentum term to the populations it bounces back,
//     f_j(x, t + 1) = f_i*(x, t) - 2 w_i rho c_i . u_w / c_s^2,  c_j = -c_i,
// c_i pointing into the wall, rho the cell's density: a pass over the cells
// next to moving walls after the sweep, so that the bulk sweep and every step
// with walls at rest stay as they are. Ladd, A. J. C., 1994. Numerical
// simulations of particulate suspensions via a discretized Boltzmann
// equation. Part 1. Theoretical foundation. J. Fluid Mech. 271, 285-309.
// Marked cells: see markedCells.h.
#pragma once

#include "lbm/d3q15.h"
#include "lbm/domain.h"
#include "lbm/markedCells.h"
#include "lbm/sweep.h"

#include <array>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <utility>
#include <vector>

namespace fines::lbm
{

enum class Scheme
{
    aaPattern,
    twoArrays
};

//- Density and velocity of a cell (lattice units)
struct CellState
{
    double rho = 1.0;
    std::array<double, 3> u{0.0, 0.0, 0.0};
};

//- Density and velocity fields, cell by cell in Domain::index order
struct MacroscopicFields
{
    std::vector<double> rho;
    std::vector<std::array<double, 3>> u;
};

class FluidLattice
{
  public:
    //- A fluid at rest with density 1; tau the relaxation time of eq (15)
    FluidLattice(const Domain& domain, double tau, Scheme scheme = Scheme::aaPattern);
    ~FluidLattice();
    FluidLattice(const FluidLattice&) = delete;
    FluidLattice& operator=(const FluidLattice&) = delete;

    const Domain& domain() const { return domain_; }
    double tau() const { return 1.0 / omega_; }
    double omega() const { return omega_; }

    // ---- Collision (collision.h) ----------------------------------------

    //- BGK (the default) or TRT with the magic parameter Lambda (> 0, finite;
    //  throws std::invalid_argument otherwise): omega- = trtOmegaMinus(tau,
    //  Lambda). Not state: the owner sets it, as the force.
    void setCollision(CollisionKind kind, double magic = trtMagicDefault);
    CollisionKind collision() const { return collision_; }
    //- Lambda of TRT (the default 3/16 under BGK)
    double magic() const { return magic_; }
    //- TRT's omega- (omega under BGK)
    double omegaMinus() const { return collision_ == CollisionKind::trt ? omegaMinus_ : omega_; }
    Scheme scheme() const { return scheme_; }
    //- Number of steps taken
    std::int64_t time() const { return time_; }

    // ---- Body force (lattice units) -------------------------------------

    //- A uniform force density F (e.g. a pressure gradient -dp/dx)
    void setForceDensity(const std::array<double, 3>& F);
    //- A uniform acceleration g: force density rho g
    void setAcceleration(const std::array<double, 3>& g);
    void clearForce();

    // ---- State ------------------------------------------------------------

    //- Every cell at equilibrium with the given density and velocity; the
    //  velocity is the physical one of eq (17) with the half-force shift
    void initialise(const std::function<CellState(int ix, int iy, int iz)>& state);
    void initialiseUniform(double rho, const std::array<double, 3>& u);

    //- The populations f_i(x, t) of a cell (streamed in, before collision)
    std::array<double, d3q15::q> populations(int ix, int iy, int iz) const;
    void setPopulations(int ix, int iy, int iz, const std::array<double, d3q15::q>& f);

    //- The whole state for a restart: the populations of every cell (as
    //  populations() gives them, so that either scheme and either AA parity
    //  reads them back) and the step count, in a versioned binary block
    //  (binaryState.h). The body force and the marks are not state: the owner
    //  sets the force, the immersed boundary the marks.
    void writeState(std::ostream& out) const;
    //- Reads what writeState wrote. Throws std::runtime_error when the block
    //  is not a lattice state, ends early, or was written for another domain
    //  (cells, boundaries), another tau or another collision (BGK, or TRT
    //  with another Lambda); the lattice is unchanged then.
    //  Restored, the lattice continues bit for bit as the one that wrote it.
    void readState(std::istream& in);

    //- A copy of the state in memory, the populations as they lie in
    //  storage: a quick snapshot (one copy of the arrays, no reordering) of
    //  a state to come back to, e.g. the last good state of a run. Not a
    //  file format (writeState is).
    struct Snapshot
    {
        std::int64_t time = -1;
        std::vector<double> populations;
    };
    void save(Snapshot& snapshot) const;
    //- Back to a snapshot of this lattice; throws std::invalid_argument for
    //  an empty one or one of another size
    void restore(const Snapshot& snapshot);

    //- Density and velocity of a cell, eqs (16), (17) with Guo's shift
    CellState cell(int ix, int iy, int iz) const;
    //- All cells
    MacroscopicFields fields() const;
    //- Sum of all populations: the total mass
    double totalMass() const;
    //- Largest speed |u| over the cells; NaN or Inf when a cell is not finite
    double maxSpeed() const;
    //- Lattice Mach number of the largest speed, maxSpeed()/c_s (report it, or
    //  check it with LatticeUnits::checkMachNumber in SI)
    double machNumber() const;

    // ---- Time steps ---------------------------------------------------------

    //- One fused stream-collide step, every cell a bulk update (marks ignored)
    void step();
    //- One step with the marked cells through the policy (markedCells.h)
    template<class MarkedCellPolicy>
    void step(MarkedCellPolicy& policy);
    void run(std::int64_t steps);

    // ---- Marked (partially saturated) cells -------------------------------

    void mark(int ix, int iy, int iz);
    void unmark(int ix, int iy, int iz);
    void clearMarks();
    bool marked(int ix, int iy, int iz) const;
    std::int64_t markedCount() const { return markedCount_; }

  private:
    enum class StepKind
    {
        aaEven,
        aaOdd,
        pull
    };
    enum class ForceKind
    {
        none,
        forceDensity,
        acceleration
    };

    //- The offsets of a step kind
    detail::SweepTables makeTables(StepKind kind) const;
    //- Offsets of one cell for a step kind
    detail::CellOffsets cellOffsets(StepKind kind, int ix, int iy, int iz) const;
    //- Index of the neighbour (ix, iy, iz) + d, -1 when beyond a wall
    std::int64_t neighbour(int ix, int iy, int iz, const int (&d)[3]) const;

    //- What the next step reads, and where population i of cell n is now
    StepKind nextKind() const;
    const detail::SweepTables& tables(StepKind kind) const;
    std::int64_t storedAt(StepKind kind, std::int64_t n, int i) const;
    //- The read and write offsets of cell n's class in the step kind
    const detail::CellOffsets& offsetsOf(StepKind kind, std::int64_t n) const;
    void load(std::int64_t n, double (&f)[d3q15::q]) const;
    //- visit(n, at) for every cell n, at[i] = where population i lies now
    template<class Visit>
    void forEachStored(const Visit& visit) const;

    template<class Cells>
    void stepWith(Cells* cells);
    template<class Collision, class Cells>
    void stepWithCollision(Cells* cells);
    template<class Collision, class Force, class Cells>
    void sweepWith(const Force& force, Cells* cells);

    //- The cells next to moving walls and what each wall sends into them
    void findMovingWallLinks();
    //- Ladd's momentum term on the populations the moving walls bounced
    //  back in the step just taken
    void moveWalls();

    Domain domain_;
    double omega_;
    Scheme scheme_;
    CollisionKind collision_ = CollisionKind::bgk;
    double magic_ = trtMagicDefault;
    double omegaMinus_;
    std::int64_t time_ = 0;

    ForceKind forceKind_ = ForceKind::none;
    std::array<double, 3> force_{0.0, 0.0, 0.0};

    //- Doubles between the planes of two directions
    std::int64_t stride_ = 0;
    //- Population arrays: data_[0] the current one, data_[1] the second
    //  array of twoArrays (empty for the AA pattern)
    struct FreeDeleter
    {
        void operator()(double* p) const;
    };
    std::unique_ptr<double[], FreeDeleter> data_[2];

    detail::SweepTables aaEven_{};
    detail::SweepTables aaOdd_{};
    detail::SweepTables pull_{};

    //- A population that a moving wall sends back into a cell: direction j
    //  and its momentum term 2 w_j c_j . u_w / c_s^2 (times the density)
    struct WallLink
    {
        int direction;
        double momentum;
    };
    //- A cell next to a moving wall: its index, its position class per axis
    //  (sweep.h) and its links wallLinks_[first, first + count)
    struct WallCell
    {
        std::int64_t n;
        int xClass, yClass, zClass;
        std::int32_t first, count;
    };
    std::vector<WallCell> wallCells_;
    std::vector<WallLink> wallLinks_;

    std::vector<std::uint8_t> marks_;
    std::vector<std::int32_t> rowMarks_;
    std::int64_t markedCount_ = 0;
};

// ---- Template members ---------------------------------------------------------

template<class MarkedCellPolicy>
void FluidLattice::step(MarkedCellPolicy& policy)
{
    stepWith(&policy);
}

template<class Cells>
void FluidLattice::stepWith(Cells* cells)
{
    if (collision_ == CollisionKind::trt) stepWithCollision<Trt>(cells);
    else stepWithCollision<Bgk>(cells);
}

template<class Collision, class Cells>
void FluidLattice::stepWithCollision(Cells* cells)
{
    switch (forceKind_)
    {
    case ForceKind::none:
        sweepWith<Collision>(NoForce{}, cells);
        break;
    case ForceKind::forceDensity:
        sweepWith<Collision>(UniformForceDensity{{force_[0], force_[1], force_[2]}}, cells);
        break;
    case ForceKind::acceleration:
        sweepWith<Collision>(UniformAcceleration{{force_[0], force_[1], force_[2]}}, cells);
        break;
    }
}

template<class Collision, class Force, class Cells>
void FluidLattice::sweepWith(const Force& force, Cells* cells)
{
    detail::SweepData s;
    s.domain = &domain_;
    s.tables = &tables(nextKind());
    s.src = data_[0].get();
    s.dst = scheme_ == Scheme::twoArrays ? data_[1].get() : data_[0].get();
    s.rates = RelaxationRates{omega_, omegaMinus()};
    s.marks = marks_.data();
    s.rowMarks = rowMarks_.data();
    if (scheme_ == Scheme::aaPattern)
    {
        detail::sweep<true, Collision>(s, force, cells);
    }
    else
    {
        detail::sweep<false, Collision>(s, force, cells);
        std::swap(data_[0], data_[1]);
    }
    ++time_;
    if (!wallCells_.empty()) moveWalls();
}

} // namespace fines::lbm
