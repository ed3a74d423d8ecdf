// repair_map: the two attempts' rounds (rounds.h), SCAF's whole chart (whole_chart.h), the
// choice between their maps and the polish.
#include "core/repair/repair.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <future>
#include <iomanip>
#include <sstream>

#include "core/error.h"
#include "core/metrics/boundary_intersections.h"
#include "core/metrics/distortion.h"
#include "core/param/boundary.h"
#include "core/repair/rounds.h"
#include "core/repair/setup.h"
#include "core/repair/whole_chart.h"
#include "core/timing.h"

namespace bfree {
namespace {

using namespace repair_detail;

constexpr double kSliverQC = 20.0;  // a UV sliver: qc above this

std::vector<int> loop_of_vertices(const Boundary& b, int num_vertices) {
    std::vector<int> loop_of(num_vertices, -1);
    for (int k = 0; k < int(b.loops.size()); ++k)
        for (int v : b.loops[k]) loop_of[v] = k;
    return loop_of;
}


// +1 when more faces are counter-clockwise in UV than clockwise, else -1.
double orientation_by_count(const Mesh& mesh, const RowMatrix2d& UV) {
    int balance = 0;
    for (int f = 0; f < mesh.num_faces(); ++f) {
        const double twice = twice_area(UV, mesh.F.row(f));
        balance += (twice > 0) - (twice < 0);
    }
    return balance >= 0 ? 1.0 : -1.0;
}

// X rotated and moved onto `target` (least squares over the vertices of the faces in `kept`),
// so that a map solved from scratch lies where the input did when the stages are compared side
// by side. A rigid motion: no distortion measure changes, but roundoff can make faults (placed()
// then keeps SCAF's own placement).
RowMatrix2d aligned(const Mesh& mesh, const RowMatrix2d& X, const RowMatrix2d& target, const std::vector<char>& kept) {
    std::vector<char> use(mesh.num_vertices(), 0);
    for (int f = 0; f < mesh.num_faces(); ++f)
        if (kept[f])
            for (int c = 0; c < 3; ++c) use[mesh.F(f, c)] = 1;
    Eigen::RowVector2d cx = Eigen::RowVector2d::Zero(), cy = Eigen::RowVector2d::Zero();
    int count = 0;
    for (int v = 0; v < mesh.num_vertices(); ++v)
        if (use[v] && target.row(v).allFinite()) cx += X.row(v), cy += target.row(v), ++count;
    if (count == 0) return X;
    cx /= count;
    cy /= count;
    double dot = 0.0, cross = 0.0;
    for (int v = 0; v < mesh.num_vertices(); ++v) {
        if (!use[v] || !target.row(v).allFinite()) continue;
        const Eigen::RowVector2d a = X.row(v) - cx, b = target.row(v) - cy;
        dot += a.dot(b);
        cross += a.x() * b.y() - a.y() * b.x();
    }
    const double angle = std::atan2(cross, dot);
    Eigen::Matrix2d R;
    R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    return ((X.rowwise() - cx) * R.transpose()).rowwise() + cy;
}

// SCAF's map, moved onto the input (aligned), with its check. SCAF's barrier can leave a boundary
// vertex a hair from an edge, or a face squeezed to det J 1e-21, and the rigid motion's roundoff
// then pushes it across: camel with 500 random one-face holes cut open came back with 2
// crossings. Then the map stays where SCAF left it, unless that one is blown up where the moved
// one is not (femur's squeezed face, flipped by the motion, leaves the other faces' qc_mean at
// 1.8; unflipped, at 10).
std::pair<RowMatrix2d, Check> placed(const Setup& in, const WholeChart& w) {
    RowMatrix2d input = in.X0;
    input.col(0) *= in.sign;
    RowMatrix2d X = aligned(in.mesh, w.UV, input, in.kept);
    Check c = check(in, X);
    if (fault_count(c.faults) == 0) return {std::move(X), std::move(c)};
    Check raw = check(in, w.UV);
    const bool blown = !blown_up(in, raw.kept, true).empty() && blown_up(in, c.kept, true).empty();
    if (fault_count(raw.faults) >= fault_count(c.faults) || blown) return {std::move(X), std::move(c)};
    return {w.UV, std::move(raw)};
}

// Replaces `best` (which has faults: SCAF runs only then) by SCAF's whole-chart map when that has
// fewer faults and is not blown up (the rounds' rule), or is valid and not collapsed
// (kCollapsedDirichlet): a blown-up but uncollapsed valid map is still a layout, which the Pipeline
// weighs against the earlier stages' repairs (measured: camel with 461 one-face holes cut open,
// SCAF's map at area_log_abs_mean 0.82 against the input's 0.21, symmetric Dirichlet 10, had been
// rejected, and the circle's map taken instead, at 2.87 and qc_mean 36.9). Logs it.
void take_whole_chart(const Setup& in, const WholeChart& w, Attempt& best, std::string& log) {
    auto [X, c] = placed(in, w);
    StageDiagnostics& d = c.faults;
    const std::string why = blown_up(in, c.kept, true);
    // Over all faces, as the Pipeline tests it (the slivers SCAF mended count).
    const bool only_valid =
        !why.empty() && fault_count(d) == 0 &&
        summarize(face_distortion(in.mesh.V, in.mesh.F, X, in.mesh.F, Measure::NoAngles), 0).sym_dirichlet <=
            kCollapsedDirichlet;
    const bool rejected = !why.empty() && !only_valid;
    // A start squeezed to det J 6e-20 (femur) leaves Newton no room; the note says so.
    std::ostringstream note;
    note << "whole chart (SCAF from a mean value embedding inside "
         << (w.input_loop ? "the input's outer loop" : "a circle")
         << (w.from_memo ? ", as an earlier stage's repair solved it" : "");
    if (w.input_loop && w.curls > 0) note << ", " << w.curls << " curls of it straightened";
    if (w.input_loop && w.unfolded > 0) note << ", " << w.unfolded << " folds there untangled";
    note << ", smallest det J " << std::setprecision(2) << w.start_min_det
         << (w.beside_rounds ? ", beside the other attempt's rounds" : "") << "): " << w.scaffolds << " scaffolds, ";
    if (w.area_weight > in.params.polish_area_weight) note << "area weight raised to " << w.area_weight << ", ";
    note << fault_count(d) << " faults left"
         << (rejected     ? " (rejected: " + why + " on the other faces)"
             : only_valid ? " (" + why + " on the other faces; taken, the only valid map)"
                          : "")
         << ", " << seconds_text(w.seconds) << "; ";
    log += note.str();
    if (fault_count(d) >= best.faults || rejected) return;
    const int fans = int(in.boundary.loops.size()) - 1;
    best = {fault_count(d), std::move(X), std::move(d), in.mesh.num_vertices() + fans, "", nullptr};
}

// Both attempts (see repair_map). Their first rounds run side by side on the two cores, the
// first attempt's round 2 too while the second's round 1 runs; the one whose last round left
// fewer faults goes on alone (the first on a tie; one whose round 1 was left to the whole chart
// hands over at once, whatever it counts), and the other resumes only if the leader runs out of
// rounds with faults left, with SCAF beside it (`whole`, when SCAF may run). When the first
// attempt reaches no fault, the second's round is stopped: the first wins a tie anyway. So every
// choice depends on the rounds' fault counts, never on which thread is faster. Measured: bull's
// first attempt needs 6 rounds and fails, its second is valid after 2 (0.13 s instead of 3 s);
// man's first round (0.02 s) leaves 1 fault, its round 2 ends valid in 0.06 s, where waiting for
// the second attempt's round 1 (300 Newton steps, 0.13-0.3 s) had set its time.
Attempt race_attempts(const Setup& in, bool try_second, Permission& permission, WholeChartBeside* whole, std::string& log) {
    Rounds first(in, false, permission), second(in, true, permission);
    first.set_threads(try_second ? 1 : 2);
    second.set_threads(1);
    auto done = [&](const Rounds& r) { return r.finished() || r.faults() == 0; };
    if (try_second && !done(first)) {
        std::future<void> other = std::async(std::launch::async, [&] { second.next_round(); });
        std::exception_ptr failure;
        try {
            first.next_round();
            // While the second attempt's round 1 runs, the first goes on with its round 2 (one
            // round is often quick and leaves one fault: man's 0.02 s against the second's 0.13 s).
            if (!done(first)) first.next_round();
            if (first.faults() == 0) second.abandon_round();
        } catch (...) {
            failure = std::current_exception();
            second.abandon_round();
        }
        other.get();  // rethrows the second attempt's CancelledError
        if (failure) std::rethrow_exception(failure);
    }
    Rounds* lead = !try_second || first.faults() == 0 ||
                           (second.faults() > 0 && first.last_faults() <= second.last_faults())
                       ? &first
                       : &second;
    Rounds* other = lead == &first ? &second : &first;
    lead->set_threads(2);
    other->set_threads(2);
    while (!done(*lead)) lead->next_round();
    if (lead->faults() > 0 && try_second && !done(*other)) {
        if (whole) {
            whole->start();
            other->set_threads(1);
        }
        while (!done(*other)) other->next_round();  // a CancelledError leaves ~WholeChartBeside to stop SCAF
        if (whole && other->faults() == 0) whole->finish();
        else if (whole) whole->use_both_cores();
    }
    const Attempt a = first.result(), b = second.result();
    log = "attempt 1: " + a.log;
    if (try_second) log += "attempt 2 (slivers aim for 3D): " + b.log;
    return try_second && b.faults < a.faults ? b : a;
}

}  // namespace

bool within_bar(const DistortionSummary& after, const DistortionSummary& before) {
    return after.qc_mean <= kDistortionBar * before.qc_mean &&
           after.area_log_abs_mean <= kDistortionBar * before.area_log_abs_mean;
}

bool kept_the_rest(const StageResult& repaired) {
    return !repaired.repair || within_bar(repaired.repair->unflipped_after, repaired.repair->unflipped_before);
}

namespace {

// The input and the checks every part shares (setup.h). Work counter-clockwise: mirror a
// clockwise map and mirror the result back. Counting faces tells the map's orientation even
// where a fold covers more area than the rest.
Setup make_setup(const Mesh& mesh, const RowMatrix2d& UV, const RepairParams& params, const FaceDistortion& fd,
                 const StageDiagnostics& input) {
    Setup in{mesh, params, find_boundary(mesh), {}, orientation_by_count(mesh, UV), UV, input, {}, {}, 0.0};
    in.loop_of = loop_of_vertices(in.boundary, mesh.num_vertices());
    in.X0.col(0) *= in.sign;
    in.sliver.assign(mesh.num_faces(), 0);
    for (int f = 0; f < mesh.num_faces(); ++f) in.sliver[f] = fd.qc[f] > kSliverQC;
    in.kept.assign(mesh.num_faces(), 1);
    for (int f : in.input.flipped_faces) in.kept[f] = 0;
    for (int f : in.input.degenerate_faces) in.kept[f] = 0;
    const DistortionSummary kept = summary_on(fd, in.kept);
    in.kept_area = kept.area_log_abs_mean;
    in.kept_qc = kept.qc_mean;
    return in;
}

// POLISH (repair.h) of a valid round's map, kept where it keeps the other faces within the bar.
void polish_best(const Setup& in, Permission& permission, Attempt& best, std::string& log) {
    const auto started = std::chrono::steady_clock::now();
    Polished polished = polish(in, *best.round, permission);
    const bool valid = polished.UV.rows() > 0;
    // Aiming for 3D at the chart's global scale can distort a small region whose map scale
    // differs (bull's first region: qc_mean on the other faces +0.1% unpolished, +27%
    // polished); such a polish is kept only where the unpolished map is no better.
    const bool kept = valid && (within_bar(in, polished.kept) || !within_bar(in, check(in, best.UV).kept));
    if (kept) {
        best.UV = std::move(polished.UV);
        best.diagnostics = std::move(polished.faults);
    }
    log += (!valid  ? "polish left a fault, not used, "
            : !kept ? "polish made the other faces over 10% more distorted, not used, "
                    : "polished, ") +
           seconds_text(seconds_since(started)) + "; ";
}

// r from the best map (or the input, where it is no better), with the values, notes and
// warnings the CLI and viewer show. was: the input's distortion on the faces that needed no repair.
void fill_result(const Setup& in, const DistortionSummary& was, Attempt best, std::string log, StageResult& r) {
    const Mesh& mesh = in.mesh;
    const int before = fault_count(in.input);
    // Rounds that end with faults left and slivers in place of folds are no repair at all.
    const std::string why = best.faults > 0 && best.faults < before ? blown_up(in, check(in, best.UV).kept, true) : "";
    if (!why.empty()) {
        log += "best map rejected (" + why + " on the other faces); ";
        best.faults = before;
    }
    // How much the faces that needed no repair changed (issue target: within 10%).
    DistortionSummary now = was;
    if (best.faults < before) {
        const FaceDistortion result = face_distortion(mesh.V, mesh.F, best.UV, mesh.F);
        r.UV = best.UV;
        r.diagnostics = best.diagnostics;
        r.metrics = summarize(result, int(best.diagnostics.boundary_crossings.size()));
        r.solve.unknowns = best.unknowns;
        now = summary_on(result, in.kept);
    }
    const int after = std::min(best.faults, before);
    r.repair = RepairOutcome{before, after, was, now};
    while (!log.empty() && (log.back() == ' ' || log.back() == ';')) log.pop_back();  // each part ends in "; "
    r.diagnostics.notes.push_back("repair: " + std::to_string(before) + " faults (flipped, degenerate, crossings) -> " +
                                  std::to_string(after) + (log.empty() ? "" : "; " + log));
    if (after > 0) r.diagnostics.warnings.push_back("repair incomplete: " + std::to_string(after) + " faults remain");
    // A valid map is returned even when the rest paid for it (blown_up() only catches blow-ups),
    // but the user is told (measured: elk's SCAF map at qc_mean +27%, before moving_share kept
    // its repair local; pig's rounds without the polish, area +21%).
    if (!within_bar(now, was)) {
        std::ostringstream w;
        w << std::setprecision(4) << "repair made the faces that needed none more distorted: qc_mean " << was.qc_mean
          << " -> " << now.qc_mean << ", area_log_abs_mean " << was.area_log_abs_mean << " -> " << now.area_log_abs_mean;
        r.diagnostics.warnings.push_back(w.str());
    }
}

}  // namespace

StageResult repair_map(const Mesh& mesh, const RowMatrix2d& UV, const RepairParams& params) {
    const auto t0 = std::chrono::steady_clock::now();
    StageResult r;
    r.solve.method = "none";
    const FaceDistortion fd = face_distortion(mesh.V, mesh.F, UV, mesh.F);
    r.diagnostics = diagnose(fd, boundary_self_intersections(mesh.F, UV), &r.metrics);
    r.UV = UV;
    if (fault_count(r.diagnostics) == 0) {
        r.repair = RepairOutcome{0, 0, r.metrics, r.metrics};  // every face unflipped, unchanged
        r.diagnostics.notes.push_back("repair: nothing to repair, map unchanged");
        r.seconds = seconds_since(t0);
        return r;
    }
    const Setup in = make_setup(mesh, UV, params, fd, r.diagnostics);
    // Every valid face aims for its own shape; when the input has flips, a second attempt lets
    // UV slivers aim for their 3D shape (measured: bull and pig need it, man does not).
    Permission permission(params, t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                           std::chrono::duration<double>(params.max_seconds)));
    // Without slivers the second attempt is the first one again.
    const bool flips = fault_count(in.input) > int(in.input.boundary_crossings.size()) &&
                       std::find(in.sliver.begin(), in.sliver.end(), 1) != in.sliver.end();
    std::string log;
    WholeChartBeside beside(in, permission);
    Attempt best = race_attempts(in, flips, permission, params.scaf_iterations > 0 ? &beside : nullptr, log);
    // A whole-chart solve started beside the rounds counts even past the deadline: it stopped
    // there with a valid map (SCAF's steps keep it injective).
    if (best.faults > 0 && params.scaf_iterations > 0 && (beside.started() || !permission.past_deadline())) {
        const std::atomic<int> both{2};
        const WholeChart w = beside.started() ? beside.get() : whole_chart(in, [&] { return permission.keep_going(); }, both);
        if (permission.cancelled()) throw CancelledError("repaired: cancelled");
        take_whole_chart(in, w, best, log);
    }
    if (best.faults == 0 && params.polish && best.round) polish_best(in, permission, best, log);
    fill_result(in, summary_on(fd, in.kept), std::move(best), std::move(log), r);
    r.seconds = seconds_since(t0);
    return r;
}

}  // namespace bfree
