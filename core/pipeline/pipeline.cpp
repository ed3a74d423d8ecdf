#include "core/pipeline/pipeline.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/error.h"
#include "core/param/boundary.h"
#include "core/param/circle_conformal.h"
#include "core/param/disk_geometry.h"
#include "core/param/free_conformal.h"
#include "core/param/hole_fill.h"
#include "core/param/quasi_harmonic.h"
#include "core/param/refine.h"
#include "core/repair/repair.h"
#include "core/timing.h"

namespace bfree {

const char* stage_name(Stage stage) {
    switch (stage) {
        case Stage::Circle: return "circle";
        case Stage::FreeConformal: return "free-conformal";
        case Stage::FreeQH: return "free-qh";
        case Stage::FixedQH: return "fixed-qh";
        case Stage::Refined: return "refined";
        case Stage::Repaired: return "repaired";
    }
    return "?";
}

std::optional<Stage> stage_from_name(const std::string& name) {
    for (int k = 0; k < kNumStages; ++k)
        if (name == stage_name(Stage(k))) return Stage(k);
    return std::nullopt;
}

const char* state_name(StageState state) {
    switch (state) {
        case StageState::Stale: return "stale";
        case StageState::Done: return "done";
        case StageState::Failed: return "failed";
        case StageState::Skipped: return "skipped";
    }
    return "?";
}

bool PipelineParams::runs(Stage s) const {
    return !((s == Stage::FixedQH && !fixed_qh) || (s == Stage::Refined && refine_iterations <= 0) ||
             (s == Stage::Repaired && !repair));
}

Stage PipelineParams::last_stage() const {
    if (repair) return Stage::Repaired;
    if (refine_iterations > 0) return Stage::Refined;
    return fixed_qh ? Stage::FixedQH : Stage::FreeQH;
}

Stage PipelineParams::repair_source() const {
    if (repair_from) return *repair_from;
    if (refine_iterations > 0) return Stage::Refined;
    return fixed_qh ? Stage::FixedQH : Stage::FreeQH;
}

// The power of two the pipeline divides a mesh by before it works on it (exactly, so the maps
// scale back bit for bit): 1 for meshes between 2^-20 and 2^40 across, whose maps stay as they
// were, else about the mesh's size. The solves and checks have absolute floors (a face area of
// 1e-300, products past 1e308): a grid scaled by 1e-20 had failed with "stiffness not finite", by
// 1e100 with "not positive definite", where the method itself is scale-free.
double work_scale(const Mesh& m) {
    const double size = bounding_diagonal(m);  // 0 for no vertices
    if (!std::isfinite(size) || !(size > 0.0) || (size >= std::ldexp(1.0, -20) && size <= std::ldexp(1.0, 40))) return 1.0;
    return std::ldexp(1.0, std::ilogb(size));
}

struct Pipeline::Impl {
    Mesh mesh;          // the one the stages work on: the caller's divided by `scale`
    Mesh input;         // the caller's, kept only where scale != 1
    double scale = 1.0;  // the maps in the records are the work maps times this

    void adopt(Mesh disk) {
        scale = work_scale(disk);
        if (scale == 1.0) {
            mesh = std::move(disk);
            input = Mesh{};
            return;
        }
        mesh = disk;
        mesh.V /= scale;
        input = std::move(disk);
    }
    PipelineParams params;
    Progress progress;
    std::array<StageRecord, kNumStages> records;
    // Stages 0-2 run on the work mesh (the hole-filled mesh with holes=fill); their full UVs
    // are kept here, the records hold only the original vertices.
    std::optional<FilledMesh> filled;
    std::array<RowMatrix2d, kNumStages> work_uv;
    std::unique_ptr<SolverCache> cache = std::make_unique<SolverCache>();
    // Boundary, assembly pattern and cot Laplacian of `mesh` and of the filled mesh, built when
    // a stage first needs them; the paper's four stages share them.
    std::unique_ptr<DiskGeometry> geometry, filled_geometry;
    double geometry_seconds = 0.0;  // building them, not yet counted in a stage's time
    bool cancelled = false;
    Stage repaired_from = Stage::FixedQH;  // the stage repair_stage() last repaired, for record_result()

    // Stages 0-2 see the filled mesh; stage 3 and those beyond the paper the real one.
    bool on_work_mesh(Stage s) const { return filled && int(s) < int(Stage::FixedQH); }
    RowMatrix2d original_uv(Stage s) const { return work_uv[int(s)].topRows(mesh.num_vertices()); }

    const DiskGeometry& disk(Stage s) { return on_work_mesh(s) ? built(filled_geometry, filled->mesh) : original_disk(); }
    const DiskGeometry& original_disk() { return built(geometry, mesh); }
    const DiskGeometry& built(std::unique_ptr<DiskGeometry>& slot, const Mesh& m) {
        if (!slot) {
            const auto t0 = std::chrono::steady_clock::now();
            slot = std::make_unique<DiskGeometry>(m);
            geometry_seconds += seconds_since(t0);
        }
        return *slot;
    }

    // The repair can run for seconds: it asks the progress callback between its rounds.
    RepairParams repair_params() const {
        RepairParams r;
        r.polish = params.repair_polish;
        r.whole_chart_goal = params.repair_whole_chart;
        if (progress) r.keep_going = [this] { return progress(Stage::Repaired, double(kNumStages - 1) / kNumStages); };
        return r;
    }

    bool switched_off(Stage s) const { return !params.runs(s); }

    void check_source(Stage s, Stage source) const {
        if (int(source) >= int(s)) throw InvalidInputError(std::string(stage_name(s)) + ": its source stage '" +
                                                         stage_name(source) + "' does not come before it");
        if (records[int(source)].state != StageState::Done)
            throw InvalidInputError(std::string(stage_name(s)) + ": its source stage '" + stage_name(source) +
                                    "' did not run (" + state_name(records[int(source)].state) + ")");
    }

    void mark_stale_from(int first) {
        for (int k = first; k < kNumStages; ++k) records[k] = StageRecord{};
    }

    void prepare_work_mesh() {
        filled.reset();
        filled_geometry.reset();
        if (params.holes != Holes::Fill || mesh.num_faces() == 0) return;
        const Boundary& b = original_disk().boundary();
        if (b.loops.size() > 1) filled = fill_holes(mesh, b);
    }

    // The stage's result, with the time spent building geometry for it counted as assembly.
    StageResult run_stage(Stage s) {
        geometry_seconds = 0.0;
        StageResult r = compute_stage(s);
        r.solve.assemble_seconds += geometry_seconds;
        r.seconds += geometry_seconds;
        return r;
    }

    StageResult compute_stage(Stage s) {
        switch (s) {
            case Stage::Circle:
                prepare_work_mesh();
                return circle_conformal(disk(s), CircleParams{params.weights, params.spacing}, cache.get());
            case Stage::FreeConformal: return free_conformal(disk(s), work_uv[0], cache.get());
            case Stage::FreeQH: return free_quasi_harmonic(disk(s), work_uv[1], params.tensor, cache.get());
            case Stage::FixedQH:
                return fixed_quasi_harmonic(disk(s), original_uv(Stage::FreeQH), params.tensor, cache.get());
            case Stage::Refined:
                if (params.refine_from != Stage::FreeConformal && params.refine_from != Stage::FreeQH)
                    throw InvalidInputError("refined: starts from free-conformal or free-qh, not " +
                                            std::string(stage_name(params.refine_from)));
                check_source(s, params.refine_from);
                return with_flip_warning(refine_arap(disk(s), original_uv(params.refine_from),
                                                     RefineParams{params.refine_iterations, params.refine_tolerance},
                                                     cache.get()),
                                         params.refine_from);
            case Stage::Repaired: return repair_stage();
        }
        throw InvalidInputError("Pipeline: unknown stage");
    }

    // ARAP's local steps can fold what its start had not (head: free-conformal's 20 flips, 116
    // after 5 steps): said, since a stage "beyond the paper" is expected to be better.
    StageResult with_flip_warning(StageResult r, Stage from) const {
        const size_t before = records[int(from)].result.diagnostics.flipped_faces.size();
        const size_t after = r.diagnostics.flipped_faces.size();
        if (after > before)
            r.diagnostics.warnings.push_back(std::to_string(after) + " flipped faces where its start, " + stage_name(from) +
                                             ", has " + std::to_string(before) + " (the repair stage removes them)");
        return r;
    }

    // The repair of the source stage's map. When that source is the default one (not asked for)
    // and its repair leaves faults, or is valid but squeezed (squeezed()), the earlier stages'
    // maps are repaired in turn, nearest first (one time limit for all):
    //   - after faults, the first valid one within the bar (kept_the_rest), else the first valid;
    //   - after a squeezed one, only one within the bar whose symmetric Dirichlet energy over all
    //     faces (METRICS.md: angles and areas in one number) is at least 10% below that repair's.
    // A warning names the stage taken and both maps' numbers. Measured: femur's fixed-qh squeezes
    // the shaft to det J 1e-21 (as stage 0 does), where SCAF's Newton steps cannot move, and 1 of
    // 160 faults stays; free-qh's repair starts SCAF as squeezed and ends valid at area +133%;
    // free-conformal's map is not squeezed and is valid after one local round.
    StageResult repair_stage() {
        const auto t0 = std::chrono::steady_clock::now();
        const Stage asked = params.repair_source();
        check_source(Stage::Repaired, asked);
        repaired_from = asked;
        RepairParams params_first = repair_params();
        params_first.circle_chart = make_circle_chart_memo();  // the tries below share it
        StageResult first = repair_map(mesh, original_uv(asked), params_first);
        const bool valid = fault_count(first.diagnostics) == 0;
        if (params.repair_from || (valid && !squeezed(first))) return first;
        std::string tried = std::string(stage_name(asked)) + "'s repair " +
                            (valid ? "left faces squeezed" : "left " + faults_text(first)) + " (" +
                            summary_text(first.metrics) + ", over all faces)";
        std::optional<StageResult> taken =
            repair_earlier_stage(asked, t0, valid ? &first : nullptr, params_first.circle_chart, tried);
        if (taken) {
            std::ostringstream w;
            w << std::setprecision(4) << "from " << stage_name(repaired_from) << "'s map instead"
              << (taken->repair && taken->repair->faults_before == 0 ? " (valid as it was)" : "") << ": " << tried << "; "
              << stage_name(repaired_from) << "'s, taken: " << summary_text(taken->metrics);
            taken->diagnostics.warnings.insert(taken->diagnostics.warnings.begin(), w.str());
        } else
            first.diagnostics.notes.push_back("repair: the earlier stages' maps were tried and not taken: " + tried);
        StageResult& r = taken ? *taken : first;
        r.seconds = seconds_since(t0);
        return std::move(r);
    }

    // repair_stage()'s tries, nearest first (repaired_from set to the stage of the map returned).
    // `valid_first`: the default source's repair when it was valid (then a try must beat it).
    // `tried` gets what each try did.
    std::optional<StageResult> repair_earlier_stage(Stage asked, std::chrono::steady_clock::time_point t0,
                                                    const StageResult* valid_first,
                                                    const std::shared_ptr<CircleChartMemo>& circle_chart,
                                                    std::string& tried) {
        std::optional<StageResult> valid;
        for (int k = int(asked) - 1; k >= 0; --k) {
            if (records[k].state != StageState::Done) continue;
            RepairParams rp = repair_params();
            rp.max_seconds -= seconds_since(t0);  // one time limit for all the tries
            rp.circle_chart = circle_chart;
            if (rp.max_seconds <= 0.0) {
                tried += "; the time limit was reached before " + std::string(stage_name(Stage(k))) + "'s";
                break;
            }
            StageResult r = repair_map(mesh, original_uv(Stage(k)), rp);
            const bool is_valid = fault_count(r.diagnostics) == 0, kept = is_valid && kept_the_rest(r);
            if (kept && (!valid_first || r.metrics.sym_dirichlet <= 0.9 * valid_first->metrics.sym_dirichlet)) {
                repaired_from = Stage(k);
                return r;
            }
            tried += std::string("; ") + stage_name(Stage(k)) + "'s " +
                     (!is_valid ? "left " + faults_text(r)
                      : kept    ? "was not 10% less distorted over all faces"
                                : "made its other faces more distorted") +
                     " (" + summary_text(r.metrics) + ")";
            if (is_valid && !valid && !valid_first) {
                repaired_from = Stage(k);
                valid = std::move(r);
            }
        }
        return valid;
    }

    // Valid but squeezed: the other faces past the bar and a symmetric Dirichlet energy over 100.
    // An isometry has 1, and a few extreme faces weigh in: the default repairs of 115 of the 117
    // CGAL meshes that run end at 1.0-73, mpi_triang at 1.3e4 within the bar, cheese's from the
    // circle at 5.2e3; femur's squeezed ones at 1e22-1e23. Not for every repair past the bar:
    // with --refine 20, ARAP's flips send 14 of the 117 to SCAF at over 10% more area, and SCAF
    // ends at nearly the same map from the other stages (pig, lion: within 4%), so trying them
    // took 2-6 times as long (mannequin-devil 1.2 -> 6.1 s) for femur alone.
    static bool squeezed(const StageResult& r) {
        return !kept_the_rest(r) && !(r.metrics.sym_dirichlet <= kSqueezedDirichlet);
    }

    static std::string summary_text(const DistortionSummary& m) {
        std::ostringstream o;
        // The viewer's table names (METRICS.md): qc_mean, area_log_abs_mean, sym_dirichlet.
        o << std::setprecision(4) << "QC mean " << m.qc_mean << ", |log A| mean " << m.area_log_abs_mean
          << ", symmetric Dirichlet " << m.sym_dirichlet;
        return o.str();
    }

    static std::string faults_text(const StageResult& r) {
        const int n = fault_count(r.diagnostics);
        return std::to_string(n) + (n == 1 ? " fault" : " faults");
    }

    void record_result(Stage s, StageResult result) {
        StageRecord& rec = records[int(s)];
        work_uv[int(s)] = result.UV;
        if (on_work_mesh(s)) {
            // Report on the original mesh only: the fan never reaches the output.
            result.UV = RowMatrix2d(result.UV.topRows(filled->original_vertices));
            const StageDiagnostics notes = result.diagnostics;
            result.diagnostics = diagnose(original_disk(), result.UV, &result.metrics);
            result.diagnostics.notes.insert(result.diagnostics.notes.begin(), notes.notes.begin(), notes.notes.end());
            result.diagnostics.warnings = notes.warnings;
        }
        if (scale != 1.0) result.UV *= scale;  // the caller's units (metrics are scale-free)
        rec.source = s == Stage::Repaired ? std::optional<Stage>(repaired_from) : std::nullopt;
        rec.result = std::move(result);
        rec.state = StageState::Done;
    }
};

Pipeline::Pipeline() : impl_(std::make_unique<Impl>()) {}
Pipeline::Pipeline(Mesh disk, PipelineParams params) : Pipeline() {
    impl_->adopt(std::move(disk));
    impl_->params = params;
}
Pipeline::~Pipeline() = default;
Pipeline::Pipeline(Pipeline&&) noexcept = default;
Pipeline& Pipeline::operator=(Pipeline&&) noexcept = default;

void Pipeline::set_mesh(Mesh disk) {
    impl_->adopt(std::move(disk));
    impl_->cache = std::make_unique<SolverCache>();  // the old mesh's patterns are useless now
    impl_->geometry.reset();
    impl_->filled_geometry.reset();
    impl_->mark_stale_from(0);
}

int first_stage_changed(const PipelineParams& p, const PipelineParams& old) {
    if (p.holes != old.holes || p.weights != old.weights || p.spacing != old.spacing) return 0;
    if (p.tensor != old.tensor) return 2;
    if (p.fixed_qh != old.fixed_qh) return 3;
    if (p.refine_iterations != old.refine_iterations || p.refine_from != old.refine_from ||
        p.refine_tolerance != old.refine_tolerance)
        return 4;
    if (p.repair != old.repair || p.repair_from != old.repair_from || p.repair_polish != old.repair_polish ||
        p.repair_whole_chart != old.repair_whole_chart)
        return 5;
    return kNumStages;
}

void Pipeline::set_params(const PipelineParams& p) {
    const int first = first_stage_changed(p, impl_->params);
    impl_->params = p;
    impl_->mark_stale_from(first);
}

void Pipeline::set_progress(Progress progress) { impl_->progress = std::move(progress); }
const Mesh& Pipeline::mesh() const { return impl_->scale == 1.0 ? impl_->mesh : impl_->input; }
const PipelineParams& Pipeline::params() const { return impl_->params; }
const StageRecord& Pipeline::record(Stage stage) const { return impl_->records[int(stage)]; }
const std::array<StageRecord, kNumStages>& Pipeline::records() const { return impl_->records; }
bool Pipeline::cancelled() const { return impl_->cancelled; }
int Pipeline::analyses() const { return impl_->cache->analyses(); }
int Pipeline::factorizations() const { return impl_->cache->factorizations(); }

bool Pipeline::step() {
    impl_->cancelled = false;
    for (int k = 0; k < kNumStages; ++k) {
        StageRecord& rec = impl_->records[k];
        if (rec.state == StageState::Done || rec.state == StageState::Skipped) continue;
        if (rec.state == StageState::Failed) return false;
        const Stage s = Stage(k);
        if (impl_->switched_off(s)) {
            rec.state = StageState::Skipped;
            return true;
        }
        if (impl_->progress && !impl_->progress(s, double(k) / kNumStages)) {
            impl_->cancelled = true;
            return false;
        }
        try {
            impl_->record_result(s, impl_->run_stage(s));
            return true;
        } catch (const CancelledError&) {
            rec = StageRecord{};
            impl_->cancelled = true;
            return false;
        } catch (const std::exception& e) {
            rec = StageRecord{};
            rec.state = StageState::Failed;
            rec.error = e.what();
            return false;
        }
    }
    return false;
}

bool Pipeline::run_to(Stage last) {
    auto finished = [&] {
        StageState st = record(last).state;
        return st == StageState::Done || st == StageState::Skipped;
    };
    while (!finished())
        if (!step()) break;
    // Stages after `last` that are switched off say so instead of staying stale.
    for (int k = int(last) + 1; k < kNumStages; ++k)
        if (impl_->switched_off(Stage(k)) && impl_->records[k].state == StageState::Stale)
            impl_->records[k].state = StageState::Skipped;
    if (finished() && impl_->progress) impl_->progress(last, 1.0);
    return finished();
}

namespace {

// "222 faults at fixed-qh" for the last of the paper's free-boundary maps that is done, where it
// has any; empty otherwise.
std::string free_stage_faults(const std::array<StageRecord, kNumStages>& records) {
    for (int k = int(Stage::FixedQH); k >= int(Stage::FreeQH); --k) {
        if (records[k].state != StageState::Done) continue;
        const int faults = fault_count(records[k].result.diagnostics);
        if (faults == 0) return "";
        return std::to_string(faults) + (faults == 1 ? " fault at " : " faults at ") + stage_name(Stage(k));
    }
    return "";
}

}  // namespace

std::string holes_fold_text(const std::array<StageRecord, kNumStages>& records, size_t loops, Holes holes) {
    const std::string faults = loops >= 3 ? free_stage_faults(records) : "";
    if (faults.empty()) return "";
    return faults + " with " + std::to_string(loops - 1) + " holes " + (holes == Holes::Fill ? "filled" : "free");
}

std::string holes_cut_fold_text(const std::array<StageRecord, kNumStages>& records, size_t loops_read, size_t loops_cut) {
    const std::string faults = loops_read >= 3 && loops_cut == 1 ? free_stage_faults(records) : "";
    if (faults.empty()) return "";
    return faults + " with its " + std::to_string(loops_read - 1) + " holes cut open";
}

std::optional<Stage> Pipeline::last_done() const {
    for (int k = kNumStages - 1; k >= 0; --k)
        if (impl_->records[k].state == StageState::Done) return Stage(k);
    return std::nullopt;
}

}  // namespace bfree
