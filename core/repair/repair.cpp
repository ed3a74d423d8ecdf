#include "core/repair/repair.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <future>
#include <iomanip>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <tuple>

#include <Eigen/SparseCholesky>

#include "core/error.h"
#include "core/metrics/boundary_intersections.h"
#include "core/metrics/distortion.h"
#include "core/ops/tensors.h"
#include "core/param/boundary.h"
#include "core/repair/embedding.h"
#include "core/repair/scaffold.h"
#include "core/repair/straighten_curls.h"
#include "core/repair/untangle.h"
#include "core/timing.h"

namespace bfree {
namespace {

constexpr double kSliverQC = 20.0;

// A round's Tutte start with more than this share (a third, as the log says) of its triangles
// (those with a free vertex) inverted is left to the whole chart at once: inside a rim that far
// from convex the rounds do not untangle. Measured on the 22 CGAL meshes whose repair reaches a
// Tutte start: lion 0.56 and mech-holes-shark 0.41, whose first rounds had been given up as
// hopeless after 0.13 and 0.15 s before SCAF ran; every other one at most 0.21 (joint; head
// 0.20, valid after its round 2).
constexpr double kHopelessStart = 1.0 / 3.0;

struct Faults {
    std::vector<char> bad_face;       // #F
    std::vector<char> sliver;         // #F not a fault, but too distorted in UV to aim for
    std::vector<char> loop_involved;  // #loops: an inner loop to close by a fan
    bool outer_crossing = false;      // the outer loop crosses something: scaffold needed
};

int fault_count(const StageDiagnostics& d) {
    return int(d.flipped_faces.size() + d.degenerate_faces.size() + d.boundary_crossings.size());
}

std::vector<int> loop_of_vertices(const Boundary& b, int num_vertices) {
    std::vector<int> loop_of(num_vertices, -1);
    for (int k = 0; k < int(b.loops.size()); ++k)
        for (int v : b.loops[k]) loop_of[v] = k;
    return loop_of;
}

// Twice the signed area of triangle t (a row of F) in X: positive when counter-clockwise.
double twice_area(const RowMatrix2d& X, const Eigen::RowVector3i& t) {
    const Eigen::RowVector2d a = X.row(t[1]) - X.row(t[0]), b = X.row(t[2]) - X.row(t[0]);
    return a.x() * b.y() - a.y() * b.x();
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

// Adds the faults of `d` to `faults`.
void add_faults(const Mesh& mesh, const StageDiagnostics& d, const Boundary& b, const std::vector<int>& loop_of,
                Faults& faults) {
    auto involve = [&](int f, bool crossing) {
        faults.bad_face[f] = 1;
        for (int c = 0; c < 3; ++c) {
            const int loop = loop_of[mesh.F(f, c)];
            if (loop < 0) continue;
            if (loop != b.outer) faults.loop_involved[loop] = 1;
            else if (crossing) faults.outer_crossing = true;
        }
    };
    for (int f : d.flipped_faces) involve(f, false);
    for (int f : d.degenerate_faces) involve(f, false);
    for (const auto& [f, g] : d.boundary_crossings) {
        involve(f, true);
        involve(g, true);
    }
}

// Vertices of the bad faces and of the involved holes, and `rings` face rings around them: a
// hole fan can only open when the whole hole may move.
std::vector<char> grow_region(const RowMatrix3i& F, int num_vertices, const Faults& faults, const Boundary& b,
                              int rings) {
    std::vector<char> in(num_vertices, 0);
    for (int f = 0; f < F.rows(); ++f)
        if (faults.bad_face[f])
            for (int c = 0; c < 3; ++c) in[F(f, c)] = 1;
    for (int k = 0; k < int(b.loops.size()); ++k)
        if (faults.loop_involved[k])
            for (int v : b.loops[k]) in[v] = 1;
    for (int r = 0; r < rings; ++r) {
        std::vector<char> next = in;
        for (int f = 0; f < F.rows(); ++f)
            if (in[F(f, 0)] || in[F(f, 1)] || in[F(f, 2)])
                for (int c = 0; c < 3; ++c) next[F(f, c)] = 1;
        in.swap(next);
    }
    return in;
}

// Map scale (UV length per 3D length) per vertex, from the good faces around it and spread
// into the bad areas from their neighbours.
std::vector<double> vertex_scales(const Mesh& mesh, const RowMatrix2d& X, const std::vector<char>& bad_face) {
    const int n = mesh.num_vertices();
    std::vector<double> sum(n, 0.0), weight(n, 0.0);
    for (int f = 0; f < mesh.num_faces(); ++f) {
        if (bad_face[f]) continue;
        const double a2 = 0.5 * std::abs(twice_area(X, mesh.F.row(f))), a3 = face_area(mesh, f);
        if (!(a3 > 0) || !std::isfinite(a2)) continue;
        for (int c = 0; c < 3; ++c) {
            sum[mesh.F(f, c)] += a2;
            weight[mesh.F(f, c)] += a3;
        }
    }
    std::vector<double> s(n, -1.0);
    for (int v = 0; v < n; ++v)
        if (weight[v] > 0 && sum[v] > 0) s[v] = std::sqrt(sum[v] / weight[v]);
    for (bool changed = true; changed;) {
        changed = false;
        for (int f = 0; f < mesh.num_faces(); ++f) {
            double total = 0.0;
            int known = 0;
            for (int c = 0; c < 3; ++c)
                if (s[mesh.F(f, c)] > 0) total += s[mesh.F(f, c)], ++known;
            if (known == 0 || known == 3) continue;
            for (int c = 0; c < 3; ++c)
                if (s[mesh.F(f, c)] <= 0) s[mesh.F(f, c)] = total / known, changed = true;
        }
    }
    for (double& x : s)
        if (x <= 0) x = 1.0;  // no good face anywhere: 3D scale
    return s;
}

// A triangle's reference: its 3D shape laid flat at scale s; an equilateral triangle of the
// same perimeter when the 3D triangle itself is degenerate (no shape to aim for). Returns the
// inverse of its edge matrix and its area.
std::pair<Eigen::Matrix2d, double> reference_3d(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                                const Eigen::Vector3d& p2, double s) {
    Eigen::Matrix2d E = s * edge_matrix(flatten_triangle(p0, p1, p2));
    const double perimeter = s * ((p1 - p0).norm() + (p2 - p1).norm() + (p0 - p2).norm());
    if (!(std::abs(E.determinant()) > 1e-6 * perimeter * perimeter)) {
        const double a = std::max(perimeter / 3.0, 1e-300);
        E << a, 0.5 * a, 0.0, 0.5 * std::sqrt(3.0) * a;
    }
    return {E.inverse(), 0.5 * std::abs(E.determinant())};
}

void add_3d_reference(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double s,
                      double weight, std::vector<Eigen::Matrix2d>& ref_inverse, std::vector<double>& w) {
    const auto [inverse, area] = reference_3d(p0, p1, p2, s);
    ref_inverse.push_back(inverse);
    w.push_back(weight * area);
}

struct Augmented {
    UntangleProblem problem;
    RowMatrix2d X;  // chart vertices, fan centres, scaffold vertices
    int fans = 0, scaffold_vertices = 0, free_chart = 0;
};

// Which scaffold vertices move: those near the moving chart boundary or near a scaffold triangle
// that starts inverted, grown by two rings through the scaffold. The rest keep their outward
// strips, whose triangles are positive already, so the result stays injective at less cost (the
// scaffold can have more vertices than the chart: anchor, 525 chart and 3,344 scaffold
// vertices). With the whole chart free, everything moves (the whole-chart start needs it).
std::vector<char> moving_scaffold(const Scaffold& sc, const RowMatrix2d& X, int first, const std::vector<char>& free_chart,
                                  bool everything) {
    const int m = int(sc.X.rows());
    std::vector<char> moving(m, everything ? 1 : 0);
    if (everything) return moving;
    auto local = [&](int v) { return v >= first ? v - first : -1; };
    for (int t = 0; t < sc.F.rows(); ++t) {
        bool seed = !(twice_area(X, sc.F.row(t)) > 0);
        for (int c = 0; c < 3 && !seed; ++c) seed = local(sc.F(t, c)) < 0 && free_chart[sc.F(t, c)];
        if (!seed) continue;
        for (int c = 0; c < 3; ++c)
            if (local(sc.F(t, c)) >= 0) moving[local(sc.F(t, c))] = 1;
    }
    for (int ring = 0; ring < 2; ++ring) {
        std::vector<char> next = moving;
        for (int t = 0; t < sc.F.rows(); ++t) {
            bool touches = false;
            for (int c = 0; c < 3; ++c) touches |= local(sc.F(t, c)) >= 0 && moving[local(sc.F(t, c))];
            if (touches)
                for (int c = 0; c < 3; ++c)
                    if (local(sc.F(t, c)) >= 0) next[local(sc.F(t, c))] = 1;
        }
        moving.swap(next);
    }
    return moving;
}

// Whether a's start has more than kHopelessStart of its moving triangles inverted.
bool hopeless_start(const Augmented& a) {
    const Eigen::VectorXd det = jacobian_determinants(a.problem, a.X);
    int moving = 0, inverted = 0;
    for (int t = 0; t < a.problem.F.rows(); ++t) {
        const Eigen::RowVector3i f = a.problem.F.row(t);
        if (!a.problem.free[f[0]] && !a.problem.free[f[1]] && !a.problem.free[f[2]]) continue;
        ++moving;
        inverted += !(det[t] > 0);
    }
    return inverted > kHopelessStart * moving;
}

// X0: the input map (references of the good faces), start: where this round begins.
// scale: #V map scale of the 3D references (vertex_scales).
Augmented augment(const Mesh& mesh, const RowMatrix2d& X0, const RowMatrix2d& start, const Boundary& b, const Faults& faults,
                  const std::vector<double>& scale, const std::vector<char>& free_chart, bool scaffold, bool whole_scaffold,
                  const RepairParams& params) {
    const int n = mesh.num_vertices();
    Augmented a;
    std::vector<Eigen::RowVector3i> tris;
    std::vector<Eigen::Matrix2d> ref;
    std::vector<double> w;
    for (int f = 0; f < mesh.num_faces(); ++f) {
        const Eigen::Vector3i t = mesh.F.row(f).transpose();
        tris.push_back(t.transpose());
        if (faults.bad_face[f] || faults.sliver[f]) {
            const double s = (scale[t[0]] + scale[t[1]] + scale[t[2]]) / 3.0;
            add_3d_reference(mesh.V.row(t[0]), mesh.V.row(t[1]), mesh.V.row(t[2]), s, 1.0, ref, w);
        } else {  // its current shape: untouched where nothing pulls
            Eigen::Matrix2d E;
            E.col(0) = (X0.row(t[1]) - X0.row(t[0])).transpose();
            E.col(1) = (X0.row(t[2]) - X0.row(t[0])).transpose();
            ref.push_back(E.inverse());
            w.push_back(0.5 * E.determinant());
        }
    }
    std::vector<Eigen::RowVector2d> extra;
    for (int k = 0; k < int(b.loops.size()); ++k) {
        if (k == b.outer || !faults.loop_involved[k]) continue;
        const std::vector<int>& loop = b.loops[k];
        const int centre = n + int(extra.size());
        Eigen::RowVector2d c2 = Eigen::RowVector2d::Zero();
        Eigen::Vector3d c3 = Eigen::Vector3d::Zero();
        double s = 0.0;
        for (int v : loop) c2 += start.row(v), c3 += mesh.V.row(v).transpose(), s += scale[v];
        extra.push_back(c2 / double(loop.size()));
        c3 /= double(loop.size());
        s /= double(loop.size());
        for (size_t j = 0; j < loop.size(); ++j) {  // the loop runs a->b along chart faces; the fan uses b->a
            const int va = loop[j], vb = loop[(j + 1) % loop.size()];
            tris.emplace_back(vb, va, centre);
            add_3d_reference(mesh.V.row(vb), mesh.V.row(va), c3, s, params.fan_weight, ref, w);
        }
        ++a.fans;
    }
    Scaffold sc;
    if (scaffold) {
        sc = build_scaffold(start, b.loops[b.outer], n + a.fans, params.scaffold_rings);
        for (int t = 0; t < sc.F.rows(); ++t) {
            tris.push_back(sc.F.row(t));
            ref.push_back(sc.ref_inverse[t]);
            w.push_back(params.scaffold_weight * sc.ref_area[t]);
        }
        a.scaffold_vertices = int(sc.X.rows());
    }
    const int total = n + a.fans + a.scaffold_vertices;
    a.X.resize(total, 2);
    a.X.topRows(n) = start;
    for (int i = 0; i < a.fans; ++i) a.X.row(n + i) = extra[i];
    if (a.scaffold_vertices) a.X.bottomRows(a.scaffold_vertices) = sc.X;
    a.problem.F.resize(int(tris.size()), 3);
    for (int t = 0; t < int(tris.size()); ++t) a.problem.F.row(t) = tris[t];
    a.problem.ref_inverse = std::move(ref);
    a.problem.weight = Eigen::Map<const Eigen::VectorXd>(w.data(), Eigen::Index(w.size()));
    a.problem.free.assign(total, 1);
    for (int v = 0; v < n; ++v) a.problem.free[v] = free_chart[v], a.free_chart += free_chart[v];
    if (a.scaffold_vertices) {
        const std::vector<char> moving = moving_scaffold(sc, a.X, n + a.fans, free_chart, whole_scaffold || a.free_chart == n);
        for (int s = 0; s < a.scaffold_vertices; ++s) a.problem.free[n + a.fans + s] = moving[s] && !sc.fixed[s];
    }
    return a;
}

// METRICS.md summary of fd over the faces with mask = 1 only (the others count as degenerate,
// which summarize() leaves out of every mean).
DistortionSummary summary_on(FaceDistortion fd, const std::vector<char>& mask) {
    for (size_t f = 0; f < mask.size(); ++f)
        if (!mask[f]) fd.degenerate[f] = 1;
    return summarize(fd, 0);
}

// The input of a repair, counter-clockwise, and what every attempt shares.
struct Setup {
    const Mesh& mesh;
    const RepairParams& params;
    Boundary boundary;
    std::vector<int> loop_of;
    double sign;       // the input's orientation: X0 = UV mirrored by it
    RowMatrix2d X0;
    StageDiagnostics input;
    std::vector<char> sliver;  // #F faces above kSliverQC in the input
    std::vector<char> kept;    // #F faces neither flipped nor degenerate in the input
    double kept_area = 0.0;    // their area_log_abs_mean in the input
    double kept_qc = 1.0;      // their qc_mean in the input
};

// A candidate map's faults, and the distortion of the faces that were no fault in the input
// (in.kept): one per-face pass without angles. The repair checks every round, SCAF's map and
// the polish so (measured on bull: the checks were a quarter of its repair's time, most of it
// the corner angles' atan2, which no check needs).
struct Check {
    StageDiagnostics faults;
    DistortionSummary kept;
};

Check check(const Setup& in, const RowMatrix2d& UV) {
    FaceDistortion fd = face_distortion(in.mesh.V, in.mesh.F, UV, in.mesh.F, Measure::NoAngles);
    StageDiagnostics faults = diagnose(fd, boundary_self_intersections(in.boundary.loops, in.boundary.faces, UV));
    return {std::move(faults), summary_on(std::move(fd), in.kept)};
}

// Why a map with fewer faults is still no gain: it blows the other faces up (empty when it does
// not); s: its Check::kept. Measured: anchor, valid but one arm at area_log_abs_mean 4.07 where the input had 0.22;
// femur cut with --landmarks 2, 191 -> 148 faults left but qc_mean 1.74 -> 4.4e6. qc counts only
// for a map that is final (`with_qc`): a round's slivers are the next round's to mend (man's
// first round ends at qc_mean 26, and rejecting it made the repair 1.0 s -> 4.0 s).
std::string blown_up(const Setup& in, const DistortionSummary& s, bool with_qc) {
    std::ostringstream why;
    if (s.area_log_abs_mean > std::max(2.0 * in.kept_area, in.kept_area + 0.5))
        why << "area_log_abs_mean " << in.kept_area << " -> " << s.area_log_abs_mean;
    else if (with_qc && s.qc_mean > std::max(2.0 * in.kept_qc, in.kept_qc + 1.0))
        why << "qc_mean " << in.kept_qc << " -> " << s.qc_mean;
    return why.str();
}

// "0.123 s" for the log.
std::string seconds_text(double s) {
    std::ostringstream o;
    o << std::fixed << std::setprecision(3) << s << " s";
    return o.str();
}

struct Attempt {
    int faults;
    RowMatrix2d UV;  // in the input's orientation
    StageDiagnostics diagnostics;  // its faults
    int unknowns = 0;  // moving vertices of the round that gave UV (chart, fan centres, scaffold), or SCAF's
    std::string log;
    std::shared_ptr<const Augmented> round;  // the problem of the round that gave UV, at its end
};

// Whether the repair may go on: the caller's keep_going and the time limit. Both attempts ask
// it from their own threads, so the caller's callback is serialised, and a "stop" stays a stop.
class Permission {
  public:
    Permission(const RepairParams& params, std::chrono::steady_clock::time_point deadline)
        : params_(params), deadline_(deadline) {}
    bool keep_going() {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (!cancelled_ && params_.keep_going && !params_.keep_going()) cancelled_ = true;
        return !cancelled_ && std::chrono::steady_clock::now() < deadline_;
    }
    bool cancelled() {
        keep_going();
        const std::lock_guard<std::mutex> lock(mutex_);
        return cancelled_;
    }
    bool past_deadline() const { return std::chrono::steady_clock::now() > deadline_; }

  private:
    const RepairParams& params_;
    std::chrono::steady_clock::time_point deadline_;
    std::mutex mutex_;
    bool cancelled_ = false;
};

// One attempt's rounds of growing regions (see repair.h), one round per call of next_round().
// `sliver_targets`: UV slivers aim for their 3D shape.
class Rounds {
  public:
    Rounds(const Setup& in, bool sliver_targets, Permission& permission)
        : in_(in),
          permission_(permission),
          faults_{std::vector<char>(in.mesh.num_faces(), 0),
                  sliver_targets ? in.sliver : std::vector<char>(in.mesh.num_faces(), 0),
                  std::vector<char>(in.boundary.loops.size(), 0), false},
          before_(fault_count(in.input)),
          best_{before_, RowMatrix2d(), in.input, 0, "", nullptr},
          start_(in.X0),
          rings_(in.params.rings) {
        add_faults(in.mesh, in.input, in.boundary, in.loop_of, faults_);
        untangle_params_.keep_going = [this] { return !abandoned_ && permission_.keep_going(); };
    }

    // Threads for its untangling: 1 while the other attempt runs beside it.
    void set_threads(int threads) { untangle_params_.threads = threads; }

    // Ends the running round early (from another thread); its outcome no longer matters.
    void abandon_round() { abandoned_ = true; }

    bool finished() const { return finished_ || abandoned_ || best_.faults == 0 || round_ >= in_.params.max_rounds; }
    int faults() const { return best_.faults; }          // of the best map so far
    int last_faults() const { return last_faults_; }     // the last round's, which may be worse
    Attempt result() const {
        Attempt a = best_;
        a.log = log_.str();
        return a;
    }

    void next_round() {
        if (permission_.cancelled()) throw CancelledError("repaired: cancelled");
        if (permission_.past_deadline()) {
            log_ << "time limit reached; ";
            finished_ = true;
            return;
        }
        ++round_;
        const auto started = std::chrono::steady_clock::now();
        const Mesh& mesh = in_.mesh;
        const Boundary& b = in_.boundary;
        const std::vector<char> region = grow_region(mesh.F, mesh.num_vertices(), faults_, b, rings_);
        // Outer crossings often come from folds at the boundary, which a first round without
        // the (costly) scaffold removes; later rounds add it.
        const bool scaffold = faults_.outer_crossing && round_ > 1;
        // The scaffold moves only near the trouble while rounds improve, all of it after one that did not.
        Augmented a = augment(mesh, in_.X0, start_, b, faults_, vertex_scales(mesh, in_.X0, faults_.bad_face), region,
                              scaffold, rounds_without_gain_ >= 1, in_.params);
        // A round this large is no longer local: the whole chart is SCAF's (whole_chart()).
        // Moving scaffold vertices count as well, as each costs what a chart vertex does.
        const int moving = int(std::count(a.problem.free.begin(), a.problem.free.end(), 1));
        if (a.free_chart > in_.params.local_share * mesh.num_vertices() ||
            moving > in_.params.moving_share * mesh.num_vertices()) {
            log_ << "round " << round_ << " would move " << moving << " vertices (" << a.free_chart << " of the chart's "
                 << mesh.num_vertices() << "): left to the whole chart; ";
            finished_ = true;
            return;
        }
        // Until a round improves on the input, the chart's free part starts from Tutte; later
        // rounds go on from the best map so far, which is nearly valid.
        if (best_.faults == before_ && !tutte_start(a)) {
            log_ << "round " << round_ << " starts with over a third of its triangles inverted: left to the whole chart; ";
            finished_ = true;
            return;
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
        UntangleParams params = untangle_params_;  // this round's
        params.hopeless_after = a.scaffold_vertices ? 10 : 5;
        params.hopeless_inverted = 2 * best_.faults;
        // A scaffold only keeps the chart from overlapping itself; once the chart has no fault
        // left (and is not blown up), its still folded scaffold triangles no longer matter.
        // Measured over 8 inputs each: elk 0.15 -> 0.13 s, man's runs that end in local rounds
        // 0.58-0.62 -> 0.51-0.56 s; qc on the unflipped faces +0.3% (man, elk).
        if (a.scaffold_vertices)
            params.done = [this](const RowMatrix2d& X) {
                RowMatrix2d chart = X.topRows(in_.mesh.num_vertices());
                chart.col(0) *= in_.sign;
                const Check c = check(in_, chart);
                return fault_count(c.faults) == 0 && blown_up(in_, c.kept, false).empty();
            };
        const UntangleResult u = untangle(a.problem, a.X, params);
        RowMatrix2d candidate = a.X.topRows(mesh.num_vertices());
        candidate.col(0) *= in_.sign;
        Check c = check(in_, candidate);
        StageDiagnostics& d = c.faults;
        log_ << "round " << round_ << ": " << a.free_chart << " free vertices, " << a.fans << " hole fans, "
             << (a.scaffold_vertices ? std::to_string(a.scaffold_vertices) + " scaffold vertices (" +
                                           std::to_string(moving - a.free_chart - a.fans) + " moving)"
                                     : "no scaffold")
             << ", " << u.inner_iterations << " Newton steps" << (u.hopeless ? " (given up as hopeless)" : "") << ", "
             << fault_count(d) << " faults left, "
             << seconds_text(seconds_since(started)) << "; ";
        add_faults(mesh, d, b, in_.loop_of, faults_);  // the next round also frees what this one broke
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
            start_ = a.X.topRows(mesh.num_vertices());
            best_ = {fault_count(d), candidate, std::move(d), moving, "",
                     std::make_shared<Augmented>(std::move(a))};
        }
        // A round that made things worse needed a wider region: grow it faster then (measured
        // on lion, whose first rounds all end with more faults than its input: 17 s -> 4.0 s,
        // unflipped area 0.92 -> 0.83; mech-holes-shark 0.59 -> 0.83 s, area 0.854 -> 0.827).
        // Not after a round that only kept the count: the refined bunny's last crossing then
        // took a 15K- and a 38K-vertex round.
        rings_ *= worse ? 4 : 2;
    }

  private:
    // Places a's free chart part by Tutte's embedding. The scaffold keeps its outward strips
    // while part of the chart is fixed (Tutte would drag it across the fixed part); with the
    // whole chart free only the circle is fixed, and Tutte's theorem makes the start valid.
    // False when the start is hopeless (hopeless_start) and a whole-chart solve may follow.
    bool tutte_start(Augmented& a) const {
        const Boundary& b = in_.boundary;
        std::vector<char> movable = a.problem.free;
        if (a.free_chart < in_.mesh.num_vertices()) std::fill(movable.end() - a.scaffold_vertices, movable.end(), 0);
        if (!a.scaffold_vertices)  // the outer loop is the only fixed ring then
            for (int v : b.loops[b.outer]) movable[v] = 0;
        tutte_embedding(a.problem.F, movable, a.X);
        return in_.params.scaf_iterations == 0 || !hopeless_start(a);
    }

    const Setup& in_;
    Permission& permission_;
    Faults faults_;
    int before_;
    Attempt best_;
    RowMatrix2d start_;  // the best map so far, counter-clockwise
    UntangleParams untangle_params_;
    int round_ = 0, rounds_without_gain_ = 0, rings_, last_faults_ = 0;
    bool finished_ = false;
    std::atomic<bool> abandoned_{false};
    std::ostringstream log_;
};

// The map scale that gives the chart its 3D area: sqrt(sum |A2| / sum A3).
double global_scale(const Mesh& mesh, const RowMatrix2d& X) {
    double uv = 0.0, surface = 0.0;
    for (int f = 0; f < mesh.num_faces(); ++f) {
        uv += 0.5 * std::abs(twice_area(X, mesh.F.row(f)));
        surface += face_area(mesh, f);
    }
    return surface > 0 && uv > 0 ? std::sqrt(uv / surface) : 1.0;
}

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

// After a valid round (see repair.h, "polish"): the round's own problem once more, from its end,
// where chart and hole fans are all positive, but now every chart face with a free vertex aims
// for its 3D shape at the chart's global scale. Started valid, f_eps is a barrier (eps tiny), so
// no face flips; a step must also leave the boundary loops without crossings, which is what the
// round's scaffold was for, so it is left out (measured on man: polish 0.48 s -> 0.05 s, qc
// 1.2777 -> 1.2783, area 0.3084 -> 0.3080). Returns the map in the input's orientation with its
// (empty) faults, or no map when it is not valid after all.
struct Polished {
    RowMatrix2d UV;  // no rows: not valid
    StageDiagnostics faults;
};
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
    params.lambda = in.params.polish_area_weight;
    params.threads = 2;
    untangle(a.problem, a.X, params);
    RowMatrix2d candidate = a.X.topRows(n);
    candidate.col(0) *= in.sign;
    Check c = check(in, candidate);
    if (fault_count(c.faults) > 0) return {};
    return {std::move(candidate), std::move(c.faults)};
}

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

struct WholeChart {
    RowMatrix2d UV;              // in the input's orientation
    int scaffolds = 0;           // scaffold rebuilds taken (not the last of a settled run, which gained nothing)
    double start_min_det = 0.0;  // smallest det J of the start: how squeezed SCAF begins
    bool input_loop = false;     // started inside the input's outer loop, not a circle
    int curls = 0;               // of that loop, straightened first (straighten_curls)
    int unfolded = 0;            // folds of the embedding there, untangled (unfold_near)
    double seconds = 0.0;        // of the whole solve
    bool beside_rounds = false;  // started beside the other attempt's rounds (WholeChartBeside)
};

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

// `chart` (all free) and the scaffold `sc` (fixed, its rows after the chart's) as one problem.
UntangleProblem with_scaffold(const UntangleProblem& chart, const Scaffold& sc, double scaffold_weight) {
    UntangleProblem p = chart;
    const int rows = int(chart.free.size()), tris = int(p.F.rows()), m = int(sc.F.rows());
    p.F.conservativeResize(tris + m, 3);
    p.F.bottomRows(m) = sc.F;
    p.ref_inverse.insert(p.ref_inverse.end(), sc.ref_inverse.begin(), sc.ref_inverse.end());
    p.weight.conservativeResize(tris + m);
    p.weight.tail(m) = scaffold_weight * sc.ref_area;
    p.free.assign(rows + sc.X.rows(), 1);
    std::fill(p.free.begin() + rows, p.free.end(), 0);
    return p;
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

// The last resort when the rounds leave faults, or would not be local: SCAF (Jiang et al.
// 2017) on the whole chart from whole_chart_start(), until in.params.whole_chart_goal. Each
// iteration re-triangulates the outside (triangulate_exterior) and takes barrier Newton steps
// on chart + scaffold, so the chart stays injective throughout (measured: 3 Newton steps per scaffold left couplingdown at qc 12.6
// after 27 iterations, 20 reach 1.18 in 5).
// keep_going: asked between Newton steps, the start's included; threads: read for the start and
// before each scaffold's Newton run (it may change while this runs beside the rounds:
// WholeChartBeside).
WholeChart whole_chart(const Setup& in, const std::function<bool()>& keep_going, const std::atomic<int>& threads) {
    const auto started = std::chrono::steady_clock::now();
    WholeChart w;
    const Augmented a = whole_chart_start(in, keep_going, threads, w);
    w.start_min_det = jacobian_determinants(a.problem, a.X).minCoeff();
    const std::vector<int>& outer = in.boundary.loops[in.boundary.outer];
    UntangleParams params;
    params.lambda = in.params.polish_area_weight;
    params.max_outer = 1;
    // Measured on README "Valid layouts": lion 2.0 -> 1.5 s, pig 0.08 -> 0.05 s,
    // elephant-with-holes 0.62 -> 0.49 s, the maps the same to 3-4 digits. Not in the rounds:
    // there it changed the refined bunny's path from 4 local rounds (3.3 s) to SCAF (10.6 s).
    params.stale_steps = 4;
    params.keep_going = keep_going;
    RowMatrix2d X = a.X;  // chart and fan centres
    double energy = untangle_energy(a.problem, X, params.lambda, 1e-8);
    bool good = false;  // as good as the input: the goal reached
    if (in.params.whole_chart_goal == WholeChartGoal::Input)
        params.step_done = [&](const RowMatrix2d& Z) { return good = as_good_as_input(in, Z.topRows(in.mesh.num_vertices())); };
    for (; w.scaffolds < in.params.scaf_iterations && keep_going(); ++w.scaffolds) {
        const Scaffold sc = triangulate_exterior(X, outer, int(X.rows()));
        if (sc.F.rows() == 0) break;  // cannot happen from a valid map; the caller checks anyway
        const UntangleProblem p = with_scaffold(a.problem, sc, in.params.scaffold_weight);
        RowMatrix2d Y(X.rows() + sc.X.rows(), 2);
        Y << X, sc.X;
        // f_eps at eps tiny is finite for a slightly inverted triangle, so a long step could
        // pass one through another; all positive with the square fixed is injective, however
        // the step got there.
        params.admissible = [&p](const RowMatrix2d& Z) { return jacobian_determinants(p, Z).minCoeff() > 0; };
        params.threads = threads;
        untangle(p, Y, params);
        X = Y.topRows(X.rows());
        if (good) {
            ++w.scaffolds;
            break;
        }
        const double e = untangle_energy(a.problem, X, params.lambda, 1e-8);
        const bool settled = energy - e <= 1e-4 * energy;
        energy = e;
        if (settled) break;
    }
    w.UV = X.topRows(in.mesh.num_vertices());
    w.UV.col(0) *= in.sign;
    w.seconds = seconds_since(started);
    return w;
}

// SCAF on its own thread, beside the other attempt's rounds once the leading attempt has
// failed: its map is needed unless those rounds end valid, so it no longer waits for them
// (man's slow runs spend 1.2-3 s in the two attempts' rounds one after the other before a
// 3-4 s SCAF). Each gets one core while both run, SCAF both once the rounds are over. The
// choice between their maps depends on fault counts only, as before.
class WholeChartBeside {
  public:
    WholeChartBeside(const Setup& in, Permission& permission) : in_(in), permission_(permission) {}
    ~WholeChartBeside() { stop(); }  // the future's destructor then waits for a quick end

    void start() {
        future_ = std::async(std::launch::async, [this] {
            return whole_chart(in_, [this] { return !stopped_ && permission_.keep_going(); }, threads_);
        });
    }
    bool started() const { return future_.valid(); }  // and its map not taken yet
    void stop() { stopped_ = true; }                  // its map is not needed
    void use_both_cores() { threads_ = 2; }           // the rounds are over
    // Stops it and waits for its end (within a Newton step), before the cores go to other work.
    void finish() {
        stop();
        if (future_.valid()) future_.wait();
    }
    WholeChart get() {
        WholeChart w = future_.get();
        w.beside_rounds = true;
        return w;
    }

  private:
    const Setup& in_;
    Permission& permission_;
    std::atomic<bool> stopped_{false};
    std::atomic<int> threads_{1};
    std::future<WholeChart> future_;
};

// X rotated and moved onto `target` (least squares over the vertices of the faces in `kept`),
// so that a map solved from scratch lies where the input did when the stages are compared side
// by side. A rigid motion: no metric of METRICS.md changes.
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

// Replaces `best` by SCAF's whole-chart map when that has fewer faults and is not blown up
// (the rounds' rule), and logs it.
void take_whole_chart(const Setup& in, const WholeChart& w, Attempt& best, std::string& log) {
    RowMatrix2d input = in.X0;
    input.col(0) *= in.sign;
    const RowMatrix2d X = aligned(in.mesh, w.UV, input, in.kept);
    Check c = check(in, X);
    StageDiagnostics& d = c.faults;
    const std::string why = blown_up(in, c.kept, true);
    const bool distorted = !why.empty();
    // A start squeezed to det J 6e-20 (femur) leaves Newton no room; the note says so.
    std::ostringstream note;
    note << "whole chart (SCAF from a mean value embedding inside "
         << (w.input_loop ? "the input's outer loop" : "a circle");
    if (w.input_loop && w.curls > 0) note << ", " << w.curls << " curls of it straightened";
    if (w.input_loop && w.unfolded > 0) note << ", " << w.unfolded << " folds there untangled";
    note << ", smallest det J " << std::setprecision(2) << w.start_min_det
         << (w.beside_rounds ? ", beside the other attempt's rounds" : "") << "): " << w.scaffolds << " scaffolds, "
         << fault_count(d) << " faults left"
         << (distorted ? " (rejected: " + why + " on the other faces)" : "") << ", " << seconds_text(w.seconds) << "; ";
    log += note.str();
    if (fault_count(d) >= best.faults || distorted) return;
    const int fans = int(in.boundary.loops.size()) - 1;
    best = {fault_count(d), X, std::move(d), in.mesh.num_vertices() + fans, "", nullptr};
}

// Both attempts (see repair_map). Their first rounds run side by side on the two cores; the one
// whose round left fewer faults goes on alone (the first on a tie; one whose round 1 was left to
// the whole chart hands over at once, whatever it counts), and the other resumes only
// if the leader runs out of rounds with faults left, with SCAF beside it (`whole`, when SCAF
// may run). When the first attempt's round leaves no fault, the second's is stopped: the first
// wins a tie anyway. So every choice depends on the rounds' fault counts, never on which thread
// is faster. Measured: bull's first attempt needs 6 rounds and fails, its second is valid after
// 2 (0.13 s instead of 3 s).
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

StageResult repair_map(const Mesh& mesh, const RowMatrix2d& UV, const RepairParams& params) {
    const auto t0 = std::chrono::steady_clock::now();
    StageResult r;
    r.solve.method = "none";
    const FaceDistortion fd = face_distortion(mesh.V, mesh.F, UV, mesh.F);
    r.diagnostics = diagnose(fd, boundary_self_intersections(mesh.F, UV), &r.metrics);
    r.UV = UV;
    if (fault_count(r.diagnostics) == 0) {
        r.values = {{"faults_before", 0}, {"faults_after", 0}};
        r.diagnostics.notes.push_back("repair: nothing to repair, map unchanged");
        r.seconds = seconds_since(t0);
        return r;
    }
    // Work counter-clockwise: mirror a clockwise map and mirror the result back. Counting
    // faces tells the map's orientation even where a fold covers more area than the rest.
    Setup in{mesh, params, find_boundary(mesh), {}, orientation_by_count(mesh, UV), UV, r.diagnostics, {}, {}, 0.0};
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
    if (best.faults == 0 && params.polish && best.round) {
        const auto started = std::chrono::steady_clock::now();
        Polished polished = polish(in, *best.round, permission);
        const bool valid = polished.UV.rows() > 0;
        if (valid) {
            best.UV = std::move(polished.UV);
            best.diagnostics = std::move(polished.faults);
        }
        log += (valid ? "polished, " : "polish left a fault, not used, ") + seconds_text(seconds_since(started)) + "; ";
    }
    const int before = fault_count(in.input);
    // Rounds that end with faults left and slivers in place of folds are no repair at all.
    const std::string why = best.faults > 0 && best.faults < before ? blown_up(in, check(in, best.UV).kept, true) : "";
    if (!why.empty()) {
        log += "best map rejected (" + why + " on the other faces); ";
        best.faults = before;
    }
    // How much the faces that needed no repair changed (issue target: within 10%).
    const DistortionSummary& was = kept;
    DistortionSummary now = kept;
    if (best.faults < before) {
        const FaceDistortion result = face_distortion(mesh.V, mesh.F, best.UV, mesh.F);
        r.UV = best.UV;
        r.diagnostics = best.diagnostics;
        r.metrics = summarize(result, int(best.diagnostics.boundary_crossings.size()));
        r.solve.unknowns = best.unknowns;
        now = summary_on(result, in.kept);
    }
    const int after = std::min(best.faults, before);
    r.values = {{"faults_before", before},
                {"faults_after", after},
                {"unflipped_qc_mean_before", was.qc_mean},
                {"unflipped_qc_mean_after", now.qc_mean},
                {"unflipped_area_log_abs_mean_before", was.area_log_abs_mean},
                {"unflipped_area_log_abs_mean_after", now.area_log_abs_mean}};
    r.diagnostics.notes.push_back("repair: " + std::to_string(before) + " faults (flipped, degenerate, crossings) -> " +
                                  std::to_string(after) + "; " + log);
    if (after > 0) r.diagnostics.warnings.push_back("repair incomplete: " + std::to_string(after) + " faults remain");
    // A valid map is returned even when the rest paid for it (blown_up() only catches blow-ups),
    // but the user is told (measured: elk's SCAF map at qc_mean +27%, before moving_share kept
    // its repair local; pig's rounds without the polish, area +21%).
    if (now.qc_mean > 1.1 * was.qc_mean || now.area_log_abs_mean > 1.1 * was.area_log_abs_mean) {
        std::ostringstream w;
        w << std::setprecision(4) << "repair made the faces that needed none more distorted: qc_mean " << was.qc_mean
          << " -> " << now.qc_mean << ", area_log_abs_mean " << was.area_log_abs_mean << " -> " << now.area_log_abs_mean;
        r.diagnostics.warnings.push_back(w.str());
    }
    r.seconds = seconds_since(t0);
    return r;
}

}  // namespace bfree
