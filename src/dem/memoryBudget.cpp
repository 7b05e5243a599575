#include "dem/memoryBudget.h"

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fines::dem
{

namespace
{

double readMachineMemory()
{
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    double kib = 0.0;
    while (meminfo >> key >> kib)
    {
        if (key == "MemTotal:") return kib * 1024.0;
        meminfo.ignore(256, '\n');
    }
    const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
    if (pages > 0 && pageSize > 0) return double(pages) * double(pageSize);
    // Unknown: no refusal; the allocation itself reports what does not fit
    return HUGE_VAL;
}

constexpr double gib = 1024.0 * 1024.0 * 1024.0;

} // namespace

double machineMemoryBytes()
{
    static const double bytes = readMachineMemory();
    return bytes;
}

double latticeMemoryBytes(double cells)
{
    constexpr double populations = 15 * sizeof(double);
    constexpr double fields = 4 * sizeof(double);
    return cells * (3.0 * populations + fields + 1.0);
}

double demMemoryBytes(double particles, double neighbourCells)
{
    // Particles: id, radius, mass, inertia, fixed, position, velocity, angular
    // velocity, image, four forces and two torques (about 260 bytes), and six
    // wall histories of 24 bytes
    constexpr double particleArrays = 260.0 + 6 * 24.0;
    // Neighbour list per particle: next, wrapped image, position at build;
    // a pair is about 48 bytes
    constexpr double listArrays = 4.0 + 12.0 + 24.0, pairs = 12 * 48.0;
    return particles * (2.0 * particleArrays + listArrays + pairs) + neighbourCells * sizeof(int);
}

void checkMemory(double bytes, const std::string& what, double available)
{
    if (std::isfinite(bytes) && bytes <= available) return;
    std::ostringstream msg;
    msg.precision(3);
    msg << what << " needs an estimated " << bytes / gib << " GiB of memory, more than this "
        << "machine's " << available / gib << " GiB";
    throw std::invalid_argument(msg.str());
}

} // namespace fines::dem
