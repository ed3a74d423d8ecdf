#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/input.h"
#include "app/cli/outputs.h"
#include "app/cli/table.h"
#include "app/io/atomic_file.h"
#include "app/io/json_text.h"
#include "app/io/report.h"
#include "core/error.h"
#include "core/timing.h"

namespace bfree::cli {
namespace {

PipelineParams params_from(const Args& args) {
    PipelineParams p;
    p.holes = args.choice("--holes", {"natural", "fill"}) == "fill" ? Holes::Fill : Holes::Natural;
    p.weights = args.choice("--weights", {"cotan", "mean-value"}) == "mean-value" ? Weights::MeanValue : Weights::Cotan;
    p.tensor = args.choice("--tensor", {"inverse", "literal"}) == "literal" ? Tensor::Literal : Tensor::Inverse;
    p.fixed_qh = !args.has("--no-fixed-qh");
    const std::string spacing = args.choice("--spacing", {"arc-length", "uniform", "sqrt-length"});
    p.spacing = spacing == "uniform" ? Spacing::Uniform : spacing == "sqrt-length" ? Spacing::SqrtLength : Spacing::ArcLength;
    p.refine_iterations = args.integer("--refine", 0, 1);
    if ((args.has("--refine-from") || args.has("--refine-tol")) && !args.has("--refine"))
        throw UsageError("--refine-from and --refine-tol go with --refine N");
    p.refine_from = args.choice("--refine-from", {"free-conformal", "free-qh"}) == "free-qh" ? Stage::FreeQH
                                                                                            : Stage::FreeConformal;
    p.refine_tolerance = args.positive("--refine-tol", p.refine_tolerance);
    p.repair = args.has("--repair");
    p.repair_polish = !args.has("--no-polish");
    if (!p.repair_polish && !p.repair) throw UsageError("--no-polish goes with --repair");
    if (args.has("--whole-chart") && !p.repair) throw UsageError("--whole-chart goes with --repair");
    p.repair_whole_chart = args.choice("--whole-chart", {"settled", "input"}) == "input" ? WholeChartGoal::Input
                                                                                        : WholeChartGoal::Settled;
    if (args.has("--repair-from")) {
        if (!p.repair) throw UsageError("--repair-from goes with --repair");
        const std::string name = args.get("--repair-from");
        const auto from = stage_from_name(name);
        if (!from || int(*from) >= int(Stage::Repaired))
            throw UsageError("--repair-from must be circle|free-conformal|free-qh|fixed-qh|refined, got '" + name + "'");
        if (*from == Stage::FixedQH && !p.fixed_qh) throw UsageError("--repair-from fixed-qh contradicts --no-fixed-qh");
        if (*from == Stage::Refined && !p.refine_iterations) throw UsageError("--repair-from refined needs --refine N");
        p.repair_from = *from;
    }
    return p;
}

// The stage -o writes by default: the last one that runs.
Stage final_from(const Args& args, const PipelineParams& p) {
    const std::string name = args.get("--final", stage_name(p.last_stage()));
    const auto stage = stage_from_name(name);
    if (!stage) throw UsageError("--final must be circle|free-conformal|free-qh|fixed-qh|refined|repaired, got '" + name + "'");
    if (*stage == Stage::FixedQH && !p.fixed_qh) throw UsageError("--final fixed-qh contradicts --no-fixed-qh");
    if (*stage == Stage::Refined && !p.refine_iterations) throw UsageError("--final refined needs --refine N");
    if (*stage == Stage::Repaired && !p.repair) throw UsageError("--final repaired needs --repair");
    return *stage;
}

// --final S stops the pipeline at S: the stages asked for after it (--refine, --repair) do not
// run, which the user is told before the run.
void warn_stages_past_final(const Args& args, const PipelineParams& p, Stage final_stage) {
    auto warn = [&](const std::string& option, Stage stage) {
        if (int(stage) > int(final_stage))
            std::cerr << "bfree: warning: " << option << " does not run: --final " << stage_name(final_stage)
                      << " stops the pipeline there\n";
    };
    if (p.refine_iterations > 0) warn("--refine " + args.get("--refine", ""), Stage::Refined);
    if (p.repair) warn("--repair", Stage::Repaired);
}

// On a terminal, one line on stderr naming the stage that runs and the time so far, redrawn at
// most 4 times a second and cleared at the end: a repair can take seconds (cheese 25 s) with no
// other sign of life. Pipes and files (tests, scripts) get nothing.
class TerminalProgress {
  public:
    explicit TerminalProgress(Pipeline& p) : pipeline_(p), on_(::isatty(STDERR_FILENO) == 1) {
        if (!on_) return;
        pipeline_.set_progress([this](Stage s, double) {
            const double t = seconds_since(start_);
            if (t - shown_ >= 0.25) {
                std::fprintf(stderr, "\rbfree: %s, %.1f s   ", stage_name(s), t);
                shown_ = t;
                drawn_ = true;
            }
            return true;
        });
    }
    ~TerminalProgress() {
        if (!on_) return;
        pipeline_.set_progress(nullptr);
        if (drawn_) std::fprintf(stderr, "\r%60s\r", "");
    }
    TerminalProgress(const TerminalProgress&) = delete;
    TerminalProgress& operator=(const TerminalProgress&) = delete;

  private:
    Pipeline& pipeline_;
    bool on_, drawn_ = false;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    double shown_ = 0.0;
};

// The failed stage's error, or where the pipeline stopped.
[[noreturn]] void raise_failure(const Pipeline& pipeline, const Input& in, Stage final_stage) {
    for (int k = 0; k < kNumStages; ++k)
        if (pipeline.record(Stage(k)).state == StageState::Failed)
            throw SolverError(in.path + ": stage " + stage_name(Stage(k)) + " failed: " + pipeline.record(Stage(k)).error);
    throw SolverError(in.path + ": pipeline stopped before " + stage_name(final_stage));
}

// A stage that fell short (the repair left faults) still writes its map, but says so where a
// user looks, not only in the report.
void warn_shortfalls(const Pipeline& pipeline, const Input& in) {
    for (int k = 0; k < kNumStages; ++k)
        if (pipeline.record(Stage(k)).state == StageState::Done)
            for (const std::string& w : pipeline.record(Stage(k)).result.diagnostics.warnings)
                std::cerr << "bfree: warning: " << in.path << ": " << stage_name(Stage(k)) << ": " << w << "\n";
}

// Holes are where the paper's stages fold (README, "Method choices and known failure modes");
// where the final free-boundary map has faults and the cut leaves two holes or more, the cut that
// joins them to the outer loop is named; where the cut joined them all and the map has faults,
// leaving them free is. Returns the note (empty: none), for the report too.
std::string free_holes_note(const Pipeline& pipeline, const Input& in, const PipelineParams& params) {
    const std::string cut_open =
        holes_cut_fold_text(pipeline.records(), in.report.boundary_loops.size(), in.disk_report.boundary_loops.size());
    if (!cut_open.empty())
        return in.path + ": " + cut_open + "; many small holes can map better left free (" +
               (in.holes_cut_asked ? "drop --cut-holes" : "--cut FILE with a cut that leaves them free") + ")";
    const std::string folds = holes_fold_text(pipeline.records(), in.disk_report.boundary_loops.size(), params.holes);
    if (folds.empty()) return "";
    const bool cut = in.has_cut && in.cut_edges.rows() > 0;  // an automatic cut of a disk has none
    return (cut ? in.path + " cut by " + in.cut_source : in.path) + ": " + folds + (cut ? " after the cut" : "") +
           (cut && in.cut_origin == CutOrigin::File
                ? "; joining each to the outer loop in the cut file, or --auto-cut --cut-holes in place of --cut, "
                  "cuts them open"
                : "; --auto-cut --cut-holes joins them to the outer loop");
}

void write_report(const Args& args, const Input& in, const Pipeline& pipeline, const PipelineParams& params,
                  Stage final_stage, const std::string& holes_note, std::chrono::steady_clock::time_point t0) {
    nlohmann::json j;
    j["mesh"] = to_json(in.report);
    j["mesh"]["file"] = in.path;
    j["mesh"]["polygons_triangulated"] = in.file.polygons_triangulated;
    j["mesh"]["notes"] = in.file.notes;
    if (in.has_cut) j["cut"] = {{"source", in.cut_source}, {"edges", in.cut_edges.rows()}, {"after", to_json(in.disk_report)}};
    j["options"] = to_json(params);
    j["options"]["final"] = stage_name(final_stage);
    j["hints"] = holes_note.empty() ? nlohmann::json::array() : nlohmann::json::array({holes_note});
    j["stages"] = nlohmann::json::array();
    for (int k = 0; k < kNumStages; ++k) j["stages"].push_back(stage_json(pipeline, Stage(k)));
    j["solver"] = {{"symbolic_analyses", pipeline.analyses()}, {"numeric_factorizations", pipeline.factorizations()}};
    j["seconds_total"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    j["peak_rss_mb"] = usage.ru_maxrss / 1024.0;  // Linux reports kilobytes
    write_file_atomic(args.get("--report"), [&](std::ostream& out) { out << json_text(j, 2) << "\n"; });
    std::cout << "wrote " << args.get("--report") << " (report)\n";
}

}  // namespace

int cmd_param(int argc, char** argv) {
    const auto t0 = std::chrono::steady_clock::now();
    std::set<std::string> values = kCutValueOptions, flags = kCutFlags;
    values.insert({"-o", "--stages-dir", "--report", "--final", "--holes", "--weights", "--tensor", "--spacing",
                   "--refine", "--refine-from", "--refine-tol", "--repair-from", "--whole-chart"});
    flags.insert({"--no-fixed-qh", "--repair", "--no-polish"});
    values.insert(kExportValueOptions.begin(), kExportValueOptions.end());
    flags.insert(kExportFlags.begin(), kExportFlags.end());
    const Args args = parse_args(argc, argv, 2, values, flags);
    if (args.positional.size() != 1) throw UsageError("param takes one MESH");
    const PipelineParams params = params_from(args);
    const Stage final_stage = final_from(args, params);
    warn_stages_past_final(args, params, final_stage);
    check_export_args(args);

    const Input in = load_input(args.positional[0], cut_request(args));
    require_clean(in.report, in.path, in.file.origin);
    const std::string what = in.has_cut ? in.path + " cut by " + in.cut_source : in.path;
    if (in.has_cut && in.disk_report.boundary_loops.empty() && in.disk_report.is_manifold())
        throw TopologyError(what + ": the cut leaves the mesh closed (a path opens only the vertices between "
                                   "two of its edges; join at least two edges, or use --auto-cut)");
    require_disk(in.disk_report, what, params.holes == Holes::Fill);  // its messages name --auto-cut

    Pipeline pipeline(in.disk.mesh, params);
    bool ok = false;
    {
        const TerminalProgress progress(pipeline);
        ok = pipeline.run_to(final_stage);
    }
    std::cout << stage_table(pipeline);
    if (!ok) raise_failure(pipeline, in, final_stage);
    warn_shortfalls(pipeline, in);
    // Everything is computed and every output was checked writable; now write, each atomically.
    for (const std::string& note : in.file.notes) std::cout << "note: " << in.path << ": " << note << "\n";
    const std::string holes_note = free_holes_note(pipeline, in, params);
    if (!holes_note.empty()) std::cout << "note: " << holes_note << "\n";
    require_stdout();
    write_exports(args, in, pipeline, final_stage);
    if (args.has("--report")) write_report(args, in, pipeline, params, final_stage, holes_note, t0);
    return kExitOk;
}

}  // namespace bfree::cli
