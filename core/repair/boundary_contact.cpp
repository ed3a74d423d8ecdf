#include "core/repair/boundary_contact.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace bfree {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Roots of c0 + c1 t + c2 t^2 in (0, 1], ascending (NaN marks none).
std::pair<double, double> roots(double c0, double c1, double c2) {
    const double none = std::nan("");
    auto inside = [&](double t) { return t > 0.0 && t <= 1.0 ? t : none; };
    const double scale = std::max({std::abs(c0), std::abs(c1), std::abs(c2)});
    if (scale == 0.0) return {none, none};
    if (std::abs(c2) <= 1e-12 * scale) return {c1 != 0.0 ? inside(-c0 / c1) : none, none};
    const double disc = c1 * c1 - 4.0 * c2 * c0;
    if (disc < 0.0) return {none, none};
    const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));  // no cancellation
    double a = q / c2, b = q != 0.0 ? c0 / q : a;
    if (a > b) std::swap(a, b);
    return {inside(a), inside(b)};
}

// First t in (0, 1] where p + t dp lies on the segment from a + t da to b + t db, else 2.
double contact(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p, const Eigen::Vector2d& da,
               const Eigen::Vector2d& db, const Eigen::Vector2d& dp) {
    const Eigen::Vector2d e = b - a, de = db - da, w = p - a, dw = dp - da;
    const auto [t0, t1] = roots(cross(e, w), cross(e, dw) + cross(de, w), cross(de, dw));
    for (const double t : {t0, t1}) {
        if (!(t == t)) continue;
        const Eigen::Vector2d et = e + t * de, wt = w + t * dw;
        const double s = wt.dot(et), length2 = et.squaredNorm();
        if (s >= 0.0 && s <= length2) return t;
    }
    return 2.0;
}

struct Box {
    Eigen::Vector2d lo, hi;
};

Box swept(std::initializer_list<Eigen::Vector2d> points) {
    Box b{Eigen::Vector2d::Constant(INFINITY), Eigen::Vector2d::Constant(-INFINITY)};
    for (const Eigen::Vector2d& p : points) b.lo = b.lo.cwiseMin(p), b.hi = b.hi.cwiseMax(p);
    return b;
}

}  // namespace

double boundary_contact_step(const std::vector<std::vector<int>>& loops, const RowMatrix2d& X, const RowMatrix2d& D) {
    struct Edge {
        int a, b;
        Box box;
    };
    std::vector<Edge> edges;
    std::vector<int> vertices;
    double length = 0.0;
    auto moves = [&](int v) { return D(v, 0) != 0.0 || D(v, 1) != 0.0; };
    auto at = [&](int v) -> Eigen::Vector2d { return X.row(v).transpose(); };
    auto to = [&](int v) -> Eigen::Vector2d { return (X.row(v) + D.row(v)).transpose(); };
    for (const std::vector<int>& loop : loops)
        for (size_t k = 0; k < loop.size(); ++k) {
            const int a = loop[k], b = loop[(k + 1) % loop.size()];
            edges.push_back({a, b, swept({at(a), at(b), to(a), to(b)})});
            vertices.push_back(a);
            length += (at(b) - at(a)).norm();
        }
    if (edges.size() < 3) return 1.0;
    // Uniform grid over the swept boxes, cells one mean edge long; a box over kMaxCells cells
    // (a long step) is tested against everything instead.
    constexpr std::int64_t kMaxCells = 256;
    Box all = edges[0].box;
    for (const Edge& e : edges) all.lo = all.lo.cwiseMin(e.box.lo), all.hi = all.hi.cwiseMax(e.box.hi);
    const double cell = std::max(length / double(edges.size()), 1e-300);
    const int nx = std::clamp(int((all.hi.x() - all.lo.x()) / cell) + 1, 1, 4096);
    const int ny = std::clamp(int((all.hi.y() - all.lo.y()) / cell) + 1, 1, 4096);
    const double cx = (all.hi.x() - all.lo.x()) / nx + 1e-300, cy = (all.hi.y() - all.lo.y()) / ny + 1e-300;
    auto range = [&](const Box& b, int& x0, int& x1, int& y0, int& y1) {
        x0 = std::clamp(int((b.lo.x() - all.lo.x()) / cx), 0, nx - 1), x1 = std::clamp(int((b.hi.x() - all.lo.x()) / cx), 0, nx - 1);
        y0 = std::clamp(int((b.lo.y() - all.lo.y()) / cy), 0, ny - 1), y1 = std::clamp(int((b.hi.y() - all.lo.y()) / cy), 0, ny - 1);
        return std::int64_t(x1 - x0 + 1) * (y1 - y0 + 1) <= kMaxCells;
    };
    std::vector<std::pair<std::int64_t, int>> entries;  // (cell, edge)
    std::vector<int> large;                             // edges tested against every vertex
    for (int k = 0; k < int(edges.size()); ++k) {
        int x0, x1, y0, y1;
        if (!range(edges[k].box, x0, x1, y0, y1)) {
            large.push_back(k);
            continue;
        }
        for (int x = x0; x <= x1; ++x)
            for (int y = y0; y <= y1; ++y) entries.push_back({std::int64_t(x) * ny + y, k});
    }
    std::sort(entries.begin(), entries.end());
    double t = 1.0;
    auto test = [&](int v, int k) {
        const Edge& e = edges[k];
        if (v == e.a || v == e.b || !(moves(v) || moves(e.a) || moves(e.b))) return;
        const Box& b = e.box;
        const Eigen::Vector2d p = at(v), q = to(v);
        if (std::max(p.x(), q.x()) < b.lo.x() || std::min(p.x(), q.x()) > b.hi.x() ||
            std::max(p.y(), q.y()) < b.lo.y() || std::min(p.y(), q.y()) > b.hi.y())
            return;
        t = std::min(t, contact(at(e.a), at(e.b), p, D.row(e.a).transpose(), D.row(e.b).transpose(), D.row(v).transpose()));
    };
    std::vector<int> seen(edges.size(), -1);  // the last vertex each edge was tested against
    for (int v : vertices) {
        int x0, x1, y0, y1;
        const Box b = swept({at(v), to(v)});
        if (!range(b, x0, x1, y0, y1)) {
            for (int k = 0; k < int(edges.size()); ++k) test(v, k);
            continue;
        }
        for (int k : large) test(v, k);
        for (int x = x0; x <= x1; ++x)
            for (int y = y0; y <= y1; ++y) {
                const std::int64_t c = std::int64_t(x) * ny + y;
                auto it = std::lower_bound(entries.begin(), entries.end(), std::make_pair(c, -1));
                for (; it != entries.end() && it->first == c; ++it)
                    if (seen[it->second] != v) seen[it->second] = v, test(v, it->second);
            }
    }
    return t;
}

}  // namespace bfree
