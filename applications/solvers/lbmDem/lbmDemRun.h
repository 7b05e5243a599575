// One lbmDem run (lbmDem.cpp describes its outputs): the constructor reads
// and checks the scene, builds the lattice and its coupling (with a fluid
// section) and, with a restart, reads the checkpoint; execute() runs the
// steps with their checks and outputs and ends with the summary.
#pragma once

#include "lbmDemCheckpoint.h"

#include "dem/demSystem.h"
#include "dem/particleTimeSeries.h"
#include "dem/scene.h"
#include "lbm/coupledSystem.h"
#include "lbm/fluidLattice.h"
#include "lbm/fluidSettings.h"
#include "lbm/immersedBoundary.h"

#include <nlohmann/json.hpp>

#include <array>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace fines::lbmDem
{

struct Arguments
{
    std::string scene;
    bool restart = false;
};

class Run
{
  public:
    //- Throws InputError (a std::invalid_argument) naming the scene or the
    //  checkpoint and the key when the input cannot be run
    explicit Run(const Arguments& args);

    //- The steps to time.end (from the checkpoint with a restart), the
    //  outputs and the summary. Returns 0 when the run completed, 2 when a
    //  check failed (the last good state then written out).
    int execute();

  private:
    // ---- Read and check
    void readScene();
    //- A given fluid.demSubSteps checked against eq (14)
    void checkGivenSubSteps(const dem::SceneSection& root) const;
    void buildFluid();
    //- The sub-steps of eq (14) must fit an int: the keys that set them named
    void checkSubStepCount() const;
    void countSteps();
    void restartFromCheckpoint();
    //- The run's bookkeeping and particle series from the checkpoint's
    void continueFrom(const CheckpointHeader& saved);

    // ---- The loop
    void printStart() const;
    void writeStart();
    //- One step with its checks and outputs; false when it failed (failure_)
    bool advance(long s);
    //- What a step that threw failed of, with the fluid's state if that is
    //  the cause
    std::string stepFailure(const std::exception& e, long s) const;
    void writeFields(std::int64_t step);
    void writeCheckpoint(const CheckpointHeader& h);
    //- The bookkeeping of the state after step s
    CheckpointHeader header(long s) const;
    //- Keeps the state after step s in memory as the last good one
    void remember(long s);

    // ---- Outputs and summary
    double now() const;
    //- Throughput of this invocation (the steps since the start or restart)
    double rate(double wall) const;
    void progress(double wall) const;
    nlohmann::json summary(double wall) const;
    //- Seconds of each part of the coupled steps and of the rest of the
    //  loop, of the wall time wall (summary.json's cost_s)
    nlohmann::json costBreakdown(double wall) const;
    //- The breakdown on the terminal, with each part's share
    void printCost(const nlohmann::json& cost) const;
    //- Writes the summary (and the last good state after a failure); the
    //  exit status
    int finish(double wall);

    Arguments args_;
    bool restart_ = false;
    double checkpointInterval_ = 0.0;
    std::optional<dem::Scene> scene_;
    std::optional<lbm::FluidSettings> settings_;
    std::optional<dem::DemSystem> system_;
    //- The user's fluid.demSubSteps; 0: from eq (14)
    int subSteps_ = 0;
    bool fluid_ = false;

    std::filesystem::path output_, seriesPath_, checkpointPath_;
    std::unique_ptr<lbm::FluidLattice> lattice_;
    std::unique_ptr<lbm::ImmersedBoundary> ib_;
    std::unique_ptr<lbm::CoupledSystem> coupled_;

    double dt_ = 0.0;
    long steps_ = 0, outputEvery_ = 0, vtkEvery_ = 0, checkpointEvery_ = 0, checkEvery_ = 0;
    std::int64_t cells_ = 0;
    std::array<double, 3> origin_{};

    //- The run's bookkeeping, as a checkpoint holds it
    CheckpointHeader state_;
    double machSeen_ = 0.0;
    int vtkFiles_ = 0;
    int checkpoints_ = 0;
    long first_ = 1;
    double restartedFrom_ = -1.0;
    std::optional<dem::ParticleTimeSeriesWriter> series_;

    //- The last state that passed the checks, kept in memory at every output
    //  and checkpoint (a copy of the particles and of the lattice's arrays,
    //  no file): a failed run writes it as lastGoodState.csv and
    //  checkpoint.bin
    std::optional<dem::DemSystem> lastGood_;
    lbm::FluidLattice::Snapshot lastGoodLattice_;
    CheckpointHeader lastGoodHeader_;

    std::string failure_;
};

} // namespace fines::lbmDem
