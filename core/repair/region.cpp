#include "core/repair/region.h"

#include <algorithm>
#include <cmath>

#include "core/ops/tensors.h"
#include "core/param/hole_fill.h"

namespace bfree::repair_detail {
namespace {

// A round's Tutte start with more than this share (a third, as the log says) of its triangles
// (those with a free vertex) inverted is left to the whole chart at once: inside a rim that far
// from convex the rounds do not untangle. Measured on the 22 CGAL meshes whose repair reaches a
// Tutte start: lion 0.56 and mech-holes-shark 0.41, whose first rounds had been given up as
// hopeless after 0.13 and 0.15 s before SCAF ran; every other one at most 0.21 (joint; head
// 0.20, valid after its round 2).
constexpr double kHopelessStart = 1.0 / 3.0;

void add_3d_reference(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double s,
                      double weight, std::vector<Eigen::Matrix2d>& ref_inverse, std::vector<double>& w) {
    const auto [inverse, area] = reference_3d(p0, p1, p2, s);
    ref_inverse.push_back(inverse);
    w.push_back(weight * area);
}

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

}  // namespace

double twice_area(const RowMatrix2d& X, const Eigen::RowVector3i& t) {
    const Eigen::RowVector2d a = X.row(t[1]) - X.row(t[0]), b = X.row(t[2]) - X.row(t[0]);
    return a.x() * b.y() - a.y() * b.x();
}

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

namespace {

// The augmented problem's triangles as they are gathered: vertex ids, reference inverses, weights.
struct TriangleSet {
    std::vector<Eigen::RowVector3i> tris;
    std::vector<Eigen::Matrix2d> ref;
    std::vector<double> w;
};

// The chart's faces: faulty ones and slivers aim for their 3D shape at the local scale, the
// others keep their current shape (untouched where nothing pulls).
void add_chart_faces(const Mesh& mesh, const RowMatrix2d& X0, const Faults& faults, const std::vector<double>& scale,
                     TriangleSet& set) {
    for (int f = 0; f < mesh.num_faces(); ++f) {
        const Eigen::Vector3i t = mesh.F.row(f).transpose();
        set.tris.push_back(t.transpose());
        if (faults.bad_face[f] || faults.sliver[f]) {
            const double s = (scale[t[0]] + scale[t[1]] + scale[t[2]]) / 3.0;
            add_3d_reference(mesh.V.row(t[0]), mesh.V.row(t[1]), mesh.V.row(t[2]), s, 1.0, set.ref, set.w);
        } else {
            Eigen::Matrix2d E;
            E.col(0) = (X0.row(t[1]) - X0.row(t[0])).transpose();
            E.col(1) = (X0.row(t[2]) - X0.row(t[0])).transpose();
            set.ref.push_back(E.inverse());
            set.w.push_back(0.5 * E.determinant());
        }
    }
}

// A fan over each inner loop the faults involve, its centre a new vertex at the loop's mean
// (in `start`), aiming for the 3D fan to the loop's 3D centroid. Returns the centres.
std::vector<Eigen::RowVector2d> add_hole_fans(const Mesh& mesh, const RowMatrix2d& start, const Boundary& b, const Faults& faults,
                                              const std::vector<double>& scale, double fan_weight, TriangleSet& set) {
    std::vector<Eigen::RowVector2d> centres;
    for (int k = 0; k < int(b.loops.size()); ++k) {
        if (k == b.outer || !faults.loop_involved[k]) continue;
        const std::vector<int>& loop = b.loops[k];
        const int centre = mesh.num_vertices() + int(centres.size());
        Eigen::RowVector2d c2 = Eigen::RowVector2d::Zero();
        Eigen::Vector3d c3 = Eigen::Vector3d::Zero();
        double s = 0.0;
        for (int v : loop) c2 += start.row(v), c3 += mesh.V.row(v).transpose(), s += scale[v];
        centres.push_back(c2 / double(loop.size()));
        c3 /= double(loop.size());
        s /= double(loop.size());
        for (const Eigen::RowVector3i& t : hole_fan(loop, centre)) {
            set.tris.push_back(t);
            add_3d_reference(mesh.V.row(t[0]), mesh.V.row(t[1]), c3, s, fan_weight, set.ref, set.w);
        }
    }
    return centres;
}

}  // namespace

Augmented augment(const Mesh& mesh, const RowMatrix2d& X0, const RowMatrix2d& start, const Boundary& b, const Faults& faults,
                  const std::vector<double>& scale, const std::vector<char>& free_chart, bool scaffold, bool whole_scaffold,
                  const RepairParams& params) {
    const int n = mesh.num_vertices();
    Augmented a;
    TriangleSet set;
    add_chart_faces(mesh, X0, faults, scale, set);
    const std::vector<Eigen::RowVector2d> centres = add_hole_fans(mesh, start, b, faults, scale, params.fan_weight, set);
    a.fans = int(centres.size());
    Scaffold sc;
    if (scaffold) {
        sc = build_scaffold(start, b.loops[b.outer], n + a.fans, params.scaffold_rings);
        for (int t = 0; t < sc.F.rows(); ++t) {
            set.tris.push_back(sc.F.row(t));
            set.ref.push_back(sc.ref_inverse[t]);
            set.w.push_back(params.scaffold_weight * sc.ref_area[t]);
        }
        a.scaffold_vertices = int(sc.X.rows());
    }
    const int total = n + a.fans + a.scaffold_vertices;
    a.X.resize(total, 2);
    a.X.topRows(n) = start;
    for (int i = 0; i < a.fans; ++i) a.X.row(n + i) = centres[i];
    if (a.scaffold_vertices) a.X.bottomRows(a.scaffold_vertices) = sc.X;
    a.problem.F.resize(int(set.tris.size()), 3);
    for (int t = 0; t < int(set.tris.size()); ++t) a.problem.F.row(t) = set.tris[t];
    a.problem.ref_inverse = std::move(set.ref);
    a.problem.weight = Eigen::Map<const Eigen::VectorXd>(set.w.data(), Eigen::Index(set.w.size()));
    a.problem.free.assign(total, 1);
    for (int v = 0; v < n; ++v) a.problem.free[v] = free_chart[v], a.free_chart += free_chart[v];
    if (a.scaffold_vertices) {
        const std::vector<char> moving = moving_scaffold(sc, a.X, n + a.fans, free_chart, whole_scaffold || a.free_chart == n);
        for (int s = 0; s < a.scaffold_vertices; ++s) a.problem.free[n + a.fans + s] = moving[s] && !sc.fixed[s];
    }
    return a;
}

double global_scale(const Mesh& mesh, const RowMatrix2d& X) {
    double uv = 0.0, surface = 0.0;
    for (int f = 0; f < mesh.num_faces(); ++f) {
        uv += 0.5 * std::abs(twice_area(X, mesh.F.row(f)));
        surface += face_area(mesh, f);
    }
    return surface > 0 && uv > 0 ? std::sqrt(uv / surface) : 1.0;
}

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

}  // namespace bfree::repair_detail
