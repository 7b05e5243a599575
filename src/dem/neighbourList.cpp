#include "dem/neighbourList.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace fines::dem
{

namespace
{

// A pair and image, for carrying contact histories across rebuilds
struct PairImage
{
    int i, j;
    std::array<int, 3> image;

    bool operator==(const PairImage& o) const { return i == o.i && j == o.j && image == o.image; }
};

struct PairImageHash
{
    std::size_t operator()(const PairImage& k) const
    {
        std::size_t h = std::hash<long long>()((long long)(k.i) << 32 | unsigned(k.j));
        for (int a : k.image) h = h * 31u + std::size_t(a + 8);
        return h;
    }
};

using PairHistories = std::unordered_map<PairImage, Vector3, PairImageHash>;

//- Wraps the particles into the periodic box; returns how far each wrapped
std::vector<Eigen::Vector3i> wrapIntoBox(Particles& particles, const Box& box)
{
    const int n = int(particles.size());
    const Vector3 length = box.length();
    std::vector<Eigen::Vector3i> wrapped(n, Eigen::Vector3i::Zero());
    for (int p = 0; p < n; ++p)
    {
        for (int a = 0; a < 3; ++a)
        {
            if (!box.periodic(a)) continue;
            const double k = std::floor((particles.position[p][a] - box.lo[a]) / length[a]);
            if (k != 0.0)
            {
                particles.position[p][a] -= k * length[a];
                wrapped[p][a] = int(k);
                particles.image[p][a] += int(k);
            }
        }
    }
    return wrapped;
}

//- The old pairs' tangential histories, keyed by the new images of the same
//  physical pair: image' = image + wrapped_j - wrapped_i
PairHistories keptHistories(const std::vector<NeighbourPair>& pairs,
                            const std::vector<Eigen::Vector3i>& wrapped)
{
    PairHistories history;
    for (const NeighbourPair& old : pairs)
    {
        if (old.tangentialDisplacement.squaredNorm() == 0.0) continue;
        std::array<int, 3> image;
        for (int a = 0; a < 3; ++a)
        {
            image[a] = old.image[a] + wrapped[old.j][a] - wrapped[old.i][a];
        }
        history[PairImage{old.i, old.j, image}] = old.tangentialDisplacement;
    }
    return history;
}

//- Linked cells no smaller than the reach, each particle in one of them
struct LinkedCells
{
    std::array<int, 3> cells;
    Vector3 lo, length;
    std::vector<int> head, next;

    std::array<int, 3> cellOf(const Vector3& x) const
    {
        std::array<int, 3> c;
        for (int a = 0; a < 3; ++a)
        {
            c[a] =
                std::clamp(int(std::floor((x[a] - lo[a]) / length[a] * cells[a])), 0, cells[a] - 1);
        }
        return c;
    }
    int index(const std::array<int, 3>& c) const
    {
        return (c[2] * cells[1] + c[1]) * cells[0] + c[0];
    }
};

//- The cell counts for a reach [m], at most NeighbourList::maxCells
std::array<int, 3> cellCounts(const Box& box, double reach, std::size_t particles)
{
    const Vector3 length = box.length();
    std::array<int, 3> cells;
    for (int a = 0; a < 3; ++a)
    {
        if (box.periodic(a) && length[a] < reach)
        {
            std::ostringstream msg;
            msg << "the periodic box length along "
                << "xyz"[a] << " (" << length[a]
                << " m) is smaller than the interaction reach 2 r_max + range + skin (" << reach
                << " m)";
            throw std::runtime_error(msg.str());
        }
        cells[a] = int(std::clamp(std::floor(length[a] / reach), 1.0, 1e6));
    }
    const long long cellLimit = NeighbourList::maxCells(particles);
    while (static_cast<long long>(cells[0]) * cells[1] * cells[2] > cellLimit)
    {
        const int a = int(std::max_element(cells.begin(), cells.end()) - cells.begin());
        cells[a] = (cells[a] + 1) / 2;
    }
    return cells;
}

LinkedCells linkCells(const Particles& particles, const Box& box, double reach)
{
    const int n = int(particles.size());
    LinkedCells grid{cellCounts(box, reach, particles.size()), box.lo, box.length(), {}, {}};
    const std::array<int, 3>& cells = grid.cells;
    grid.head.assign(cells[0] * cells[1] * cells[2], -1);
    grid.next.assign(n, -1);
    for (int p = n - 1; p >= 0; --p)
    {
        const int index = grid.index(grid.cellOf(particles.position[p]));
        grid.next[p] = grid.head[index];
        grid.head[index] = p;
    }
    return grid;
}

//- The neighbour cell of cell ci at an offset and the periodic image it lies
//  in; false where it lies beyond a wall
bool neighbourCell(const LinkedCells& grid, const Box& box, const std::array<int, 3>& ci,
                   const std::array<int, 3>& offset, std::array<int, 3>& cj,
                   std::array<int, 3>& image)
{
    for (int a = 0; a < 3; ++a)
    {
        const int u = ci[a] + offset[a];
        image[a] = int(std::floor(double(u) / grid.cells[a]));
        cj[a] = u - image[a] * grid.cells[a];
        if (image[a] != 0 && !box.periodic(a)) return false;
    }
    return true;
}

//- Appends the pairs of particle i with the particles j >= i of cell cj, seen
//  in the periodic image `image`, closer than r_i + r_j + range + skin; each
//  keeps its tangential history where it had one
void listPairsWithCell(const Particles& particles, const LinkedCells& grid, int i,
                       const std::array<int, 3>& cj, const std::array<int, 3>& image, double range,
                       double skin, const PairHistories& history, std::vector<NeighbourPair>& pairs)
{
    const Vector3& length = grid.length;
    const Vector3 s(image[0] * length.x(), image[1] * length.y(), image[2] * length.z());
    const bool selfImagePositive =
        image[0] > 0 || (image[0] == 0 && (image[1] > 0 || (image[1] == 0 && image[2] > 0)));
    for (int j = grid.head[grid.index(cj)]; j >= 0; j = grid.next[j])
    {
        if (j < i || (j == i && !selfImagePositive)) continue;
        if (particles.fixed[i] && particles.fixed[j]) continue;
        const double listing = particles.radius[i] + particles.radius[j] + range + skin;
        if ((particles.position[j] + s - particles.position[i]).squaredNorm() >= listing * listing)
        {
            continue;
        }
        NeighbourPair pair{i,
                           j,
                           {std::int8_t(image[0]), std::int8_t(image[1]), std::int8_t(image[2])},
                           image[0] != 0 || image[1] != 0 || image[2] != 0};
        if (!history.empty())
        {
            const auto found = history.find(PairImage{i, j, image});
            if (found != history.end()) pair.tangentialDisplacement = found->second;
        }
        pairs.push_back(pair);
    }
}

} // namespace

NeighbourList::NeighbourList(double range, double skin) : range_(range), skin_(skin)
{
}

void NeighbourList::rebuild(Particles& particles, const Box& box)
{
    const std::vector<Eigen::Vector3i> wrapped = wrapIntoBox(particles, box);
    const PairHistories history = keptHistories(pairs_, wrapped);

    double maxRadius = 0.0;
    for (double r : particles.radius) maxRadius = std::max(maxRadius, r);
    const LinkedCells grid = linkCells(particles, box, 2.0 * maxRadius + range_ + skin_);

    pairs_.clear();
    for (int i = 0; i < int(particles.size()); ++i)
    {
        const auto ci = grid.cellOf(particles.position[i]);
        for (int oz = -1; oz <= 1; ++oz)
            for (int oy = -1; oy <= 1; ++oy)
                for (int ox = -1; ox <= 1; ++ox)
                {
                    // With fewer than three cells along an axis, offsets that
                    // alias the same cell still differ in image, so no image
                    // pair is met twice
                    std::array<int, 3> cj, image;
                    if (!neighbourCell(grid, box, ci, {ox, oy, oz}, cj, image)) continue;
                    listPairsWithCell(particles, grid, i, cj, image, range_, skin_, history,
                                      pairs_);
                }
    }

    positionAtBuild_ = particles.position;
    ++builds_;
}

} // namespace fines::dem
