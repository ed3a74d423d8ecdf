#pragma once
// Runs the pipeline on a background thread: a job works on its own copy of the inputs (or on a
// Pipeline handed over by move), the UI keeps showing the previous results, and the outcome is
// swapped in by poll() on the UI thread. A new job while one runs cancels it and waits its turn.
#include <array>
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "core/cut/cut_mesh.h"
#include "core/metrics/distortion.h"
#include "core/pipeline/pipeline.h"

namespace bfree::viewer {

struct PipelineJob {
    enum class Mode { RunAll, Step };
    Mode mode = Mode::RunAll;
    // Continue this pipeline (its disk in `disk`); when null, cut `mesh` along `edges` and
    // build a new pipeline with `params`.
    std::unique_ptr<Pipeline> pipeline;
    CutMesh disk;
    Mesh mesh;
    EdgeList edges = EdgeList(0, 2);
    PipelineParams params;
    std::string name;  // for messages: "bunny.off cut by 3 polylines"
    int tag = 0;       // handed back in the outcome: which document asked
    int cut_revision = -1;  // Document::cut_revision of the cut the disk comes from, handed back too
};

struct PipelineOutcome {
    std::unique_ptr<Pipeline> pipeline;  // null when the job failed before building one
    CutMesh disk;
    std::array<StageRecord, kNumStages> records;
    std::array<FaceDistortion, kNumStages> distortion;  // per Done stage
    std::string error;                                  // input refused, or a stage failed
    bool cancelled = false;
    double seconds = 0;
    int stages_computed = 0;  // by this run; the others were still valid from before
    int tag = 0;
    int cut_revision = -1;
    PipelineParams params;  // the job's
    bool rebuilt = false;  // the job cut the mesh anew, along `edges` (else it went on with its disk)
    EdgeList edges = EdgeList(0, 2);
};

class PipelineRunner {
  public:
    PipelineRunner() = default;
    ~PipelineRunner();
    PipelineRunner(const PipelineRunner&) = delete;
    PipelineRunner& operator=(const PipelineRunner&) = delete;

    // Starts `job`, or (when busy) cancels the running job and queues this one instead of any
    // job queued before. Jobs that continue a pipeline are refused while busy.
    bool submit(PipelineJob job);
    // Called once per frame: the finished outcome, if any (a cancelled job superseded by a
    // queued one is dropped). Starts the queued job.
    std::optional<PipelineOutcome> poll();
    void cancel() { cancel_ = true; }
    bool busy() const { return worker_.joinable(); }
    bool result_ready() const { return finished_; }  // the next poll() hands it over
    double progress() const { return progress_; }
    // The stage being computed; kCutting before the first, kMeasuring after the last (the maps'
    // distortion for the screen).
    static constexpr int kCutting = -1, kMeasuring = -2;
    int running_stage() const { return stage_; }

  private:
    void start(PipelineJob job);
    PipelineOutcome run(PipelineJob job);

    std::thread worker_;
    std::atomic<bool> finished_{false}, cancel_{false};
    std::atomic<double> progress_{0};
    std::atomic<int> stage_{-1};
    std::optional<PipelineOutcome> outcome_;  // written by the worker before finished_
    std::optional<PipelineJob> queued_;
};

}  // namespace bfree::viewer
