#include "core/repair/scaffold.h"

#include <algorithm>
#include <cmath>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

namespace bfree {
namespace {

// Angle of each loop vertex's scaffold strip: its own direction from the centre, made to grow
// monotonically along the loop (the annulus needs that), blended with a little of the arc-length
// angle so that no two strips share a direction. Strips then run outward where the chart is
// star-shaped around the centre instead of across its arms. Where the loop runs backwards around
// the centre for a quarter of its length or more (a chart wound on itself), the directions say
// little and the angle is the arc length alone.
std::vector<double> loop_angles(const RowMatrix2d& X, const std::vector<int>& loop, const Eigen::RowVector2d& centre) {
    const int m = int(loop.size());
    std::vector<double> s(m, 0.0);
    for (int j = 1; j < m; ++j) s[j] = s[j - 1] + (X.row(loop[j]) - X.row(loop[j - 1])).norm();
    const double total = s[m - 1] + (X.row(loop[0]) - X.row(loop[m - 1])).norm();
    auto direction = [&](int j) {
        const Eigen::RowVector2d d = X.row(loop[j]) - centre;
        return std::atan2(d.y(), d.x());
    };
    const double start = direction(0), end = start + 2.0 * M_PI;
    std::vector<double> polar(m), arc(m);
    double unwrapped = start, highest = start, backwards = 0.0;
    for (int j = 0; j < m; ++j) {
        if (j > 0) unwrapped += std::remainder(direction(j) - direction(j - 1), 2.0 * M_PI);
        if (j > 0 && unwrapped < highest) backwards += s[j] - s[j - 1];
        highest = std::clamp(std::max(highest, unwrapped), start, end);
        polar[j] = highest;
        arc[j] = start + 2.0 * M_PI * (total > 0 ? s[j] / total : double(j) / m);
    }
    const double w = backwards < 0.25 * total ? 0.95 : 0.0;
    std::vector<double> theta(m);
    for (int j = 0; j < m; ++j) theta[j] = w * polar[j] + (1.0 - w) * arc[j];
    return theta;
}

}  // namespace

Scaffold build_scaffold(const RowMatrix2d& X, const std::vector<int>& loop, int first_index, int rings) {
    const int m = int(loop.size());
    const Eigen::RowVector2d centre = X.colwise().mean();
    double radius = 0.0, perimeter = 0.0;
    for (int v = 0; v < X.rows(); ++v) radius = std::max(radius, (X.row(v) - centre).norm());
    for (int j = 0; j < m; ++j) perimeter += (X.row(loop[(j + 1) % m]) - X.row(loop[j])).norm();
    radius *= 1.3;
    const double inner = std::max(perimeter / (2.0 * M_PI), 1e-12);
    const double outer = std::max(radius, 2.0 * inner);
    const std::vector<double> theta = loop_angles(X, loop, centre);

    Scaffold s;
    s.X.resize(m * rings, 2);
    s.fixed.assign(m * rings, 0);
    RowMatrix2d ideal(m * (rings + 1), 2);  // ring 0 = the loop, for reference shapes only
    auto t_of = [&](int r) { return std::pow(double(r) / rings, 2.0); };  // denser near the chart
    for (int r = 0; r <= rings; ++r)
        for (int j = 0; j < m; ++j) {
            const Eigen::RowVector2d dir(std::cos(theta[j]), std::sin(theta[j]));
            const double t = t_of(r);
            ideal.row(r * m + j) = (inner + t * (outer - inner)) * dir;
            if (r == 0) continue;
            s.X.row((r - 1) * m + j) = (1.0 - t) * X.row(loop[j]) + t * (centre + radius * dir);
            s.fixed[(r - 1) * m + j] = r == rings;
        }
    auto id = [&](int r, int j) { return r == 0 ? loop[j % m] : first_index + (r - 1) * m + j % m; };
    auto ideal_row = [&](int r, int j) { return r * m + j % m; };
    s.F.resize(2 * m * rings, 3);
    s.ref_inverse.resize(2 * m * rings);
    s.ref_area.resize(2 * m * rings);
    int f = 0;
    auto add = [&](int r0, int j0, int r1, int j1, int r2, int j2) {
        s.F.row(f) << id(r0, j0), id(r1, j1), id(r2, j2);
        Eigen::Matrix2d E;
        E.col(0) = (ideal.row(ideal_row(r1, j1)) - ideal.row(ideal_row(r0, j0))).transpose();
        E.col(1) = (ideal.row(ideal_row(r2, j2)) - ideal.row(ideal_row(r0, j0))).transpose();
        s.ref_inverse[f] = E.inverse();
        s.ref_area[f] = 0.5 * E.determinant();
        ++f;
    };
    for (int r = 0; r < rings; ++r)
        for (int j = 0; j < m; ++j) {
            add(r, j, r + 1, j + 1, r, j + 1);  // counter-clockwise for a counter-clockwise loop
            add(r, j, r + 1, j, r + 1, j + 1);
        }
    return s;
}

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<
    Kernel, CGAL::Triangulation_face_base_with_info_2<int, Kernel>>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<
    Kernel, CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>, CGAL::No_constraint_intersection_tag>;

// Each finite face's info: how many constraints separate it from the infinite face (0 outside
// the square, 1 between square and loop, 2 inside the loop).
void mark_nesting(Cdt& cdt) {
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
    std::vector<Cdt::Face_handle> front{cdt.infinite_face()}, next;
    cdt.infinite_face()->info() = 0;
    for (int level = 0; !front.empty(); ++level) {
        while (!front.empty()) {
            const Cdt::Face_handle f = front.back();
            front.pop_back();
            for (int i = 0; i < 3; ++i) {
                const Cdt::Face_handle g = f->neighbor(i);
                if (g->info() != -1) continue;
                if (cdt.is_constrained({f, i})) next.push_back(g);
                else {
                    g->info() = level;
                    front.push_back(g);
                }
            }
        }
        for (const Cdt::Face_handle& g : next)
            if (g->info() == -1) g->info() = level + 1, front.push_back(g);
        next.clear();
    }
}

}  // namespace

Scaffold triangulate_exterior(const RowMatrix2d& X, const std::vector<int>& loop, int first_index, double margin) {
    Scaffold s;
    const Eigen::RowVector2d lo = X.colwise().minCoeff(), hi = X.colwise().maxCoeff(), centre = 0.5 * (lo + hi);
    const double half = std::max(margin * 0.5 * (hi - lo).norm(), 1e-12);
    s.X.resize(4, 2);
    s.X << centre.x() - half, centre.y() - half, centre.x() + half, centre.y() - half, centre.x() + half,
        centre.y() + half, centre.x() - half, centre.y() + half;
    s.fixed.assign(4, 1);
    Cdt cdt;
    std::vector<Cdt::Vertex_handle> handles;
    try {
        for (int k = 0; k < 4; ++k) {
            handles.push_back(cdt.insert(Kernel::Point_2(s.X(k, 0), s.X(k, 1))));
            handles.back()->info() = first_index + k;
        }
        for (int k = 0; k < 4; ++k) cdt.insert_constraint(handles[k], handles[(k + 1) % 4]);
        std::vector<Cdt::Vertex_handle> on_loop;
        for (int v : loop) {
            on_loop.push_back(cdt.insert(Kernel::Point_2(X(v, 0), X(v, 1))));
            on_loop.back()->info() = v;
        }
        if (int(cdt.number_of_vertices()) != 4 + int(loop.size())) return {};  // coinciding vertices
        for (size_t j = 0; j < loop.size(); ++j) cdt.insert_constraint(on_loop[j], on_loop[(j + 1) % loop.size()]);
    } catch (const std::exception&) {  // constraints that intersect (CGAL::Failure_exception and others)
        return {};
    }
    if (int(cdt.number_of_vertices()) != 4 + int(loop.size())) return {};
    mark_nesting(cdt);
    std::vector<Eigen::RowVector3i> tris;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
        if (f->info() == 1) tris.emplace_back(f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info());
    auto position = [&](int i) -> Eigen::RowVector2d {
        if (i >= first_index) return s.X.row(i - first_index);
        return X.row(i);
    };
    s.F.resize(int(tris.size()), 3);
    s.ref_inverse.resize(tris.size());
    s.ref_area.resize(int(tris.size()));
    for (int t = 0; t < int(tris.size()); ++t) {
        s.F.row(t) = tris[t];
        Eigen::Matrix2d E;
        E.col(0) = (position(tris[t][1]) - position(tris[t][0])).transpose();
        E.col(1) = (position(tris[t][2]) - position(tris[t][0])).transpose();
        if (!(E.determinant() > 0)) return {};
        s.ref_inverse[t] = E.inverse();
        s.ref_area[t] = 0.5 * E.determinant();
    }
    return s;
}

}  // namespace bfree
