#include "lbm/fluidLattice.h"

#include "dem/binaryState.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <istream>
#include <limits>
#include <new>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <sys/mman.h>

namespace fines::lbm
{

using d3q15::c;
using d3q15::opposite;
using d3q15::q;

namespace
{

// Padding between two direction planes, in doubles: 9 cache lines. Planes of
// a power-of-two size would otherwise start at the same offset in a 4 KiB
// page, and the 15 loads (and 15 stores) of a cell would compete for the same
// cache sets.
constexpr std::int64_t planePadding = 72;

std::int64_t roundUp(std::int64_t n, std::int64_t to)
{
    return (n + to - 1) / to * to;
}

double* allocatePopulations(std::int64_t doubles)
{
    const std::size_t bytes = std::size_t(doubles) * sizeof(double);
    const std::size_t alignment = std::size_t(2) << 20; // a huge page
    void* p = nullptr;
    if (posix_memalign(&p, alignment, bytes) != 0) throw std::bad_alloc();
    // Transparent huge pages where the kernel allows them on request: fewer
    // TLB misses, and hardware prefetch does not stop at 4 KiB boundaries
    madvise(p, bytes, MADV_HUGEPAGE);
    return static_cast<double*>(p);
}

void checkDomain(const Domain& d)
{
    if (d.nx < 1 || d.ny < 1 || d.nz < 1)
    {
        std::ostringstream msg;
        msg << "lbm::FluidLattice: the domain needs at least one cell per axis, got " << d.nx
            << " x " << d.ny << " x " << d.nz;
        throw std::invalid_argument(msg.str());
    }
}

double checkedOmega(double tau)
{
    if (!(tau > 0.5))
    {
        std::ostringstream msg;
        msg << "lbm::FluidLattice: relaxation time tau = " << tau
            << " must be above 1/2 (eq (19): nu = (tau - 1/2) dx^2/(3 dt) > 0)";
        throw std::invalid_argument(msg.str());
    }
    return 1.0 / tau;
}

} // namespace

void FluidLattice::FreeDeleter::operator()(double* p) const
{
    std::free(p);
}

FluidLattice::FluidLattice(const Domain& domain, double tau, Scheme scheme)
    : domain_(domain), omega_(checkedOmega(tau)), scheme_(scheme), omegaMinus_(omega_)
{
    checkDomain(domain_);
    const std::int64_t cells = domain_.cells();
    stride_ = roundUp(cells, 512) + planePadding;
    const int arrays = scheme_ == Scheme::twoArrays ? 2 : 1;
    for (int a = 0; a < arrays; ++a)
    {
        data_[a].reset(allocatePopulations(q * stride_));
        double* d = data_[a].get();
        // First touch by the threads that will sweep the planes
#pragma omp parallel for schedule(static) if (cells >= detail::parallelCells)
        for (std::int64_t n = 0; n < q * stride_; ++n) d[n] = 0.0;
    }
    aaEven_ = makeTables(StepKind::aaEven);
    aaOdd_ = makeTables(StepKind::aaOdd);
    pull_ = makeTables(StepKind::pull);
    marks_.assign(std::size_t(cells), 0);
    rowMarks_.assign(std::size_t(domain_.ny) * domain_.nz, 0);
    findMovingWallLinks();
    initialiseUniform(1.0, {0.0, 0.0, 0.0});
}

FluidLattice::~FluidLattice() = default;

// ---- Offsets ------------------------------------------------------------------

std::int64_t FluidLattice::neighbour(int ix, int iy, int iz, const int (&d)[3]) const
{
    int p[3] = {ix + d[0], iy + d[1], iz + d[2]};
    for (int a = 0; a < 3; ++a)
    {
        const int n = domain_.size(a);
        if (p[a] >= 0 && p[a] < n) continue;
        if (domain_.boundary[a] == Boundary::wall) return -1;
        p[a] = (p[a] % n + n) % n;
    }
    return domain_.index(p[0], p[1], p[2]);
}

detail::CellOffsets FluidLattice::cellOffsets(StepKind kind, int ix, int iy, int iz) const
{
    detail::CellOffsets o{};
    const std::int64_t n = domain_.index(ix, iy, iz);
    for (int i = 0; i < q; ++i)
    {
        const int j = opposite[i];
        const int back[3] = {-c[i][0], -c[i][1], -c[i][2]};
        const int ahead[3] = {c[i][0], c[i][1], c[i][2]};
        const std::int64_t from = neighbour(ix, iy, iz, back);
        const std::int64_t to = neighbour(ix, iy, iz, ahead);
        switch (kind)
        {
        case StepKind::aaEven:
            // Natural layout: slot i of the cell holds f_i; the post-collision
            // f_i* goes to slot opposite(i) of the same cell
            o.read[i] = i * stride_;
            o.write[i] = j * stride_;
            break;
        case StepKind::aaOdd:
            // f_i(x) = f_i*(x - c_i), left in slot opposite(i) of x - c_i; at a
            // wall it is f_j*(x) (bounce-back), in slot i of x. f_i*(x) goes to
            // slot i of x + c_i; beyond a wall it comes back as f_j of x.
            o.read[i] = from >= 0 ? j * stride_ + (from - n) : i * stride_;
            o.write[i] = to >= 0 ? i * stride_ + (to - n) : j * stride_;
            break;
        case StepKind::pull:
            // A holds f_i* in slot i of each cell: pull f_i*(x - c_i), or f_j*(x)
            // at a wall; write f_i*(x) to slot i of x in B
            o.read[i] = from >= 0 ? i * stride_ + (from - n) : j * stride_;
            o.write[i] = i * stride_;
            break;
        }
    }
    return o;
}

detail::SweepTables FluidLattice::makeTables(StepKind kind) const
{
    // The offsets of a class are those of one representative cell: position 0,
    // 1 or n - 1 along each axis (interior offsets do not depend on the cell)
    const auto representative = [](int cls, int n) {
        return cls == 0 ? 0 : (cls == 1 ? std::min(1, n - 1) : n - 1);
    };
    detail::SweepTables t{};
    for (int zc = 0; zc < 3; ++zc)
        for (int yc = 0; yc < 3; ++yc)
            for (int xc = 0; xc < 3; ++xc)
            {
                const detail::CellOffsets o =
                    cellOffsets(kind, representative(xc, domain_.nx),
                                representative(yc, domain_.ny), representative(zc, domain_.nz));
                // The in-place kernel of the AA pattern (sweep.h) relies on a
                // cell writing population opposite(i) where it read population i
                if (kind != StepKind::pull)
                    for (int i = 0; i < q; ++i)
                        if (o.write[opposite[i]] != o.read[i])
                            throw std::logic_error("lbm::FluidLattice: AA pattern offsets are "
                                                   "not in place");
                t.rows[zc][yc].x[xc] = o;
            }
    return t;
}

FluidLattice::StepKind FluidLattice::nextKind() const
{
    if (scheme_ == Scheme::twoArrays) return StepKind::pull;
    return time_ % 2 == 0 ? StepKind::aaEven : StepKind::aaOdd;
}

const detail::SweepTables& FluidLattice::tables(StepKind kind) const
{
    switch (kind)
    {
    case StepKind::aaEven:
        return aaEven_;
    case StepKind::aaOdd:
        return aaOdd_;
    case StepKind::pull:
        break;
    }
    return pull_;
}

const detail::CellOffsets& FluidLattice::offsetsOf(StepKind kind, std::int64_t n) const
{
    const CellCoordinates at = domain_.coordinates(n);
    return tables(kind)
        .rows[detail::positionClass(at.iz, domain_.nz)][detail::positionClass(at.iy, domain_.ny)]
        .x[detail::positionClass(at.ix, domain_.nx)];
}

std::int64_t FluidLattice::storedAt(StepKind kind, std::int64_t n, int i) const
{
    return n + offsetsOf(kind, n).read[i];
}

void FluidLattice::load(std::int64_t n, double (&f)[q]) const
{
    // One class lookup for the 15 populations: the fluid's checks load
    // every cell every 100 steps
    const detail::CellOffsets& o = offsetsOf(nextKind(), n);
    const double* d = data_[0].get();
    for (int i = 0; i < q; ++i) f[i] = d[n + o.read[i]];
}

// ---- Moving walls ----------------------------------------------------------------

void FluidLattice::findMovingWallLinks()
{
    const Domain& d = domain_;
    bool moving = false;
    for (int a = 0; a < 3; ++a)
    {
        if (d.boundary[a] != Boundary::wall) continue;
        for (int side = 0; side < 2; ++side)
            for (int k = 0; k < 3; ++k)
            {
                const double u = d.wallVelocity[std::size_t(2 * a + side)][std::size_t(k)];
                if (k == a && u != 0.0)
                {
                    std::ostringstream msg;
                    msg << "lbm::FluidLattice: the " << (side ? "upper " : "lower ") << "xyz"[a]
                        << " wall moves across itself (velocity component " << u
                        << " normal to it); a wall moves in its own plane only";
                    throw std::invalid_argument(msg.str());
                }
                moving = moving || u != 0.0;
            }
    }
    if (!moving) return;
    const int size[3] = {d.nx, d.ny, d.nz};
    for (int iz = 0; iz < d.nz; ++iz)
        for (int iy = 0; iy < d.ny; ++iy)
            for (int ix = 0; ix < d.nx; ++ix)
            {
                const int x[3] = {ix, iy, iz};
                WallCell cell{d.index(ix, iy, iz),
                              detail::positionClass(ix, d.nx),
                              detail::positionClass(iy, d.ny),
                              detail::positionClass(iz, d.nz),
                              std::int32_t(wallLinks_.size()),
                              0};
                for (int i = 1; i < q; ++i)
                {
                    // The walls that the link x -> x + c_i crosses; a link
                    // across an edge of two walls sees their mean velocity
                    double u[3] = {0.0, 0.0, 0.0};
                    int crossed = 0;
                    for (int a = 0; a < 3; ++a)
                    {
                        const int p = x[a] + c[i][a];
                        if (d.boundary[a] != Boundary::wall || (p >= 0 && p < size[a])) continue;
                        const auto& wall = d.wallVelocity[std::size_t(2 * a + (p < 0 ? 0 : 1))];
                        for (int k = 0; k < 3; ++k) u[k] += wall[std::size_t(k)];
                        ++crossed;
                    }
                    if (crossed == 0) continue;
                    // f_j(x, t+1) = f_i*(x, t) - 2 w_i rho c_i.u_w / c_s^2 with c_j = -c_i
                    const int j = opposite[i];
                    double cu = 0.0;
                    for (int k = 0; k < 3; ++k) cu += c[j][k] * u[k] / crossed;
                    const double momentum = 2.0 * d3q15::w[j] * cu / d3q15::cs2;
                    if (momentum == 0.0) continue;
                    wallLinks_.push_back({j, momentum});
                    ++cell.count;
                }
                if (cell.count > 0) wallCells_.push_back(cell);
            }
}

void FluidLattice::moveWalls()
{
    // After the step: where the next step reads each population of a cell
    // (storedAt), the bounced ones included
    const detail::SweepTables& t = tables(nextKind());
    double* d = data_[0].get();
    const std::int64_t count = std::int64_t(wallCells_.size());
    // Each cell changes only the slots it reads itself: no two cells share one
#pragma omp parallel for schedule(static) if (count >= detail::parallelCells / 8)
    for (std::int64_t k = 0; k < count; ++k)
    {
        const WallCell& cell = wallCells_[std::size_t(k)];
        const detail::CellOffsets& o = t.rows[cell.zClass][cell.yClass].x[cell.xClass];
        double rho = 0.0;
        for (int i = 0; i < q; ++i) rho += d[cell.n + o.read[i]];
        for (std::int32_t l = cell.first; l < cell.first + cell.count; ++l)
        {
            const WallLink& link = wallLinks_[std::size_t(l)];
            d[cell.n + o.read[link.direction]] += rho * link.momentum;
        }
    }
}

// ---- Force ---------------------------------------------------------------------

void FluidLattice::setForceDensity(const std::array<double, 3>& F)
{
    forceKind_ = ForceKind::forceDensity;
    force_ = F;
}

void FluidLattice::setAcceleration(const std::array<double, 3>& g)
{
    forceKind_ = ForceKind::acceleration;
    force_ = g;
}

void FluidLattice::clearForce()
{
    forceKind_ = ForceKind::none;
    force_ = {0.0, 0.0, 0.0};
}

// ---- State ---------------------------------------------------------------------

void FluidLattice::initialise(const std::function<CellState(int, int, int)>& state)
{
    const StepKind kind = nextKind();
    double* d = data_[0].get();
    for (int iz = 0; iz < domain_.nz; ++iz)
        for (int iy = 0; iy < domain_.ny; ++iy)
            for (int ix = 0; ix < domain_.nx; ++ix)
            {
                const CellState s = state(ix, iy, iz);
                // The populations carry rho u - F/2, so that eq (17) with the
                // half-force shift gives back u
                double F[3] = {0.0, 0.0, 0.0};
                if (forceKind_ == ForceKind::forceDensity)
                    for (int a = 0; a < 3; ++a) F[a] = force_[a];
                else if (forceKind_ == ForceKind::acceleration)
                    for (int a = 0; a < 3; ++a) F[a] = s.rho * force_[a];
                double u[3];
                for (int a = 0; a < 3; ++a) u[a] = s.u[a] - 0.5 * F[a] / s.rho;
                double feq[q];
                equilibrium(s.rho, u, feq);
                const std::int64_t n = domain_.index(ix, iy, iz);
                for (int i = 0; i < q; ++i) d[storedAt(kind, n, i)] = feq[i];
            }
}

void FluidLattice::initialiseUniform(double rho, const std::array<double, 3>& u)
{
    initialise([&](int, int, int) { return CellState{rho, u}; });
}

std::array<double, q> FluidLattice::populations(int ix, int iy, int iz) const
{
    double f[q];
    load(domain_.index(ix, iy, iz), f);
    std::array<double, q> out;
    std::copy(f, f + q, out.begin());
    return out;
}

void FluidLattice::setPopulations(int ix, int iy, int iz, const std::array<double, q>& f)
{
    const StepKind kind = nextKind();
    const std::int64_t n = domain_.index(ix, iy, iz);
    for (int i = 0; i < q; ++i) data_[0][storedAt(kind, n, i)] = f[i];
}

// ---- Restart -------------------------------------------------------------------

namespace
{

const char* const latticeTag = "fines::lbm::FluidLattice";
//- Version 2 adds the collision (version 1: BGK)
constexpr std::uint32_t latticeVersion = 2;

std::string describe(const Domain& d, double omega, CollisionKind collision, double magic)
{
    std::ostringstream s;
    s << d.nx << " x " << d.ny << " x " << d.nz << " cells (";
    for (int a = 0; a < 3; ++a)
        s << (a ? ", " : "") << (d.boundary[a] == Boundary::wall ? "wall" : "periodic");
    // 12 digits: tau as the user gave it (1/omega is a rounding away)
    s.precision(12);
    s << "), tau " << 1.0 / omega;
    if (collision == CollisionKind::trt) s << ", TRT with Lambda " << magic;
    else s << ", BGK";
    return s.str();
}

} // namespace

template<class Visit>
void FluidLattice::forEachStored(const Visit& visit) const
{
    // storedAt, row by row: the offsets of a cell depend on its position
    // class per axis only
    const detail::SweepTables& t = tables(nextKind());
    const int nx = domain_.nx, ny = domain_.ny, nz = domain_.nz;
    std::int64_t at[q];
    for (int iz = 0; iz < nz; ++iz)
        for (int iy = 0; iy < ny; ++iy)
        {
            const auto& row = t.rows[detail::positionClass(iz, nz)][detail::positionClass(iy, ny)];
            for (int ix = 0; ix < nx; ++ix)
            {
                const std::int64_t n = domain_.index(ix, iy, iz);
                const detail::CellOffsets& o = row.x[detail::positionClass(ix, nx)];
                for (int i = 0; i < q; ++i) at[i] = n + o.read[i];
                visit(n, at);
            }
        }
}

void FluidLattice::writeState(std::ostream& out) const
{
    binary::putTag(out, latticeTag, latticeVersion);
    binary::put(out, std::int32_t(domain_.nx));
    binary::put(out, std::int32_t(domain_.ny));
    binary::put(out, std::int32_t(domain_.nz));
    for (int a = 0; a < 3; ++a)
        binary::put(out, std::uint8_t(domain_.boundary[a] == Boundary::wall));
    binary::put(out, omega_);
    binary::put(out, std::uint8_t(collision_ == CollisionKind::trt));
    binary::put(out, magic_);
    binary::put(out, time_);
    const std::int64_t cells = domain_.cells();
    std::vector<double> f(std::size_t(cells) * q);
    const double* d = data_[0].get();
    forEachStored([&](std::int64_t n, const std::int64_t(&at)[q]) {
        for (int i = 0; i < q; ++i) f[std::size_t(n * q + i)] = d[at[i]];
    });
    binary::putBytes(out, f.data(), f.size() * sizeof(double));
    if (!out) throw std::runtime_error("lbm::FluidLattice: writing the lattice state failed");
}

void FluidLattice::readState(std::istream& in)
{
    const std::uint32_t version = binary::getTag(in, latticeTag, latticeVersion);
    Domain saved;
    saved.nx = binary::get<std::int32_t>(in, "the lattice's cells along x");
    saved.ny = binary::get<std::int32_t>(in, "the lattice's cells along y");
    saved.nz = binary::get<std::int32_t>(in, "the lattice's cells along z");
    for (int a = 0; a < 3; ++a)
        saved.boundary[a] = binary::get<std::uint8_t>(in, "the lattice's boundaries")
                                ? Boundary::wall
                                : Boundary::periodic;
    const double omega = binary::get<double>(in, "the lattice's relaxation rate");
    CollisionKind collision = CollisionKind::bgk;
    double magic = trtMagicDefault;
    if (version >= 2)
    {
        if (binary::get<std::uint8_t>(in, "the lattice's collision"))
            collision = CollisionKind::trt;
        magic = binary::get<double>(in, "the lattice's TRT magic parameter");
    }
    const auto time = binary::get<std::int64_t>(in, "the lattice's step count");
    const bool sameCollision =
        collision == collision_ && (collision == CollisionKind::bgk || magic == magic_);
    if (saved.nx != domain_.nx || saved.ny != domain_.ny || saved.nz != domain_.nz
        || saved.boundary != domain_.boundary || omega != omega_ || !sameCollision)
    {
        throw std::runtime_error("the lattice state was written for "
                                 + describe(saved, omega, collision, magic) + ", this lattice has "
                                 + describe(domain_, omega_, collision_, magic_));
    }
    if (time < 0) throw std::runtime_error("the lattice state has a negative step count");
    const std::int64_t cells = domain_.cells();
    std::vector<double> f(std::size_t(cells) * q);
    binary::getBytes(in, f.data(), f.size() * sizeof(double),
                     "the lattice's populations (" + std::to_string(cells) + " cells)");
    // Where the populations lie depends on the parity of the next step
    time_ = time;
    double* d = data_[0].get();
    forEachStored([&](std::int64_t n, const std::int64_t(&at)[q]) {
        for (int i = 0; i < q; ++i) d[at[i]] = f[std::size_t(n * q + i)];
    });
}

void FluidLattice::save(Snapshot& snapshot) const
{
    snapshot.time = time_;
    const double* d = data_[0].get();
    snapshot.populations.assign(d, d + q * stride_);
}

void FluidLattice::restore(const Snapshot& snapshot)
{
    if (snapshot.time < 0 || snapshot.populations.size() != std::size_t(q * stride_))
    {
        throw std::invalid_argument("lbm::FluidLattice::restore: the snapshot is empty or of "
                                    "another lattice");
    }
    std::copy(snapshot.populations.begin(), snapshot.populations.end(), data_[0].get());
    time_ = snapshot.time;
}

namespace
{

template<class Force>
CellState cellStateOf(const double (&f)[q], const Force& force)
{
    double rho, u[3], F[3];
    macroscopic(f, force, rho, u, F);
    return CellState{rho, {u[0], u[1], u[2]}};
}

} // namespace

CellState FluidLattice::cell(int ix, int iy, int iz) const
{
    double f[q];
    load(domain_.index(ix, iy, iz), f);
    switch (forceKind_)
    {
    case ForceKind::forceDensity:
        return cellStateOf(f, UniformForceDensity{{force_[0], force_[1], force_[2]}});
    case ForceKind::acceleration:
        return cellStateOf(f, UniformAcceleration{{force_[0], force_[1], force_[2]}});
    case ForceKind::none:
        break;
    }
    return cellStateOf(f, NoForce{});
}

MacroscopicFields FluidLattice::fields() const
{
    const std::int64_t cells = domain_.cells();
    MacroscopicFields out;
    out.rho.resize(std::size_t(cells));
    out.u.resize(std::size_t(cells));
#pragma omp parallel for schedule(static) if (cells >= detail::parallelCells)
    for (std::int64_t n = 0; n < cells; ++n)
    {
        const CellCoordinates at = domain_.coordinates(n);
        const CellState s = cell(at.ix, at.iy, at.iz);
        out.rho[std::size_t(n)] = s.rho;
        out.u[std::size_t(n)] = s.u;
    }
    return out;
}

double FluidLattice::totalMass() const
{
    // Every population is stored exactly once, whatever the step parity
    const std::int64_t cells = domain_.cells();
    const double* d = data_[0].get();
    double mass = 0.0;
    for (int i = 0; i < q; ++i)
    {
        double plane = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : plane) if (cells >= detail::parallelCells)
        for (std::int64_t n = 0; n < cells; ++n) plane += d[i * stride_ + n];
        mass += plane;
    }
    return mass;
}

double FluidLattice::maxSpeed() const
{
    // One pass without the fields' arrays, in parallel: the largest squared
    // speed (its root is the largest speed, bit for bit), and whether any is
    // not finite, which is then the answer (a maximum would drop a NaN)
    const std::int64_t cells = domain_.cells();
    double fastest2 = 0.0;
    bool finite = true;
#pragma omp parallel for schedule(static) reduction(max : fastest2) reduction(&& : finite) \
    if (cells >= detail::parallelCells)
    for (std::int64_t n = 0; n < cells; ++n)
    {
        const CellCoordinates at = domain_.coordinates(n);
        const std::array<double, 3> u = cell(at.ix, at.iy, at.iz).u;
        const double speed2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
        if (std::isfinite(speed2)) fastest2 = std::max(fastest2, speed2);
        else finite = false;
    }
    return finite ? std::sqrt(fastest2) : std::numeric_limits<double>::quiet_NaN();
}

double FluidLattice::machNumber() const
{
    return maxSpeed() / std::sqrt(d3q15::cs2);
}

// ---- Collision -----------------------------------------------------------------

void FluidLattice::setCollision(CollisionKind kind, double magic)
{
    if (!(magic > 0.0) || !std::isfinite(magic))
    {
        std::ostringstream msg;
        msg << "lbm::FluidLattice: the TRT magic parameter Lambda = " << magic
            << " must be positive and finite (Lambda = (tau+ - 1/2)(tau- - 1/2))";
        throw std::invalid_argument(msg.str());
    }
    collision_ = kind;
    magic_ = magic;
    omegaMinus_ = kind == CollisionKind::trt ? trtOmegaMinus(tau(), magic) : omega_;
}

// ---- Steps ---------------------------------------------------------------------

void FluidLattice::step()
{
    stepWith<NoMarkedCells>(nullptr);
}

void FluidLattice::run(std::int64_t steps)
{
    for (std::int64_t s = 0; s < steps; ++s) step();
}

// ---- Marks ---------------------------------------------------------------------

void FluidLattice::mark(int ix, int iy, int iz)
{
    const std::int64_t n = domain_.index(ix, iy, iz);
    if (marks_[std::size_t(n)]) return;
    marks_[std::size_t(n)] = 1;
    ++rowMarks_[std::size_t(iy + std::int64_t(domain_.ny) * iz)];
    ++markedCount_;
}

void FluidLattice::unmark(int ix, int iy, int iz)
{
    const std::int64_t n = domain_.index(ix, iy, iz);
    if (!marks_[std::size_t(n)]) return;
    marks_[std::size_t(n)] = 0;
    --rowMarks_[std::size_t(iy + std::int64_t(domain_.ny) * iz)];
    --markedCount_;
}

void FluidLattice::clearMarks()
{
    std::fill(marks_.begin(), marks_.end(), 0);
    std::fill(rowMarks_.begin(), rowMarks_.end(), 0);
    markedCount_ = 0;
}

bool FluidLattice::marked(int ix, int iy, int iz) const
{
    return marks_[std::size_t(domain_.index(ix, iy, iz))] != 0;
}

} // namespace fines::lbm
