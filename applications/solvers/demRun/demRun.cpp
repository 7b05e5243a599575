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
#include "cli/commandLine.h"
#include "cli/guardedMain.h"
#include "dem/particleTimeSeries.h"
#include "dem/progress.h"
#include "dem/scene.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

namespace fs = std::filesystem;
using namespace fines::dem;
namespace cli = fines::cli;

namespace
{

const char* const description =
    "Runs a DEM scene without fluid; the scene format, every key with its\n"
    "unit, is documented in src/dem/sceneFormat.md. To checkpoint and\n"
    "restart, run the same scene with lbmDem (-restart).";

//- What -restart says; in --help one sentence a line
const char* const noRestart =
    "demRun writes no checkpoint; run the scene with lbmDem, which runs a scene without a\n"
    "fluid section through the same DEM (the same particles.csv, byte for byte), writes\n"
    "checkpoint.bin (output.checkpointInterval, the end, a failure) and continues from it\n"
    "with: lbmDem <scene.json> -restart";

//- noRestart on one line
std::string oneLine(std::string text)
{
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text;
}

//- The command line: the scene file, or empty when demRun has nothing to run
//  and status says how it ends
struct CommandLine
{
    std::string scene;
    int status = cli::exitDone;
};

CommandLine readCommandLine(int argc, char* argv[])
{
    CLI::App app(description, "demRun");
    cli::setUsage(app, "Usage: demRun <scene.json>");
    CommandLine line;
    bool restart = false;
    app.add_option("scene", line.scene, "the scene file")->type_name("<scene.json>")->required();
    app.add_flag("--restart", restart, noRestart);
    try
    {
        cli::parse(app, argc, argv);
    }
    catch (const CLI::CallForHelp&)
    {
        std::cout << app.help();
        return {"", cli::exitDone};
    }
    catch (const CLI::ParseError& e)
    {
        // -restart with anything else still gets its explanation
        if (app.count("--restart") == 0)
        {
            std::cerr << "demRun: " << e.what() << " (see --help)\n";
            return {"", cli::exitBadInput};
        }
    }
    if (restart || app.count("--restart"))
    {
        std::cerr << "demRun: -restart: " << oneLine(noRestart) << '\n';
        return {"", cli::exitBadInput};
    }
    return line;
}

//- A scene and its system, checked for demRun; nothing when the input is bad
//  (the message printed)
struct Run
{
    Scene scene;
    DemSystem system;
    fs::path output;
};

std::optional<Run> readRun(const std::string& file)
{
    std::optional<Run> run;
    try
    {
        Scene scene = readScene(file);
        DemSystem system = buildSystem(scene);
        run.emplace(Run{std::move(scene), std::move(system), {}});
    }
    catch (const SceneError& e)
    {
        std::cerr << "demRun: " << e.what() << '\n';
        return std::nullopt;
    }
    if (!(run->scene.run.timeStep > 0.0))
    {
        std::cerr << "demRun: " << run->scene.file
                  << ": time.step: required by demRun (it ignores the fluid section, whose "
                     "lattice would give the step)\n";
        return std::nullopt;
    }
    // The first neighbour-list build and force evaluation check the scene
    // against the box (a periodic length shorter than the interaction reach,
    // 2 r_max + forces.dlvo.range + skin): the user's input, not a failure of
    // the run
    try
    {
        run->system.prepare();
    }
    catch (const std::runtime_error& e)
    {
        std::cerr << "demRun: " << run->scene.file
                  << ": the DEM cannot start on this scene (box.lo, box.hi, forces.dlvo.range, "
                     "the particles' radii): "
                  << e.what() << '\n';
        return std::nullopt;
    }
    run->output = fs::path(file).parent_path() / run->scene.run.outputDirectory;
    return run;
}

void progressLine(const DemSystem& system, double endTime, double wall)
{
    const double particleSteps = double(system.stepCount()) * double(system.particles().size());
    printProgress(system.time(), endTime, wall, wall > 0.0 ? particleSteps / wall : 0.0,
                  "particle-steps/s");
}

long stepsOf(const RunControl& run)
{
    return std::lround(run.endTime / run.timeStep);
}

long outputEveryOf(const RunControl& run)
{
    return std::max(1L, std::lround(run.outputInterval / run.timeStep));
}

void printStart(const Run& r)
{
    const RunControl& run = r.scene.run;
    const double bound = r.system.timeStepBound(run.lambda);
    std::ostringstream boundText;
    if (std::isfinite(bound)) boundText << r.system.stepBoundText(run.lambda);
    else boundText << "none: no contact or lubrication law, or no free particle";
    std::printf("demRun: %zu particles, %ld steps of %.4g s (step bound: %s), "
                "output every %ld steps to %s\n",
                r.system.particles().size(), stepsOf(run), run.timeStep, boundText.str().c_str(),
                outputEveryOf(run), r.output.string().c_str());
}

//- How the steps went: the failure's message (empty when completed), the
//  last state written, the wall time
struct Outcome
{
    std::string failure;
    DemSystem lastGood;
    double wall = 0.0;
};

//- The time loop: the particles written every output interval, a progress
//  line every progress interval; stops at the first failure of a step
Outcome runSteps(Run& r)
{
    const RunControl& run = r.scene.run;
    DemSystem& system = r.system;
    const long steps = stepsOf(run), outputEvery = outputEveryOf(run);
    ParticleTimeSeriesWriter series((r.output / "particles.csv").string());
    series.write(system);
    Outcome outcome{"", system, 0.0};

    const auto start = ProgressClock::now();
    auto lastProgress = start;
    for (long s = 1; s <= steps; ++s)
    {
        try
        {
            system.step(run.timeStep);
        }
        catch (const std::runtime_error& e)
        {
            outcome.failure = e.what();
            break;
        }
        if (s % outputEvery == 0 || s == steps)
        {
            series.write(system);
            outcome.lastGood = system;
        }
        if (secondsSince(lastProgress) >= run.progressInterval)
        {
            progressLine(system, run.endTime, secondsSince(start));
            lastProgress = ProgressClock::now();
        }
    }
    outcome.wall = secondsSince(start);
    return outcome;
}

void writeSummary(const std::string& sceneFile, const Run& r, const Outcome& outcome)
{
    const DemSystem& system = r.system;
    const double wall = outcome.wall;
    nlohmann::json summary;
    summary["scene"] = sceneFile;
    summary["particles"] = system.particles().size();
    summary["steps"] = system.stepCount();
    summary["timeStep_s"] = r.scene.run.timeStep;
    summary["simulatedTime_s"] = system.time();
    summary["wallTime_s"] = wall;
    summary["particleStepsPerSecond"] =
        wall > 0.0 ? double(system.stepCount()) * double(system.particles().size()) / wall : 0.0;
    summary["neighbourListBuilds"] = system.neighbours().builds();
    summary["kineticEnergy_J"] = system.kineticEnergy();
    summary["completed"] = outcome.failure.empty();
    if (!outcome.failure.empty()) summary["failure"] = outcome.failure;
    std::ofstream(r.output / "summary.json") << summary.dump(2) << '\n';
}

int demRun(int argc, char* argv[])
{
    const CommandLine line = readCommandLine(argc, argv);
    if (line.scene.empty()) return line.status;
    std::optional<Run> run = readRun(line.scene);
    if (!run) return cli::exitBadInput;
    fs::create_directories(run->output);
    printStart(*run);

    const Outcome outcome = runSteps(*run);
    writeSummary(line.scene, *run, outcome);
    if (!outcome.failure.empty())
    {
        const fs::path lastGood = run->output / "lastGoodState.csv";
        writeParticleState(outcome.lastGood, lastGood.string());
        std::cerr << "demRun: the run failed: " << outcome.failure << "\n"
                  << "demRun: the last good state (t = " << outcome.lastGood.time() << " s) is in "
                  << lastGood.string() << '\n';
        return cli::exitRunFailed;
    }
    progressLine(run->system, run->scene.run.endTime, outcome.wall);
    std::printf("demRun: done; %s, %s\n", (run->output / "particles.csv").string().c_str(),
                (run->output / "summary.json").string().c_str());
    return cli::exitDone;
}

} // namespace

int main(int argc, char* argv[])
{
    return cli::guardedMain("demRun", [&] { return demRun(argc, argv); });
}
