// The progress line of the project's drivers (demRun, lbmDem): simulated time,
// percentage, wall time elapsed and left, and a throughput, e.g.
//     t = 0.0001 s ( 50.0%), 2.0 s elapsed, 2.0 s left, 3.1e+06 particle-steps/s
// and, at the end of a run, where its time went (lbmDem, resolvedDemFoam):
//     lbmDem: where the time went (37.1 s): fluidSweep 23.2 s (62.4%), ...
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace fines::dem
{

using ProgressClock = std::chrono::steady_clock;

//- Wall-clock seconds since a time point
inline double secondsSince(ProgressClock::time_point since)
{
    return std::chrono::duration<double>(ProgressClock::now() - since).count();
}

//- Prints one progress line to stdout and flushes it. time, endTime: simulated
//  [s]; wall: wall-clock seconds so far; rate in rateUnit (e.g.
//  "particle-steps/s", "MLUPS")
inline void printProgress(double time, double endTime, double wall, double rate,
                          const char* rateUnit)
{
    const double fraction = time / endTime;
    // At the end the last step's time may pass endTime by a rounding, which
    // must not print as "-0.0 s left"
    const double left = fraction > 0.0 ? std::max(0.0, wall * (1.0 - fraction) / fraction) : 0.0;
    std::printf("t = %.6g s (%5.1f%%), %.1f s elapsed, %.1f s left, %.3g %s\n", time,
                100.0 * fraction, wall, left, rate, rateUnit);
    std::fflush(stdout);
}

//- Adds the seconds from since to now to part; now becomes the next since.
//  Consecutive calls share a run's time out among its parts.
inline void chargeSince(double& part, ProgressClock::time_point& since)
{
    const ProgressClock::time_point now = ProgressClock::now();
    part += std::chrono::duration<double>(now - since).count();
    since = now;
}

//- The parts of a run's wall time, each with its seconds
using CostParts = std::vector<std::pair<std::string, double>>;

//- One line: each part's seconds and its share of wall
inline void printCostBreakdown(const char* program, double wall, const CostParts& parts)
{
    if (!(wall > 0.0)) return;
    std::printf("%s: where the time went (%.1f s)", program, wall);
    const char* separator = ": ";
    for (const auto& [name, seconds] : parts)
    {
        std::printf("%s%s %.1f s (%.1f%%)", separator, name.c_str(), seconds,
                    100.0 * seconds / wall);
        separator = ", ";
    }
    std::printf("\n");
    std::fflush(stdout);
}

} // namespace fines::dem
