#include "core/repair/whole_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/repair/embedding.h"
#include "core/repair/region.h"
#include "core/repair/scaffold.h"
#include "core/repair/straighten_curls.h"
#include "core/repair/untangle.h"
#include "core/timing.h"

namespace bfree {

// SCAF's first settled run from the circle, at unit scale (repair.h).
struct CircleChartMemo {
    struct Chart {
        RowMatrix2d UV;  // chart and fan centres, divided by the input's global scale
        int scaffolds = 0;
        double start_min_det = 0.0;
    };
    std::optional<Chart> chart;
};

std::shared_ptr<CircleChartMemo> make_circle_chart_memo() { return std::make_shared<CircleChartMemo>(); }

}  // namespace bfree

namespace bfree::repair_detail {
namespace {

// Inside a concave loop the mean value embedding can fold, near the loop's reflex corners:
// untangled there (the folds and 3 rings around them, and the corners of a fold that has no
// other vertex: an ear of the loop), the rest fixed; `folded` triangles of `det` are not positive.
// True when every triangle ends positive.
// Measured: man's slow path, 19 folds, 7 eps updates, then SCAF from there instead of the
// circle (below); anchor 52 folds, 4 updates.
bool unfold_near(const Setup& in, const Augmented& a, const Eigen::VectorXd& det, int folded,
                 const std::vector<char>& movable, const std::function<bool()>& keep_going, int threads,
                 RowMatrix2d& X) {
    const RowMatrix3i& F = a.problem.F;
    Faults folds{std::vector<char>(size_t(det.size()), 0), {}, std::vector<char>(in.boundary.loops.size(), 0), false};
    std::vector<char> unpinned = movable;
    for (int t = 0; t < det.size(); ++t) {
        if (det[t] > 0) continue;
        folds.bad_face[t] = 1;
        if (!movable[F(t, 0)] && !movable[F(t, 1)] && !movable[F(t, 2)])
            for (int c = 0; c < 3; ++c) unpinned[F(t, c)] = 1;
    }
    const std::vector<char> region = grow_region(F, int(X.rows()), folds, in.boundary, 3);
    UntangleProblem p = a.problem;
    for (size_t v = 0; v < p.free.size(); ++v) p.free[v] = region[v] && unpinned[v];
    // Not local any more, or not untangling quickly: the circle is the better bet (cheese: 3,657
    // folds, 500 Newton steps for nothing).
    if (std::count(p.free.begin(), p.free.end(), 1) > in.params.local_share * in.mesh.num_vertices()) return false;
    UntangleParams params;
    params.keep_going = keep_going;
    params.threads = threads;
    params.max_outer = 8;
    params.hopeless_inverted = folded / 2;
    const UntangleResult r = untangle(p, X, params);
    return r.untangled && jacobian_determinants(a.problem, X).minCoeff() > 0;
}

// Floater's mean value embedding of everything but the outer loop, which stays where X has
// it; true when that map is valid: every chart and fan triangle positive and no boundary
// crossing (then it is injective: a locally injective disk with a simple outer loop).
// `unfolded`: the folds unfold_near() removed.
bool embedded_inside(const Setup& in, const Augmented& a, const std::function<bool()>& keep_going, int threads,
                     RowMatrix2d& X, int& unfolded) {
    std::vector<char> movable(X.rows(), 1);
    for (int v : in.boundary.loops[in.boundary.outer]) movable[v] = 0;
    if (!mean_value_embedding(a.problem, movable, X)) return false;
    const Eigen::VectorXd det = jacobian_determinants(a.problem, X);
    unfolded = int((!(det.array() > 0)).count());  // NaN counts as a fold
    if (unfolded > 0 && !unfold_near(in, a, det, unfolded, movable, keep_going, threads, X)) return false;
    RowMatrix2d chart = X.topRows(in.mesh.num_vertices());
    chart.col(0) *= in.sign;
    return fault_count(check(in, chart).faults) == 0;
}

// The whole chart, hole fans included, every face aiming for its 3D shape at the input's global
// scale, placed validly, the start SCAF needs: by Floater's mean value embedding inside the
// input's own outer loop when that is valid (the input's loop is already near SCAF's end), else
// inside a circle, where it is valid always (Floater 2003; Tutte's uniform embedding if that
// solve fails). Measured on the CGAL meshes that reach SCAF, SCAF's part of the repair:
//   - mean value against Tutte, both inside the circle: lion 0.55 -> 0.35 s (smallest det J
//     4e-7 -> 1e-4, 3 -> 2 scaffolds), mech-holes-shark 0.35 -> 0.32 s, couplingdown 0.53 ->
//     0.42 s, anchor 0.10 -> 0.07 s, turbine 3.9-5.1 -> 3.5-4.1 s, man's slow path 9 -> 8
//     scaffolds; pig and elephant-with-holes the same; the maps the same to 3 digits. cheese's
//     SCAF, rejected either way, now makes headway for 8 scaffolds (3.7 s, not 0.4);
//   - the input's loop, where valid: lion 2 scaffolds still (0.47 -> 0.31 s), mech-holes-shark
//     2 -> 1 (0.33 -> 0.17 s), pig 5 -> 3 (0.061 -> 0.034 s, qc on the unflipped faces 2.1528
//     -> 2.1509, area 0.7649 -> 0.7663); it folded on elephant-with-holes, couplingdown, anchor,
//     turbine and femur, and man's slow path had a crossing in it;
//   - the loop's curls straightened and the embedding's folds untangled first: man's slow path
//     8 -> 5 scaffolds (SCAF 5.5 -> 3.8 s), anchor 4 -> 3, femur inside its loop too (1 fault
//     left, not 160); elephant-with-holes, couplingdown and turbine still start in the circle.
// Sets w.input_loop, w.curls and w.unfolded.
Augmented whole_chart_start(const Setup& in, const std::function<bool()>& keep_going, int threads, WholeChart& w) {
    const Mesh& mesh = in.mesh;
    const Boundary& b = in.boundary;
    const int n = mesh.num_vertices();
    const Faults all{std::vector<char>(mesh.num_faces(), 1), std::vector<char>(mesh.num_faces(), 0),
                     std::vector<char>(b.loops.size(), 1), false};
    const double s = global_scale(mesh, in.X0);
    Augmented a = augment(mesh, in.X0, in.X0, b, all, std::vector<double>(n, s), std::vector<char>(n, 1), false, false,
                          in.params);
    RowMatrix2d inside_input = a.X;
    const std::vector<int>& outer = b.loops[b.outer];
    w.curls = straighten_curls(outer, mesh.V, int(outer.size()) / 8, inside_input);
    w.input_loop = w.curls >= 0 && embedded_inside(in, a, keep_going, threads, inside_input, w.unfolded);
    if (w.input_loop) {
        a.X = inside_input;
        return a;
    }
    double length = 0.0;
    for (size_t k = 0; k < outer.size(); ++k)
        length += (mesh.V.row(outer[k]) - mesh.V.row(outer[(k + 1) % outer.size()])).norm();
    const RowMatrix2d circle = circle_boundary(mesh.V, outer, Spacing::ArcLength) * (s * length / (2.0 * M_PI));
    std::vector<char> movable(a.X.rows(), 1);
    for (size_t k = 0; k < outer.size(); ++k) {
        a.X.row(outer[k]) = circle.row(Eigen::Index(k));
        movable[outer[k]] = 0;
    }
    if (!mean_value_embedding(a.problem, movable, a.X)) tutte_embedding(a.problem.F, movable, a.X);
    return a;
}


// WholeChartGoal::Input: no flipped or degenerate face, and qc_mean and area_log_abs_mean over
// all faces at most the input's over in.kept. Asked after every Newton step: lion reaches it
// at the 16th of its first scaffold's 20 steps, where Settled takes two scaffolds more. Where
// it is never reached (elephant-with-holes from the circle, +8% qc at SCAF's end) its checks,
// one pass over the faces each (0.3 ms on its 4.5K), add 6%. chart: the chart's rows, in
// either orientation (no measure here sees it).
bool as_good_as_input(const Setup& in, const RowMatrix2d& chart) {
    const FaceDistortion fd = face_distortion(in.mesh.V, in.mesh.F, chart, in.mesh.F, Measure::NoAngles);
    if (std::find(fd.flipped.begin(), fd.flipped.end(), 1) != fd.flipped.end() ||
        std::find(fd.degenerate.begin(), fd.degenerate.end(), 1) != fd.degenerate.end())
        return false;
    const DistortionSummary s = summarize(fd, 0);
    return s.qc_mean <= in.kept_qc && s.area_log_abs_mean <= in.kept_area;
}

// SCAF's iterations (Jiang et al. 2017) from X, valid, at area weight `lambda`: each one
// re-triangulates the outside and takes barrier Newton steps on chart and scaffold, until a
// scaffold lowers the energy by under 1e-4 of it (or the goal Input is reached, or the limit).
// Returns the scaffolds taken.
int scaf(const Setup& in, const Augmented& a, double lambda, const std::function<bool()>& keep_going,
         const std::atomic<int>& threads, RowMatrix2d& X) {
    const std::vector<int>& outer = in.boundary.loops[in.boundary.outer];
    UntangleParams params;
    params.lambda = lambda;
    params.max_outer = 1;
    // Measured on README "Valid layouts": lion 2.0 -> 1.5 s, pig 0.08 -> 0.05 s,
    // elephant-with-holes 0.62 -> 0.49 s, the maps the same to 3-4 digits. Not in the rounds:
    // there it changed the refined bunny's path from 4 local rounds (3.3 s) to SCAF (10.6 s).
    params.stale_steps = 4;
    params.keep_going = keep_going;
    double energy = untangle_energy(a.problem, X, params.lambda, 1e-8);
    bool good = false;  // as good as the input: the goal reached
    if (in.params.whole_chart_goal == WholeChartGoal::Input)
        params.step_done = [&](const RowMatrix2d& Z) { return good = as_good_as_input(in, Z.topRows(in.mesh.num_vertices())); };
    int scaffolds = 0;
    for (; scaffolds < in.params.scaf_iterations && keep_going(); ++scaffolds) {
        const Scaffold sc = triangulate_exterior(X, outer, int(X.rows()));
        if (sc.F.rows() == 0) break;  // cannot happen from a valid map; the caller checks anyway
        const UntangleProblem p = with_scaffold(a.problem, sc, in.params.scaffold_weight);
        RowMatrix2d Y(X.rows() + sc.X.rows(), 2);
        Y << X, sc.X;
        // f_eps at eps tiny is finite for a slightly inverted triangle, so a long step could
        // pass one through another; all positive with the square fixed is injective, however
        // the step got there.
        UntangleParams run = params;  // its test holds this scaffold's problem
        run.admissible = [&p](const RowMatrix2d& Z) { return jacobian_determinants(p, Z).minCoeff() > 0; };
        run.threads = threads;
        untangle(p, Y, run);
        X = Y.topRows(X.rows());
        if (good) return scaffolds + 1;
        const double e = untangle_energy(a.problem, X, params.lambda, 1e-8);
        const bool settled = energy - e <= 1e-4 * energy;
        energy = e;
        if (settled) break;
    }
    return scaffolds;
}

// A SCAF map at one area weight, with its qc_mean and area_log_abs_mean on the faces that were
// no fault in the input, over the input's (the bar: both at most kDistortionBar).
struct Weighed {
    double lambda;
    RowMatrix2d X;
    double qc = 0.0, area = 0.0;
    double worst() const { return std::max(qc, area); }
};

Weighed weighed(const Setup& in, double lambda, RowMatrix2d X) {
    RowMatrix2d chart = X.topRows(in.mesh.num_vertices());
    chart.col(0) *= in.sign;
    const Check c = check(in, chart);
    const double inf = std::numeric_limits<double>::infinity();
    const bool valid = fault_count(c.faults) == 0;
    return {lambda, std::move(X), valid ? c.kept.qc_mean / in.kept_qc : inf,
            valid ? c.kept.area_log_abs_mean / in.kept_area : inf};
}

// AREA WEIGHT: SCAF's minimum balances angles and areas its own way; where the input was a map
// that favours area more (an ARAP refinement: area_log_abs_mean 0.39-0.52 on CGAL's holed
// meshes where SCAF ends at 0.55-0.79), it misses the 10% bar on the other faces. Then
// SCAF goes on from its valid end with the area weight doubled, up to three times, while that
// lowers the worse of the two ratios, and once more halfway (geometrically) toward the side
// that overshot: each run from a settled map is short. Returns the best map's weight and map.
// Measured with --refine 20 over the 117 CGAL meshes: see the README, "Valid layouts".
Weighed raise_area_weight(const Setup& in, const Augmented& a, Weighed best, const std::function<bool()>& keep_going,
                          const std::atomic<int>& threads, int& scaffolds) {
    auto run = [&](double lambda, const RowMatrix2d& from) {
        RowMatrix2d X = from;
        scaffolds += scaf(in, a, lambda, keep_going, threads, X);
        return weighed(in, lambda, std::move(X));
    };
    double below = 0.0, above = 0.0;  // weights tried next to the best one, 0: none
    for (int k = 0; k < 3 && best.worst() > kDistortionBar && keep_going(); ++k) {
        Weighed next = run(2.0 * best.lambda, best.X);
        if (!(next.worst() < best.worst())) {
            above = next.lambda;
            break;
        }
        below = best.lambda;
        best = std::move(next);
    }
    // qc over the bar: the weight is too high, so halfway down; area over it: halfway up.
    const double toward = best.qc > best.area ? below : above;
    if (best.worst() > kDistortionBar && toward > 0.0 && keep_going()) {
        Weighed mid = run(std::sqrt(best.lambda * toward), best.X);
        if (mid.worst() < best.worst()) best = std::move(mid);
    }
    return best;
}


// SCAF's first run (at the polish's area weight) from the start in `a`, or the memo's where the
// start is the circle and an earlier repair of this mesh ran it (stored where this one does).
RowMatrix2d first_scaf(const Setup& in, const Augmented& a, const std::function<bool()>& keep_going,
                       const std::atomic<int>& threads, WholeChart& w) {
    CircleChartMemo* memo = !w.input_loop && in.params.whole_chart_goal == WholeChartGoal::Settled
                                ? in.params.circle_chart.get()
                                : nullptr;
    const double s = global_scale(in.mesh, in.X0);
    if (memo && memo->chart) {
        w.from_memo = true;
        w.scaffolds = memo->chart->scaffolds;
        w.start_min_det = memo->chart->start_min_det;
        return memo->chart->UV * s;
    }
    w.start_min_det = jacobian_determinants(a.problem, a.X).minCoeff();
    RowMatrix2d X = a.X;  // chart and fan centres
    w.scaffolds = scaf(in, a, in.params.polish_area_weight, keep_going, threads, X);
    if (memo && keep_going())  // not cut short by the time limit
        memo->chart = CircleChartMemo::Chart{X / s, w.scaffolds, w.start_min_det};
    return X;
}

}  // namespace

WholeChart whole_chart(const Setup& in, const std::function<bool()>& keep_going, const std::atomic<int>& threads) {
    const auto started = std::chrono::steady_clock::now();
    WholeChart w;
    const Augmented a = whole_chart_start(in, keep_going, threads, w);
    RowMatrix2d X = first_scaf(in, a, keep_going, threads, w);
    Weighed end = weighed(in, in.params.polish_area_weight, std::move(X));
    if (in.params.whole_chart_goal == WholeChartGoal::Settled)  // AREA WEIGHT above
        end = raise_area_weight(in, a, std::move(end), keep_going, threads, w.scaffolds);
    w.area_weight = end.lambda;
    X = std::move(end.X);
    w.UV = X.topRows(in.mesh.num_vertices());
    w.UV.col(0) *= in.sign;
    w.seconds = seconds_since(started);
    return w;
}

}  // namespace bfree::repair_detail
