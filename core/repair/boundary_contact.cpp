#include "core/repair/boundary_contact.h"

#include <algorithm>
#include <array>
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
    bool overlaps(const Box& o) const { return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all(); }
};

Box swept(std::initializer_list<Eigen::Vector2d> points) {
    Box b{Eigen::Vector2d::Constant(INFINITY), Eigen::Vector2d::Constant(-INFINITY)};
    for (const Eigen::Vector2d& p : points) b.lo = b.lo.cwiseMin(p), b.hi = b.hi.cwiseMax(p);
    return b;
}

// Uniform grid over boxes (the broad phase), cells `cell` wide; a box over kMaxCells cells (a
// long step) is kept in a list that every query visits instead.
class BoxGrid {
  public:
    BoxGrid(const std::vector<Box>& boxes, double cell) : seen_(boxes.size(), -1) {
        all_ = boxes.front();
        for (const Box& b : boxes) all_.lo = all_.lo.cwiseMin(b.lo), all_.hi = all_.hi.cwiseMax(b.hi);
        for (int d = 0; d < 2; ++d) {
            n_[d] = std::clamp(int((all_.hi[d] - all_.lo[d]) / cell) + 1, 1, 4096);
            size_[d] = (all_.hi[d] - all_.lo[d]) / n_[d] + 1e-300;
        }
        for (int k = 0; k < int(boxes.size()); ++k)
            if (!each_cell(boxes[k], [&](std::int64_t c) { entries_.push_back({c, k}); })) large_.push_back(k);
        std::sort(entries_.begin(), entries_.end());
    }

    // Calls f(k) once for each box k that may overlap `query` (tag: a new number per query).
    template <class F>
    void visit(const Box& query, int tag, F f) {
        for (int k : large_) f(k);
        auto cell = [&](std::int64_t c) {
            auto it = std::lower_bound(entries_.begin(), entries_.end(), std::make_pair(c, -1));
            for (; it != entries_.end() && it->first == c; ++it)
                if (seen_[size_t(it->second)] != tag) seen_[size_t(it->second)] = tag, f(it->second);
        };
        if (!each_cell(query, cell))
            for (int k = 0; k < int(seen_.size()); ++k) f(k);
    }

  private:
    // f(cell) for the cells `b` covers; false (and no call) where they are over kMaxCells.
    template <class F>
    bool each_cell(const Box& b, F f) const {
        constexpr std::int64_t kMaxCells = 256;
        int lo[2], hi[2];
        for (int d = 0; d < 2; ++d) {
            lo[d] = std::clamp(int((b.lo[d] - all_.lo[d]) / size_[d]), 0, n_[d] - 1);
            hi[d] = std::clamp(int((b.hi[d] - all_.lo[d]) / size_[d]), 0, n_[d] - 1);
        }
        if (std::int64_t(hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) > kMaxCells) return false;
        for (int x = lo[0]; x <= hi[0]; ++x)
            for (int y = lo[1]; y <= hi[1]; ++y) f(std::int64_t(x) * n_[1] + y);
        return true;
    }

    Box all_;
    int n_[2];
    double size_[2];
    std::vector<std::pair<std::int64_t, int>> entries_;  // (cell, box)
    std::vector<int> large_;
    std::vector<int> seen_;  // per box, the last query's tag that visited it
};

}  // namespace

double boundary_contact_step(const std::vector<std::vector<int>>& loops, const RowMatrix2d& X, const RowMatrix2d& D) {
    auto at = [&](int v) -> Eigen::Vector2d { return X.row(v).transpose(); };
    auto to = [&](int v) -> Eigen::Vector2d { return (X.row(v) + D.row(v)).transpose(); };
    auto moves = [&](int v) { return D(v, 0) != 0.0 || D(v, 1) != 0.0; };
    std::vector<std::array<int, 2>> edges;  // loop[k] -> loop[k + 1]; loop[k] is each loop vertex once
    std::vector<Box> boxes;                 // each edge's, swept along the step
    double length = 0.0;
    for (const std::vector<int>& loop : loops)
        for (size_t k = 0; k < loop.size(); ++k) {
            const int a = loop[k], b = loop[(k + 1) % loop.size()];
            edges.push_back({a, b});
            boxes.push_back(swept({at(a), at(b), to(a), to(b)}));
            length += (at(b) - at(a)).norm();
        }
    if (edges.size() < 3) return 1.0;
    BoxGrid grid(boxes, std::max(length / double(edges.size()), 1e-300));  // cells one mean edge long
    double t = 1.0;
    for (int i = 0; i < int(edges.size()); ++i) {
        const int v = edges[i][0];
        const Box path = swept({at(v), to(v)});
        grid.visit(path, i, [&](int k) {
            const auto [a, b] = edges[k];
            if (v == a || v == b || !(moves(v) || moves(a) || moves(b)) || !path.overlaps(boxes[k])) return;
            t = std::min(t, contact(at(a), at(b), at(v), D.row(a).transpose(), D.row(b).transpose(), D.row(v).transpose()));
        });
    }
    return t;
}

}  // namespace bfree
