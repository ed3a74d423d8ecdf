#include "app/io/report.h"

namespace bfree {

const char* holes_name(Holes h) { return h == Holes::Natural ? "natural" : "fill"; }
const char* weights_name(Weights w) { return w == Weights::Cotan ? "cotan" : "mean-value"; }
const char* tensor_name(Tensor t) { return t == Tensor::Inverse ? "inverse" : "literal"; }
const char* spacing_name(Spacing s) {
    return s == Spacing::ArcLength ? "arc-length" : s == Spacing::Uniform ? "uniform" : "sqrt-length";
}

const char* whole_chart_goal_name(WholeChartGoal g) { return g == WholeChartGoal::Settled ? "settled" : "input"; }

nlohmann::json to_json(const MeshReport& r) {
    nlohmann::json loops = nlohmann::json::array();
    for (const auto& l : r.boundary_loops) loops.push_back({{"vertices", l.vertices}, {"length", l.length}});
    return {{"vertices", r.vertices},
            {"faces", r.faces},
            {"edges", r.edges},
            {"components", r.components},
            {"boundary_loops", loops},
            {"euler_characteristic", r.euler_characteristic},
            {"genus", r.is_manifold() ? nlohmann::json(r.genus) : nlohmann::json()},  // null: not a manifold
            {"topology", r.topology()},
            {"non_manifold_edges", r.non_manifold_edges},
            {"inconsistent_edges", r.inconsistent_edges},
            {"non_manifold_vertices", r.non_manifold_vertices},
            {"zero_area_faces", r.zero_area_faces},
            {"duplicate_faces", r.duplicate_faces},
            {"unreferenced_vertices", r.unreferenced_vertices},
            {"non_finite_vertices", r.non_finite_vertices},
            {"huge_vertices", r.huge_vertices},
            {"openmesh_rejected_faces", r.openmesh_rejected_faces}};
}

nlohmann::json to_json(const DistortionSummary& s) {
    return {{"faces", s.faces},
            {"flipped", s.flipped},
            {"degenerate", s.degenerate},
            {"qc_mean", s.qc_mean},
            {"qc_p95", s.qc_p95},
            {"qc_max", s.qc_max},
            {"area_log_abs_mean", s.area_log_abs_mean},
            {"area_log_abs_p95", s.area_log_abs_p95},
            {"angle_err_mean_deg", s.angle_err_mean_deg},
            {"sym_dirichlet", s.sym_dirichlet},
            {"boundary_self_intersections", s.boundary_self_intersections}};
}

nlohmann::json to_json(const PipelineParams& p) {
    return {{"holes", holes_name(p.holes)},
            {"weights", weights_name(p.weights)},
            {"tensor", tensor_name(p.tensor)},
            {"spacing", spacing_name(p.spacing)},
            {"fixed_qh", p.fixed_qh},
            {"refine", {{"iterations", p.refine_iterations},
                        {"from", stage_name(p.refine_from)},
                        {"tolerance", p.refine_tolerance}}},
            {"repair", p.repair ? nlohmann::json{{"from", stage_name(p.repair_source())},
                                                  {"fallback", !p.repair_from.has_value()},  // earlier stages if it fails
                                                  {"polish", p.repair_polish},
                                                              {"whole_chart", whole_chart_goal_name(p.repair_whole_chart)}}
                              : nlohmann::json(false)}};
}

nlohmann::json stage_json(const Pipeline& pipeline, Stage stage) {
    const StageRecord& rec = pipeline.record(stage);
    nlohmann::json j = {{"name", stage_name(stage)}, {"state", state_name(rec.state)}};
    if (rec.state == StageState::Failed) j["error"] = rec.error;
    if (rec.state != StageState::Done) return j;
    const StageResult& r = rec.result;
    j["seconds"] = r.seconds;
    if (rec.source) j["from"] = stage_name(*rec.source);
    j["solve"] = {{"method", r.solve.method},
                  {"unknowns", r.solve.unknowns},
                  {"residual", r.solve.residual},
                  {"assemble_seconds", r.solve.assemble_seconds},
                  {"analyze_seconds", r.solve.analyze_seconds},
                  {"factor_seconds", r.solve.factor_seconds},
                  {"solve_seconds", r.solve.solve_seconds},
                  {"reused_analysis", r.solve.reused_analysis},
                  {"reused_factor", r.solve.reused_factor},
                  {"factored_during_previous_stage", r.solve.factored_ahead},
                  {"waited_for_factor_seconds", r.solve.waited_seconds}};
    j["metrics"] = to_json(rec.result.metrics);
    if (const auto& o = r.repair) {  // under the names repair_table.sh reads
        j["values"] = {{"faults_before", o->faults_before},
                       {"faults_after", o->faults_after},
                       {"unflipped_qc_mean_before", o->unflipped_before.qc_mean},
                       {"unflipped_qc_mean_after", o->unflipped_after.qc_mean},
                       {"unflipped_area_log_abs_mean_before", o->unflipped_before.area_log_abs_mean},
                       {"unflipped_area_log_abs_mean_after", o->unflipped_after.area_log_abs_mean}};
    }
    nlohmann::json diags = nlohmann::json::array();
    const StageDiagnostics& d = r.diagnostics;
    if (!d.flipped_faces.empty())
        diags.push_back({{"kind", "flipped_faces"}, {"count", d.flipped_faces.size()}, {"faces", d.flipped_faces}});
    if (!d.degenerate_faces.empty())
        diags.push_back({{"kind", "degenerate_faces"}, {"count", d.degenerate_faces.size()}, {"faces", d.degenerate_faces}});
    if (!d.boundary_crossings.empty()) {
        nlohmann::json pairs = nlohmann::json::array();
        for (const auto& [a, b] : d.boundary_crossings) pairs.push_back({a, b});
        diags.push_back({{"kind", "boundary_self_intersections"}, {"count", d.boundary_crossings.size()}, {"face_pairs", pairs}});
    }
    for (const std::string& note : d.notes) diags.push_back({{"kind", "note"}, {"message", note}});
    for (const std::string& w : d.warnings) diags.push_back({{"kind", "warning"}, {"message", w}});
    j["diagnostics"] = diags;
    return j;
}

}  // namespace bfree
