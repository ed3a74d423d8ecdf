#include "app/viewer/pipeline_runner.h"

#include <chrono>

#include "core/mesh/validate.h"

namespace bfree::viewer {
namespace {

std::string failure_of(const Pipeline& p) {
    for (int k = 0; k < kNumStages; ++k)
        if (p.record(Stage(k)).state == StageState::Failed)
            return std::string("stage ") + stage_name(Stage(k)) + " failed: " + p.record(Stage(k)).error;
    return "";
}

}  // namespace

PipelineRunner::~PipelineRunner() {
    cancel_ = true;
    if (worker_.joinable()) worker_.join();
}

bool PipelineRunner::submit(PipelineJob job) {
    if (!busy()) {
        start(std::move(job));
        return true;
    }
    if (job.pipeline) return false;
    cancel_ = true;
    queued_ = std::move(job);
    return true;
}

void PipelineRunner::start(PipelineJob job) {
    finished_ = false;
    cancel_ = false;
    progress_ = 0;
    stage_ = kCutting;
    worker_ = std::thread([this, j = std::move(job)]() mutable {
        outcome_ = run(std::move(j));
        finished_ = true;
    });
}

std::optional<PipelineOutcome> PipelineRunner::poll() {
    if (!worker_.joinable() || !finished_) return std::nullopt;
    worker_.join();
    std::optional<PipelineOutcome> out = std::move(outcome_);
    outcome_.reset();
    if (queued_) {
        PipelineJob next = std::move(*queued_);
        queued_.reset();
        start(std::move(next));
        if (out && out->cancelled) return std::nullopt;  // superseded
    }
    return out;
}

PipelineOutcome PipelineRunner::run(PipelineJob job) {
    const auto t0 = std::chrono::steady_clock::now();
    PipelineOutcome out;
    out.tag = job.tag;
    out.cut_revision = job.cut_revision;
    out.params = job.params;
    try {
        if (!job.pipeline) {
            out.rebuilt = true;
            out.edges = job.edges;
            job.disk = cut_along_edges(job.mesh, job.edges);
            const MeshReport report = inspect(job.disk.mesh);
            require_clean(report, job.name);
            require_disk(report, job.name, job.params.holes == Holes::Fill);
            job.pipeline = std::make_unique<Pipeline>(job.disk.mesh, job.params);
        }
        Pipeline& p = *job.pipeline;
        p.set_progress([this](Stage s, double f) {
            stage_ = int(s);
            progress_ = f;
            return !cancel_.load();
        });
        std::array<bool, kNumStages> was_done{};
        for (int k = 0; k < kNumStages; ++k) was_done[k] = p.done(Stage(k));
        if (job.mode == PipelineJob::Mode::Step) p.step();
        else p.run_all();
        p.set_progress(nullptr);
        stage_ = kMeasuring;  // run_to's last report names the last stage, done or skipped
        for (int k = 0; k < kNumStages; ++k) out.stages_computed += p.done(Stage(k)) && !was_done[k];
        out.cancelled = p.cancelled();
        out.error = failure_of(p);
        for (int k = 0; k < kNumStages; ++k) {
            out.records[k] = p.record(Stage(k));
            if (p.done(Stage(k)))
                out.distortion[k] = face_distortion(job.disk.mesh.V, job.disk.mesh.F, out.records[k].result.UV,
                                                    job.disk.mesh.F);
        }
        out.disk = std::move(job.disk);
        out.pipeline = std::move(job.pipeline);
    } catch (const std::exception& e) {
        out.error = e.what();
        out.pipeline.reset();
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

}  // namespace bfree::viewer
