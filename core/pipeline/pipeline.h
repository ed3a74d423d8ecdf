#pragma once
// Orchestration of the four stages of METHOD.md and the two beyond it (refined, repaired). Keeps every stage's result side by side,
// marks later stages stale when the mesh or a parameter changes, runs step() / run_to(),
// never throws from running (a failure is recorded with its message), reports progress and
// honours cancel. The CLI and the viewer share this class.
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/metrics/distortion.h"
#include "core/param/options.h"
#include "core/param/stage_result.h"
#include "core/repair/repair.h"

namespace bfree {

// The paper's four stages, then two beyond it: `Refined` (more local/global steps from stage 1
// or 2, core/param/refine.h) and `Repaired` (foldover and overlap repair of any stage's map,
// core/repair/repair.h). Both are Skipped unless asked for, and never feed the paper's stages.
enum class Stage { Circle = 0, FreeConformal = 1, FreeQH = 2, FixedQH = 3, Refined = 4, Repaired = 5 };
constexpr int kNumStages = 6;
constexpr int kNumPaperStages = 4;

// "circle", "free-conformal", "free-qh", "fixed-qh", "refined", "repaired"
const char* stage_name(Stage stage);
std::optional<Stage> stage_from_name(const std::string& name);

struct PipelineParams {
    Holes holes = Holes::Natural;
    Weights weights = Weights::Cotan;
    Tensor tensor = Tensor::Inverse;
    Spacing spacing = Spacing::ArcLength;
    bool fixed_qh = true;  // run stage 3
    int refine_iterations = 0;           // 0: no Refined stage
    Stage refine_from = Stage::FreeConformal;  // FreeConformal or FreeQH
    double refine_tolerance = 1e-3;
    bool repair = false;
    bool repair_polish = true;           // RepairParams::polish: the repaired region then aims for its 3D shape
    WholeChartGoal repair_whole_chart = WholeChartGoal::Settled;  // RepairParams::whole_chart_goal
    std::optional<Stage> repair_from;    // default: the last stage before Repaired that runs

    // The stage whose map the repair takes.
    Stage repair_source() const;
    // The last stage these options run: the CLI's default --final, the viewer's default export.
    Stage last_stage() const;
    // Whether these options run `stage`: fixed-qh, refined and repaired can be switched off
    // (their records are then Skipped).
    bool runs(Stage stage) const;
};

// The first stage whose result depends on an option that differs between a and b, as an index
// (kNumStages: none does). Pipeline::set_params recomputes from there.
int first_stage_changed(const PipelineParams& a, const PipelineParams& b);

enum class StageState { Stale, Done, Failed, Skipped };
const char* state_name(StageState state);

struct StageRecord {
    StageState state = StageState::Stale;
    std::string error;        // when Failed
    StageResult result;       // when Done: UV on the pipeline's mesh, solve info, diagnostics
    // When Done, for Repaired: the stage whose map it repaired. That is repair_source(), or an
    // earlier stage when the default source's repair left faults or squeezed faces
    // (Impl::repair_stage).
    std::optional<Stage> source;
};

class Pipeline {
  public:
    // Called before each stage runs with the stage and the fraction of the run done so far;
    // return false to cancel (the stage stays Stale).
    using Progress = std::function<bool(Stage, double)>;

    Pipeline();
    // disk: a disk-like mesh (holes allowed), e.g. the output of a cut.
    explicit Pipeline(Mesh disk, PipelineParams params = {});
    ~Pipeline();
    Pipeline(Pipeline&&) noexcept;
    Pipeline& operator=(Pipeline&&) noexcept;

    void set_mesh(Mesh disk);                       // every stage stale
    void set_params(const PipelineParams& params);  // stale from the first affected stage
    void set_progress(Progress progress);

    const Mesh& mesh() const;
    const PipelineParams& params() const;
    const StageRecord& record(Stage stage) const;
    const std::array<StageRecord, kNumStages>& records() const;
    bool done(Stage stage) const { return record(stage).state == StageState::Done; }

    // Runs the first stale stage. False when nothing was left, it failed, or it was cancelled.
    bool step();
    // Runs stages up to `last`. True when `last` ends Done or Skipped.
    bool run_to(Stage last);
    bool run_all() { return run_to(Stage::Repaired); }

    // Last stage that is Done, if any.
    std::optional<Stage> last_done() const;
    // Whether the last run stopped because progress returned false.
    bool cancelled() const;
    // Number of CHOLMOD symbolic analyses / numeric factorizations so far.
    int analyses() const;
    int factorizations() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// "222 faults at fixed-qh with 6 holes free" ("filled" with Holes::Fill) where the last of the
// paper's free-boundary maps that is done (fixed-qh, else free-qh) has faults (flipped, degenerate,
// boundary crossings) and the disk it ran on has `loops` >= 3 boundary loops: holes are where the
// stages fold (README, "Method choices and known failure modes"), so the CLI and the viewer name
// the cut that joins them. Empty otherwise.
std::string holes_fold_text(const std::array<StageRecord, kNumStages>& records, size_t loops, Holes holes);

// "99 faults at fixed-qh with its 1600 holes cut open", the same where the cut joined every hole
// of the mesh as read (`loops_read` >= 3 boundary loops, one left on the disk, `loops_cut`) to
// the outer loop: cut open, many small holes can fold where free they do not (the 1,600-hole
// plane: 0 faults free, 1,870 cut), so both name the other way. Empty otherwise.
std::string holes_cut_fold_text(const std::array<StageRecord, kNumStages>& records, size_t loops_read, size_t loops_cut);

}  // namespace bfree
