#include "lbm/solidCells.h"

#include "geometry/sphereCellOverlap.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace fines::lbm
{

namespace
{

//- The lattice as a grid of src/geometry, periodic where the domain is
geometry::UniformGrid gridOf(const Domain& d, const Eigen::Vector3d& origin, double dx)
{
    geometry::UniformGrid grid;
    grid.origin = origin;
    grid.spacing = Eigen::Vector3d::Constant(dx);
    grid.cells = Eigen::Vector3i(d.nx, d.ny, d.nz);
    for (int a = 0; a < 3; ++a) grid.periodic[a] = d.boundary[a] == Boundary::periodic;
    return grid;
}

//- Spare room of a slot moved to the end of the bucket: a sphere moving
//  past a cell adds or drops a touch at a time
constexpr int slotSlack = 2;

void checkSpheres(const std::vector<ImmersedSphere>& spheres)
{
    for (std::size_t p = 0; p < spheres.size(); ++p)
    {
        const ImmersedSphere& s = spheres[p];
        if (!(s.radius > 0.0) || !std::isfinite(s.radius) || !s.centre.allFinite())
        {
            std::ostringstream msg;
            msg << "lbm::ImmersedBoundary::update: sphere " << p << " has radius " << s.radius
                << " and centre (" << s.centre.transpose()
                << "); the radius must be positive and the centre finite";
            throw std::invalid_argument(msg.str());
        }
    }
}

} // namespace

SolidCells::SolidCells(FluidLattice& lattice, const LatticeUnits& units,
                       const Eigen::Vector3d& origin)
    : lattice_(lattice), units_(units), origin_(origin)
{
    slot_.assign(std::size_t(lattice.domain().cells()), -1);
}

void SolidCells::update(const std::vector<ImmersedSphere>& spheres)
{
    checkSpheres(spheres);
    if (!incremental_ || !built_ || spheres.size() != nSpheres_)
    {
        rebuild(spheres);
        return;
    }
    const std::size_t oldTouches = findMoved(spheres);
    if (movedSpheres_.empty())
    {
        cellsRecomputed_ = 0;
        return;
    }
    // Many of the cells changing: the rebuild (parallel over the slots, no
    // merge) is cheaper than the cell-by-cell merge. Measured on the
    // liberation scene (40 of 72 spheres free, 60% of the cells dirty) the
    // merge was slower than the rebuild; a quarter keeps it to scenes where
    // few spheres move (a fine on a fixed bed)
    if (4 * oldTouches > touches_.size() - garbage_)
    {
        rebuild(spheres);
        return;
    }
    collectDirtyCells(spheres);
    std::size_t ct = 0;
    for (const std::int64_t cell : dirtyCells_) ct = updateDirtyCell(cell, ct, spheres);
    cellsRecomputed_ = dirtyCells_.size();
    // Too much room left behind: compact by a rebuild (the same numbers)
    if (garbage_ > touches_.size() / 2 + 1024) rebuild(spheres);
}

// ---- The incremental update ---------------------------------------------------

std::size_t SolidCells::findMoved(const std::vector<ImmersedSphere>& spheres)
{
    // Anything their cells' numbers depend on
    const std::size_t nSpheres = spheres.size();
    movedSpheres_.clear();
    changed_.assign(nSpheres, 0);
    std::size_t oldTouches = 0;
    for (std::size_t p = 0; p < nSpheres; ++p)
    {
        const CoveredCells& c = covered_[p];
        if (!c.coveredFor(spheres[p]))
        {
            movedSpheres_.push_back(p);
            changed_[p] = 1;
            oldTouches += c.cells.size();
        }
    }
    return oldTouches;
}

void SolidCells::collectDirtyCells(const std::vector<ImmersedSphere>& spheres)
{
    const std::size_t nCells = slot_.size();
    if (stamp_.size() != nCells) stamp_.assign(nCells, 0);
    if (++epoch_ == 0)
    {
        std::fill(stamp_.begin(), stamp_.end(), 0);
        epoch_ = 1;
    }
    dirtyCells_.clear();
    auto dirty = [&](std::int64_t cell) {
        std::uint32_t& st = stamp_[std::size_t(cell)];
        if (st != epoch_)
        {
            st = epoch_;
            dirtyCells_.push_back(cell);
        }
    };
    for (const std::size_t p : movedSpheres_)
        for (const auto& cf : covered_[p].cells) dirty(cf.first);
    coverMoved(spheres);
    changedTouches_.clear();
    for (const std::size_t p : movedSpheres_)
        for (const auto& [cell, fraction] : covered_[p].cells)
        {
            dirty(cell);
            changedTouches_.push_back({cell, int(p), fraction});
        }
    // By cell, keeping the sphere order (movedSpheres_ is ascending) and each
    // sphere's order of images within a cell
    std::stable_sort(changedTouches_.begin(), changedTouches_.end(),
                     [](const Touch& a, const Touch& b) { return a.cell < b.cell; });
    std::sort(dirtyCells_.begin(), dirtyCells_.end());
}

std::size_t SolidCells::updateDirtyCell(std::int64_t cell, std::size_t ct,
                                        const std::vector<ImmersedSphere>& spheres)
{
    // The unchanged spheres' touches kept, the changed ones' new touches
    // merged in by sphere, the slot worked out anew
    std::int32_t slot = slot_[std::size_t(cell)];
    ct = mergeTouches(slot, cell, ct);
    if (merged_.empty())
    {
        if (slot >= 0) removeSlot(std::size_t(slot));
        return ct;
    }
    if (slot < 0) slot = std::int32_t(addSlot(cell));
    placeTouches(std::size_t(slot));
    computeSlot(std::size_t(slot), spheres);
    return ct;
}

std::size_t SolidCells::mergeTouches(std::int32_t slot, std::int64_t cell, std::size_t ct)
{
    merged_.clear();
    std::size_t keepFirst = 0, keepEnd = 0;
    if (slot >= 0)
    {
        keepFirst = std::size_t(cells_[std::size_t(slot)].first);
        keepEnd = keepFirst + std::size_t(slotCount_[std::size_t(slot)]);
    }
    std::size_t k = keepFirst;
    while (ct < changedTouches_.size() && changedTouches_[ct].cell < cell) ++ct;
    std::size_t c = ct;
    for (;;)
    {
        while (k < keepEnd && changed_[std::size_t(touches_[k].particle)]) ++k;
        const bool haveKept = k < keepEnd;
        const bool haveNew = c < changedTouches_.size() && changedTouches_[c].cell == cell;
        if (!haveKept && !haveNew) break;
        if (haveKept && (!haveNew || touches_[k].particle < changedTouches_[c].particle))
            merged_.push_back(touches_[k++]);
        else merged_.push_back(changedTouches_[c++]);
    }
    return c;
}

// ---- Both -------------------------------------------------------------------------

void SolidCells::coverMoved(const std::vector<ImmersedSphere>& spheres)
{
    // The exact overlaps are the costly part of an update, one sphere a task.
    // Threads only for many moving spheres: a parallel region per step costs
    // more than a few spheres' overlaps, much more on a loaded machine
    const Domain& d = lattice_.domain();
    const geometry::UniformGrid grid = gridOf(d, origin_, units_.dx);
    const std::vector<std::size_t>& moved = movedSpheres_;
    const std::int64_t nMoved = std::int64_t(moved.size());
#pragma omp parallel for schedule(dynamic) if (nMoved >= 16)
    for (std::int64_t m = 0; m < nMoved; ++m)
    {
        const std::size_t p = moved[std::size_t(m)];
        const ImmersedSphere& s = spheres[p];
        CoveredCells& c = covered_[p];
        if (!(c.centre == s.centre && c.radius == s.radius))
        {
            c.centre = s.centre;
            c.radius = s.radius;
            c.cells.clear();
            geometry::forEachCellTouched(s.centre, s.radius, grid,
                                         [&](int i, int j, int k, double fraction) {
                                             c.cells.emplace_back(d.index(i, j, k), fraction);
                                         });
        }
        c.velocity = s.velocity;
        c.angularVelocity = s.angularVelocity;
    }
}

void SolidCells::computeSlot(std::size_t k, const std::vector<ImmersedSphere>& spheres)
{
    const Domain& d = lattice_.domain();
    const double dx = units_.dx;
    const double dt = units_.dt;
    const int n[3] = {d.nx, d.ny, d.nz};
    detail::SolidCell sc;
    sc.first = cells_[k].first;
    const int end = sc.first + slotCount_[k];
    // The solid fraction summed over the touches in sphere order (the order
    // of a full update's loop over the spheres), capped at 1
    double epsSum = 0.0;
    for (int t = sc.first; t < end; ++t) epsSum += touches_[std::size_t(t)].fraction;
    const double eps = std::min(1.0, epsSum);
    sc.B = partialWeight(weighting_, eps, lattice_.tau());
    // At tau 1 the tau-1 cell is Noble and Torczynski's: the bulk's rates and
    // force, the same bits as their weighting
    sc.ownRates = weighting_ == PartialWeighting::nobleTorczynskiTau1
                  && lattice_.collision() == CollisionKind::trt && lattice_.tau() != 1.0;
    if (sc.ownRates)
    {
        sc.rates = nobleTorczynskiTau1Rates(eps, lattice_.tau(), lattice_.magic());
        sc.forceShare = 1.0 - noblePartialWeight(eps, 1.0);
    }
    const CellCoordinates at = d.coordinates(cellIndex_[k]);
    const double xn[3] = {at.ix + 0.5, at.iy + 0.5, at.iz + 0.5};
    int t = sc.first;
    int out = sc.first;
    while (t < end)
    {
        // One sphere, its images added up, with its rigid-body velocity at
        // the cell centre
        const int p = touches_[std::size_t(t)].particle;
        double share = 0.0;
        while (t < end && touches_[std::size_t(t)].particle == p)
            share += touches_[std::size_t(t++)].fraction;
        const ImmersedSphere& s = spheres[std::size_t(p)];
        detail::SolidShare& sh = shares_[std::size_t(out++)];
        sh.particle = p;
        sh.weight = sc.B * share / epsSum;
        double v[3], w[3];
        for (int a = 0; a < 3; ++a)
        {
            double r = xn[a] - (s.centre[a] - origin_[a]) / dx;
            if (d.boundary[a] == Boundary::periodic) r -= n[a] * std::round(r / n[a]);
            sh.lever[a] = r;
            v[a] = units_.velocityToLattice(s.velocity[a]);
            w[a] = s.angularVelocity[a] * dt;
        }
        sh.us[0] = v[0] + (w[1] * sh.lever[2] - w[2] * sh.lever[1]);
        sh.us[1] = v[1] + (w[2] * sh.lever[0] - w[0] * sh.lever[2]);
        sh.us[2] = v[2] + (w[0] * sh.lever[1] - w[1] * sh.lever[0]);
    }
    sc.count = out - sc.first;
    eps_[k] = eps;
    cells_[k] = sc;
}

// ---- The full update -----------------------------------------------------------

void SolidCells::rebuild(const std::vector<ImmersedSphere>& spheres)
{
    const std::size_t nSpheres = spheres.size();
    ++fullUpdates_;
    forgetSlots();
    // The cells each sphere covers, anew for the spheres that moved (a
    // resting sphere, a fixed bed particle, keeps its overlaps: reuse is
    // exact, the same centre and radius give the same numbers)
    covered_.resize(nSpheres);
    nSpheres_ = nSpheres;
    movedSpheres_.clear();
    for (std::size_t p = 0; p < nSpheres; ++p)
    {
        if (!covered_[p].coveredFor(spheres[p])) movedSpheres_.push_back(p);
    }
    coverMoved(spheres);
    countTouches();
    bucketTouches();
    // Per slot: eps, B_n and one share per sphere; slots are independent
    const std::size_t nSlots = cellIndex_.size();
    eps_.resize(nSlots);
    cells_.resize(nSlots);
    shares_.resize(touches_.size());
    for (std::size_t k = 0; k < nSlots; ++k) cells_[k].first = slotFirst_[k];
    const std::int64_t nSlots64 = std::int64_t(nSlots);
#pragma omp parallel for schedule(static) if (nSlots64 >= 4096)
    for (std::int64_t k = 0; k < nSlots64; ++k) computeSlot(std::size_t(k), spheres);
    const Domain& d = lattice_.domain();
    for (const std::int64_t cell : cellIndex_)
    {
        const CellCoordinates c = d.coordinates(cell);
        lattice_.mark(c.ix, c.iy, c.iz);
    }
    built_ = true;
    cellsRecomputed_ = nSlots;
}

void SolidCells::forgetSlots()
{
    for (const std::int64_t n : cellIndex_) slot_[std::size_t(n)] = -1;
    cellIndex_.clear();
    lattice_.clearMarks();
}

void SolidCells::countTouches()
{
    std::vector<int>& count = slotCount_;
    count.clear();
    for (std::size_t p = 0; p < nSpheres_; ++p)
    {
        for (const auto& cf : covered_[p].cells)
        {
            const std::int64_t cell = cf.first;
            std::int32_t& slot = slot_[std::size_t(cell)];
            if (slot < 0)
            {
                slot = std::int32_t(cellIndex_.size());
                cellIndex_.push_back(cell);
                count.push_back(0);
            }
            ++count[std::size_t(slot)];
        }
    }
    slotCapacity_.assign(count.begin(), count.end());
    garbage_ = 0;
}

void SolidCells::bucketTouches()
{
    // A sphere's periodic images come together; a slot's shares take its
    // bucket's place in shares_, at most one share per touch
    const std::size_t nSlots = cellIndex_.size();
    std::vector<int>& first = slotFirst_;
    first.assign(nSlots + 1, 0);
    for (std::size_t k = 0; k < nSlots; ++k) first[k + 1] = first[k] + slotCount_[k];
    touches_.resize(std::size_t(first[nSlots]));
    std::vector<int>& fill = slotFill_;
    fill.assign(first.begin(), first.end() - 1);
    for (std::size_t p = 0; p < nSpheres_; ++p)
        for (const auto& [cell, fraction] : covered_[p].cells)
        {
            const std::size_t slot = std::size_t(slot_[std::size_t(cell)]);
            touches_[std::size_t(fill[slot]++)] = {cell, int(p), fraction};
        }
}

// ---- The slot allocator ---------------------------------------------------------

std::size_t SolidCells::addSlot(std::int64_t cell)
{
    const std::size_t k = cellIndex_.size();
    slot_[std::size_t(cell)] = std::int32_t(k);
    cellIndex_.push_back(cell);
    eps_.push_back(0.0);
    cells_.push_back(detail::SolidCell{});
    slotCount_.push_back(0);
    slotCapacity_.push_back(0);
    const CellCoordinates c = lattice_.domain().coordinates(cell);
    lattice_.mark(c.ix, c.iy, c.iz);
    return k;
}

void SolidCells::removeSlot(std::size_t k)
{
    const std::int64_t cell = cellIndex_[k];
    garbage_ += std::size_t(slotCapacity_[k]);
    slot_[std::size_t(cell)] = -1;
    const CellCoordinates c = lattice_.domain().coordinates(cell);
    lattice_.unmark(c.ix, c.iy, c.iz);
    // The last slot takes its place (slots have no order the sweep sees)
    const std::size_t last = cellIndex_.size() - 1;
    if (k != last)
    {
        cellIndex_[k] = cellIndex_[last];
        eps_[k] = eps_[last];
        cells_[k] = cells_[last];
        slotCount_[k] = slotCount_[last];
        slotCapacity_[k] = slotCapacity_[last];
        slot_[std::size_t(cellIndex_[k])] = std::int32_t(k);
    }
    cellIndex_.pop_back();
    eps_.pop_back();
    cells_.pop_back();
    slotCount_.pop_back();
    slotCapacity_.pop_back();
}

void SolidCells::placeTouches(std::size_t k)
{
    if (slotCapacity_[k] < int(merged_.size()))
    {
        garbage_ += std::size_t(slotCapacity_[k]);
        const int room = int(merged_.size()) + slotSlack;
        cells_[k].first = int(touches_.size());
        slotCapacity_[k] = room;
        touches_.resize(touches_.size() + std::size_t(room));
        shares_.resize(touches_.size());
    }
    std::copy(merged_.begin(), merged_.end(), touches_.begin() + std::ptrdiff_t(cells_[k].first));
    slotCount_[k] = int(merged_.size());
}

double SolidCells::totalSolidFraction() const
{
    double sum = 0.0;
    for (const double e : eps_) sum += e;
    return sum;
}

double SolidCells::totalWeight() const
{
    double sum = 0.0;
    for (const detail::SolidCell& c : cells_) sum += c.B;
    return sum;
}

double SolidCells::totalForceShare() const
{
    double sum = 0.0;
    for (const detail::SolidCell& c : cells_) sum += c.ownRates ? c.forceShare : 1.0 - c.B;
    return sum;
}

} // namespace fines::lbm
