#include "dem/neighbourList.h"

#include "dem/memoryBudget.h"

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

} // namespace

NeighbourList::NeighbourList(double range, double skin) : range_(range), skin_(skin)
{
}

void NeighbourList::rebuild(Particles& particles, const Box& box)
{
    const int n = int(particles.size());
    const Vector3 length = box.length();

    // Wrap into the box; remember how far each particle wrapped this time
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

    // Old histories, keyed by the new images of the same physical pair:
    // image' = image + wrapped_j - wrapped_i
    std::unordered_map<PairImage, Vector3, PairImageHash> history;
    for (const NeighbourPair& old : pairs_)
    {
        if (old.tangentialDisplacement.squaredNorm() == 0.0) continue;
        std::array<int, 3> image;
        for (int a = 0; a < 3; ++a)
        {
            image[a] = old.image[a] + wrapped[old.j][a] - wrapped[old.i][a];
        }
        history[PairImage{old.i, old.j, image}] = old.tangentialDisplacement;
    }

    // Linked cells no smaller than the largest listing distance
    double maxRadius = 0.0;
    for (double r : particles.radius) maxRadius = std::max(maxRadius, r);
    const double reach = 2.0 * maxRadius + range_ + skin_;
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
    // Cells at least as large as the reach are all the search needs; more
    // than a few per particle only cost memory (tiny particles in a large box
    // would ask for billions)
    const long long cellLimit = std::max(64LL, 8LL * static_cast<long long>(particles.size()));
    while (static_cast<long long>(cells[0]) * cells[1] * cells[2] > cellLimit)
    {
        const int a = int(std::max_element(cells.begin(), cells.end()) - cells.begin());
        cells[a] = (cells[a] + 1) / 2;
    }
    checkMemory(demMemoryBytes(n, double(cells[0]) * cells[1] * cells[2]),
                "the DEM of " + std::to_string(n) + " particles");
    const auto cellOf = [&](const Vector3& x) {
        std::array<int, 3> c;
        for (int a = 0; a < 3; ++a)
        {
            c[a] = std::clamp(int(std::floor((x[a] - box.lo[a]) / length[a] * cells[a])), 0,
                              cells[a] - 1);
        }
        return c;
    };
    const int nCells = cells[0] * cells[1] * cells[2];
    std::vector<int> head(nCells, -1), next(n, -1);
    for (int p = n - 1; p >= 0; --p)
    {
        const auto c = cellOf(particles.position[p]);
        const int index = (c[2] * cells[1] + c[1]) * cells[0] + c[0];
        next[p] = head[index];
        head[index] = p;
    }

    pairs_.clear();
    for (int i = 0; i < n; ++i)
    {
        const auto ci = cellOf(particles.position[i]);
        for (int oz = -1; oz <= 1; ++oz)
            for (int oy = -1; oy <= 1; ++oy)
                for (int ox = -1; ox <= 1; ++ox)
                {
                    // Neighbour cell and the periodic image it lies in; with fewer
                    // than three cells along an axis, offsets that alias the same cell
                    // still differ in image, so no image pair is met twice
                    const std::array<int, 3> offset{ox, oy, oz};
                    std::array<int, 3> cj, image;
                    bool outside = false;
                    for (int a = 0; a < 3; ++a)
                    {
                        const int u = ci[a] + offset[a];
                        image[a] = int(std::floor(double(u) / cells[a]));
                        cj[a] = u - image[a] * cells[a];
                        if (image[a] != 0 && !box.periodic(a)) outside = true;
                    }
                    if (outside) continue;
                    const Vector3 s(image[0] * length.x(), image[1] * length.y(),
                                    image[2] * length.z());
                    const bool selfImagePositive =
                        image[0] > 0
                        || (image[0] == 0 && (image[1] > 0 || (image[1] == 0 && image[2] > 0)));
                    for (int j = head[(cj[2] * cells[1] + cj[1]) * cells[0] + cj[0]]; j >= 0;
                         j = next[j])
                    {
                        if (j < i || (j == i && !selfImagePositive)) continue;
                        if (particles.fixed[i] && particles.fixed[j]) continue;
                        const double listing =
                            particles.radius[i] + particles.radius[j] + range_ + skin_;
                        if ((particles.position[j] + s - particles.position[i]).squaredNorm()
                            >= listing * listing)
                        {
                            continue;
                        }
                        NeighbourPair pair{
                            i,
                            j,
                            {std::int8_t(image[0]), std::int8_t(image[1]), std::int8_t(image[2])},
                            image[0] != 0 || image[1] != 0 || image[2] != 0};
                        if (!history.empty())
                        {
                            const auto found = history.find(PairImage{i, j, image});
                            if (found != history.end()) pair.tangentialDisplacement = found->second;
                        }
                        pairs_.push_back(pair);
                    }
                }
    }

    positionAtBuild_ = particles.position;
    ++builds_;
}

} // namespace fines::dem
