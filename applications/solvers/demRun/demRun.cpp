// demRun: run a DEM scene without fluid (src/dem/sceneFormat.md).
//
// Writes, in the scene's output folder: particles.csv (the project's particle
// time series) at the output interval, summary.json at the end, and, if the run
// goes unstable, lastGoodState.csv with the last state that passed the checks.
// Exit status: 0 done, 1 bad input, 2 the run failed.
//
// demRun writes no checkpoint: lbmDem runs a scene without a fluid section
// through the same DEM, particles.csv identical byte for byte, and writes and
// restarts from checkpoint.bin (lbmDem scene.json -restart); demRun -restart
// says so rather than keeping a second copy of that bookkeeping.
#include "dem/particleTimeSeries.h"
#include "dem/progress.h"
#include "dem/scene.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

namespace fs = std::filesystem;
using namespace fines::dem;

namespace
{

void progressLine(const DemSystem& system, double endTime, double wall)
{
    const double particleSteps = double(system.stepCount())*double(system.particles().size());
    printProgress(system.time(), endTime, wall, wall > 0.0 ? particleSteps/wall : 0.0,
                  "particle-steps/s");
}

} // namespace

int main(int argc, char* argv[])
{
    for (int i = 1; i < argc; ++i)
    {
        if (std::string(argv[i]) == "-restart")
        {
            std::cerr << "demRun: -restart: demRun writes no checkpoint; run the scene with "
                         "lbmDem, which runs a scene without a fluid section through the same "
                         "DEM (the same particles.csv, byte for byte), writes checkpoint.bin "
                         "(output.checkpointInterval, the end, a failure) and continues from "
                         "it with: lbmDem <scene.json> -restart\n";
            return 1;
        }
    }
    if (argc != 2 || std::string(argv[1]) == "-help" || std::string(argv[1]) == "--help")
    {
        std::cout << "Usage: demRun <scene.json>\n"
                     "Runs a DEM scene without fluid; the scene format, every key with its\n"
                     "unit, is documented in src/dem/sceneFormat.md. To checkpoint and\n"
                     "restart, run the same scene with lbmDem (-restart).\n";
        return argc == 2 ? 0 : 1;
    }

    std::optional<Scene> scene;
    std::optional<DemSystem> system;
    try
    {
        scene = readScene(argv[1]);
        system = buildSystem(*scene);
    }
    catch (const SceneError& e)
    {
        std::cerr << "demRun: " << e.what() << '\n';
        return 1;
    }
    if (!(scene->run.timeStep > 0.0))
    {
        std::cerr << "demRun: " << scene->file
                  << ": time.step: required by demRun (it ignores the fluid section, whose "
                     "lattice would give the step)\n";
        return 1;
    }

    const RunControl& run = scene->run;
    const fs::path output = fs::path(argv[1]).parent_path() / run.outputDirectory;
    fs::create_directories(output);

    const long steps = std::lround(run.endTime/run.timeStep);
    const long outputEvery = std::max(1L, std::lround(run.outputInterval/run.timeStep));
    const double bound = system->timeStepBound(run.lambda);
    std::ostringstream boundText;
    if (std::isfinite(bound)) boundText << system->stepBoundText(run.lambda);
    else boundText << "none: no contact or lubrication law, or no free particle";
    std::printf("demRun: %zu particles, %ld steps of %.4g s (step bound: %s), "
                "output every %ld steps to %s\n",
                system->particles().size(), steps, run.timeStep, boundText.str().c_str(),
                outputEvery, output.string().c_str());

    ParticleTimeSeriesWriter series((output / "particles.csv").string());
    system->prepare();
    series.write(*system);
    DemSystem lastGood = *system;

    const auto start = ProgressClock::now();
    auto lastProgress = start;
    std::string failure;
    for (long s = 1; s <= steps; ++s)
    {
        try
        {
            system->step(run.timeStep);
        }
        catch (const std::runtime_error& e)
        {
            failure = e.what();
            break;
        }
        if (s % outputEvery == 0 || s == steps)
        {
            series.write(*system);
            lastGood = *system;
        }
        if (secondsSince(lastProgress) >= run.progressInterval)
        {
            progressLine(*system, run.endTime, secondsSince(start));
            lastProgress = ProgressClock::now();
        }
    }
    const double wall = secondsSince(start);

    nlohmann::json summary;
    summary["scene"] = argv[1];
    summary["particles"] = system->particles().size();
    summary["steps"] = system->stepCount();
    summary["timeStep_s"] = run.timeStep;
    summary["simulatedTime_s"] = system->time();
    summary["wallTime_s"] = wall;
    summary["particleStepsPerSecond"] =
        wall > 0.0 ? double(system->stepCount())*double(system->particles().size())/wall : 0.0;
    summary["neighbourListBuilds"] = system->neighbours().builds();
    summary["kineticEnergy_J"] = system->kineticEnergy();
    summary["completed"] = failure.empty();
    if (!failure.empty()) summary["failure"] = failure;
    std::ofstream(output / "summary.json") << summary.dump(2) << '\n';

    if (!failure.empty())
    {
        writeParticleState(lastGood, (output / "lastGoodState.csv").string());
        std::cerr << "demRun: the run failed: " << failure << "\n"
                  << "demRun: the last good state (t = " << lastGood.time()
                  << " s) is in " << (output / "lastGoodState.csv").string() << '\n';
        return 2;
    }
    progressLine(*system, run.endTime, wall);
    std::printf("demRun: done; %s, %s\n", (output / "particles.csv").string().c_str(),
                (output / "summary.json").string().c_str());
    return 0;
}
