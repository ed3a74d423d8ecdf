#include "core/repair/rounds.h"

#include <algorithm>
#include <limits>
#include <tuple>

#include "core/error.h"
#include "core/metrics/boundary_intersections.h"
#include "core/repair/boundary_contact.h"
#include "core/repair/embedding.h"
#include "core/repair/straighten_curls.h"
#include "core/timing.h"

namespace bfree::repair_detail {
namespace {

// The round's problem without its scaffold: chart and hole fans only.
Augmented without_scaffold(const Augmented& round, int num_chart) {
    const int rows = num_chart + round.fans;
    Augmented a;
    a.fans = round.fans;
    a.free_chart = round.free_chart;
    a.X = round.X.topRows(rows);
    a.problem.free.assign(round.problem.free.begin(), round.problem.free.begin() + rows);
    std::vector<int> kept;
    for (int t = 0; t < round.problem.F.rows(); ++t)
        if (round.problem.F.row(t).maxCoeff() < rows) kept.push_back(t);
    a.problem.F.resize(int(kept.size()), 3);
    a.problem.weight.resize(int(kept.size()));
    for (int k = 0; k < int(kept.size()); ++k) {
        a.problem.F.row(k) = round.problem.F.row(kept[k]);
        a.problem.ref_inverse.push_back(round.problem.ref_inverse[kept[k]]);
        a.problem.weight[k] = round.problem.weight[kept[k]];
    }
    return a;
}

}  // namespace

void Rounds::next_round() {
    if (permission_.cancelled()) throw CancelledError("repaired: cancelled");
    if (permission_.past_deadline()) {
        log_ << "time limit reached; ";
        finished_ = true;
        return;
    }
    ++round_;
    const auto started = std::chrono::steady_clock::now();
    Problem r;
    if (!round_problem(r)) {
        finished_ = true;
        return;
    }
    const UntangleResult u = untangle(r.a.problem, r.a.X, round_params(r));
    take_outcome(std::move(r), u, started);
}

bool Rounds::round_problem(Problem& r) {
    const Mesh& mesh = in_.mesh;
    const Boundary& b = in_.boundary;
    const std::vector<char> region = grow_region(mesh.F, mesh.num_vertices(), faults_, b, rings_);
    // Outer crossings often come from folds at the boundary, which a first round without
    // the (costly) scaffold removes; later rounds add it, unless the crossings left are curls
    // of the outer loop (OUTER CURLS in rounds.h).
    RowMatrix2d start = start_;
    bool scaffold = faults_.outer_crossing && round_ > 1;
    r.curled = scaffold && in_.params.straighten_outer_curls && !curls_tried_ && straightened(start);
    if (r.curled) scaffold = false;
    // The scaffold moves only near the trouble while rounds improve, all of it after one that did not.
    r.a = augment(mesh, in_.X0, start, b, faults_, vertex_scales(mesh, in_.X0, faults_.bad_face), region, scaffold,
                  rounds_without_gain_ >= 1, in_.params);
    // A round this large is no longer local: the whole chart is SCAF's (whole_chart()).
    // Moving scaffold vertices count as well, as each costs what a chart vertex does.
    r.moving = int(std::count(r.a.problem.free.begin(), r.a.problem.free.end(), 1));
    if (r.a.free_chart > in_.params.local_share * mesh.num_vertices() ||
        r.moving > in_.params.moving_share * mesh.num_vertices()) {
        log_ << "round " << round_ << " would move " << r.moving << " vertices (" << r.a.free_chart << " of the chart's "
             << mesh.num_vertices() << "): left to the whole chart; ";
        return false;
    }
    // Until a round improves on the input, the chart's free part starts from an embedding;
    // later rounds go on from the best map so far, which is nearly valid.
    if (best_.faults == before_ && !embedded_start(r.a)) {
        log_ << "round " << round_ << " starts with over a third of its triangles inverted: left to the whole chart; ";
        return false;
    }
    return true;
}

UntangleParams Rounds::round_params(const Problem& r) const {
    const Boundary& b = in_.boundary;
    const int n = in_.mesh.num_vertices();
    UntangleParams params = untangle_params_;
    if (r.curled) {  // no scaffold keeps the outer loop simple, so each step must
        params.admissible = [&b, n](const RowMatrix2d& X) {
            return boundary_self_intersections(b.loops, b.faces, RowMatrix2d(X.topRows(n))).empty();
        };
        params.max_step = [&b](const RowMatrix2d& X, const RowMatrix2d& D) { return boundary_contact_step(b.loops, X, D); };
    }
    // A round still far more tangled than the best map after 5 eps updates will not beat it:
    // lion's first region (107 faults in the input) kept 700-870 of its triangles inverted
    // through all 25 (0.67 s). Given up at twice the best map's faults: lion's repair 1.09 ->
    // 0.63 s mean over repair_spread's 8 inputs, mech-holes-shark 0.52 -> 0.39 s (worst 0.99 ->
    // 0.41), man, bull and elk the same, and the 21-mesh table the same to 4 digits. A fresh
    // scaffold starts folded, so scaffold rounds get 10: man's second round can start with
    // 472 triangles inverted against 2 faults and end valid (12 left after 10), while in its
    // slow runs the scaffold rounds kept 100-380 of them for all 25 (1.2-4.8 s each). man's
    // repair 6.4 -> 5.0 s mean (worst 13.0 -> 8.7 s), elk's 0.24 -> 0.16 s (qc on the unflipped
    // faces -0.1% -> +0.4% of its input's), bull, lion and mech-holes-shark the same.
    params.hopeless_after = r.a.scaffold_vertices ? 10 : 5;
    params.hopeless_inverted = 2 * best_.faults;
    // A scaffold only keeps the chart from overlapping itself; once the chart has no fault
    // left (and is not blown up), its still folded scaffold triangles no longer matter.
    // Measured over 8 inputs each: elk 0.15 -> 0.13 s, man's runs that end in local rounds
    // 0.58-0.62 -> 0.51-0.56 s; qc on the unflipped faces +0.3% (man, elk).
    if (r.a.scaffold_vertices)
        params.done = [this, n](const RowMatrix2d& X) {
            RowMatrix2d chart = X.topRows(n);
            chart.col(0) *= in_.sign;
            const Check c = check(in_, chart);
            return fault_count(c.faults) == 0 && blown_up(in_, c.kept, false).empty();
        };
    return params;
}

void Rounds::take_outcome(Problem r, const UntangleResult& u, std::chrono::steady_clock::time_point started) {
    const Mesh& mesh = in_.mesh;
    RowMatrix2d candidate = r.a.X.topRows(mesh.num_vertices());
    candidate.col(0) *= in_.sign;
    Check c = check(in_, candidate);
    StageDiagnostics& d = c.faults;
    log_ << "round " << round_ << ": " << r.a.free_chart << " free vertices, " << r.a.fans << " hole fans, "
         << (r.a.scaffold_vertices ? std::to_string(r.a.scaffold_vertices) + " scaffold vertices (" +
                                         std::to_string(r.moving - r.a.free_chart - r.a.fans) + " moving)"
             : r.curled            ? "no scaffold (the outer loop's curls straightened)"
                                   : "no scaffold")
         << ", " << u.inner_iterations << " Newton steps" << (u.hopeless ? " (given up as hopeless)" : "") << ", "
         << fault_count(d) << " faults left, " << seconds_text(seconds_since(started)) << "; ";
    // Straightened curls that leave the faces around them over the bar are no repair
    // (fandisk's refined map: qc_mean +58% on the other faces): the round is taken back, and
    // the same round runs with the scaffold (measured: armadillo, whose round after it had
    // doubled its rings and moved the whole scaffold, 0.65 s).
    if (r.curled && !within_bar(in_, c.kept)) {
        log_ << "(taken back: the other faces over 10% more distorted); ";
        --round_;
        return;
    }
    add_faults(mesh, d, in_.boundary, in_.loop_of, faults_);  // the next round also frees what this one broke
    last_faults_ = fault_count(d);
    const std::string why = blown_up(in_, c.kept, false);
    const bool distorted = !why.empty();
    if (distorted) log_ << "(rejected: " << why << " on the other faces); ";
    const bool improved = last_faults_ < best_.faults && !distorted, worse = last_faults_ > best_.faults;
    rounds_without_gain_ = improved ? 0 : rounds_without_gain_ + 1;
    // eps stays small (UntangleParams::max_eps) while rounds improve; after two rounds that
    // did not, the next ones use the paper's full eps, which badly folded starts (a fresh
    // scaffold around a wound strip) need.
    if (rounds_without_gain_ >= 2) untangle_params_.max_eps = std::numeric_limits<double>::infinity();
    if (improved) {
        start_ = r.a.X.topRows(mesh.num_vertices());
        best_ = {fault_count(d), candidate, std::move(d), r.moving, "", std::make_shared<Augmented>(std::move(r.a))};
    }
    // A round that made things worse needed a wider region: grow it faster then (measured
    // on lion, whose first rounds all end with more faults than its input: 17 s -> 4.0 s,
    // unflipped area 0.92 -> 0.83; mech-holes-shark 0.59 -> 0.83 s, area 0.854 -> 0.827).
    // Not after a round that only kept the count: the refined bunny's last crossing then
    // took a 15K- and a 38K-vertex round.
    rings_ *= worse ? 4 : 2;
}

bool Rounds::straightened(RowMatrix2d& X) {
    curls_tried_ = true;
    const Boundary& b = in_.boundary;
    const std::vector<int>& outer = b.loops[b.outer];
    RowMatrix2d Y = X;
    if (straighten_curls(outer, in_.mesh.V, int(outer.size()) / 8, Y) <= 0) return false;
    if (!boundary_self_intersections(b.loops, b.faces, Y).empty()) return false;  // crossings with a hole stay
    X = std::move(Y);
    return true;
}

bool Rounds::embedded_start(Augmented& a) const {
    const Boundary& b = in_.boundary;
    std::vector<char> movable = a.problem.free;
    if (a.free_chart < in_.mesh.num_vertices()) std::fill(movable.end() - a.scaffold_vertices, movable.end(), 0);
    if (!a.scaffold_vertices)  // the outer loop is the only fixed ring then
        for (int v : b.loops[b.outer]) movable[v] = 0;
    if (!mean_value_start_ || !mean_value_embedding(a.problem, movable, a.X)) tutte_embedding(a.problem.F, movable, a.X);
    return in_.params.scaf_iterations == 0 || !hopeless_start(a);
}

Polished polish(const Setup& in, const Augmented& round, Permission& permission) {
    const Mesh& mesh = in.mesh;
    const int n = mesh.num_vertices();
    Augmented a = without_scaffold(round, n);
    const double s = global_scale(mesh, a.X.topRows(n));
    for (int f = 0; f < mesh.num_faces(); ++f) {
        const Eigen::Vector3i t = mesh.F.row(f).transpose();
        if (!a.problem.free[t[0]] && !a.problem.free[t[1]] && !a.problem.free[t[2]]) continue;
        std::tie(a.problem.ref_inverse[f], a.problem.weight[f]) =
            reference_3d(mesh.V.row(t[0]), mesh.V.row(t[1]), mesh.V.row(t[2]), s);
    }
    const Boundary& b = in.boundary;
    UntangleParams params;
    params.keep_going = [&] { return permission.keep_going(); };
    params.admissible = [&](const RowMatrix2d& X) { return boundary_self_intersections(b.loops, b.faces, X).empty(); };
    params.max_step = [&](const RowMatrix2d& X, const RowMatrix2d& D) { return boundary_contact_step(b.loops, X, D); };
    params.lambda = in.params.polish_area_weight;
    params.threads = 2;
    untangle(a.problem, a.X, params);
    RowMatrix2d candidate = a.X.topRows(n);
    candidate.col(0) *= in.sign;
    Check c = check(in, candidate);
    if (fault_count(c.faults) > 0) return {};
    return {std::move(candidate), std::move(c.faults), c.kept};
}

}  // namespace bfree::repair_detail
