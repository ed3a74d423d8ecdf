#include "core/metrics/boundary_intersections.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/mesh/topology.h"

namespace bfree {
namespace {

struct Segment {
    int a, b, face;
};

double orient(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
}

bool on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
}

bool segments_intersect(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& q1,
                        const Eigen::Vector2d& q2) {
    const double d1 = orient(q1, q2, p1), d2 = orient(q1, q2, p2);
    const double d3 = orient(p1, p2, q1), d4 = orient(p1, p2, q2);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
    return (d1 == 0 && on_segment(q1, q2, p1)) || (d2 == 0 && on_segment(q1, q2, p2)) ||
           (d3 == 0 && on_segment(p1, p2, q1)) || (d4 == 0 && on_segment(p1, p2, q2));
}

std::vector<Segment> boundary_segments(const std::vector<std::vector<int>>& loops,
                                       const std::vector<std::vector<int>>& owners, const RowMatrix2d& UV) {
    std::vector<Segment> segs;
    for (size_t l = 0; l < loops.size(); ++l)
        for (size_t k = 0; k < loops[l].size(); ++k) {
            const int a = loops[l][k], b = loops[l][(k + 1) % loops[l].size()];
            if (UV.row(a).allFinite() && UV.row(b).allFinite()) segs.push_back({a, b, owners[l][k]});
        }
    return segs;
}

// 1, or the power of two (exact) that brings a layout far from unit size near it: the
// crossing tests multiply differences, which underflow at 1e-300 and overflow at 1e300.
double to_unit_size(const RowMatrix2d& UV) {
    double extent = 0.0;
    for (int k = 0; k < 2; ++k) {
        const auto finite = UV.col(k).array().isFinite();
        if (!finite.any()) continue;
        extent = std::max(extent, finite.select(UV.col(k).array(), -INFINITY).maxCoeff() -
                                      finite.select(UV.col(k).array(), INFINITY).minCoeff());
    }
    if (!(extent > 0.0) || !std::isfinite(extent) || (extent >= 1e-40 && extent <= 1e40)) return 1.0;
    return std::ldexp(1.0, -std::ilogb(extent));
}

}  // namespace

std::vector<std::pair<int, int>> boundary_self_intersections(const RowMatrix3i& FUV, const RowMatrix2d& UV) {
    std::vector<std::vector<int>> faces;
    const auto loops = boundary_loops(FUV, static_cast<int>(UV.rows()), &faces);
    return boundary_self_intersections(loops, faces, UV);
}

std::vector<std::pair<int, int>> boundary_self_intersections(const std::vector<std::vector<int>>& loops,
                                                             const std::vector<std::vector<int>>& faces,
                                                             const RowMatrix2d& UV) {
    if (const double f = to_unit_size(UV); f != 1.0) return boundary_self_intersections(loops, faces, RowMatrix2d(UV * f));
    const std::vector<Segment> segs = boundary_segments(loops, faces, UV);
    std::vector<std::pair<int, int>> crossings;
    if (segs.size() < 2) return crossings;
    Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
    double total = 0.0;
    for (const Segment& s : segs) {
        lo = lo.cwiseMin(UV.row(s.a).transpose()).cwiseMin(UV.row(s.b).transpose());
        hi = hi.cwiseMax(UV.row(s.a).transpose()).cwiseMax(UV.row(s.b).transpose());
        total += (UV.row(s.a) - UV.row(s.b)).norm();
    }
    // Cells about one mean edge long, at most ~4 per segment in each direction on average.
    const double cell = std::max(total / segs.size(), 1e-300);
    const int nx = std::clamp(int((hi.x() - lo.x()) / cell) + 1, 1, 4096);
    const int ny = std::clamp(int((hi.y() - lo.y()) / cell) + 1, 1, 4096);
    const double cx = (hi.x() - lo.x()) / nx + 1e-300, cy = (hi.y() - lo.y()) / ny + 1e-300;
    auto cell_of = [&](double v, double origin, double size, int n) {
        return std::clamp(int((v - origin) / size), 0, n - 1);
    };
    std::vector<std::pair<std::int64_t, int>> entries;  // (cell, segment)
    for (int k = 0; k < int(segs.size()); ++k) {
        const Eigen::Vector2d a = UV.row(segs[k].a), b = UV.row(segs[k].b);
        const int x0 = cell_of(std::min(a.x(), b.x()), lo.x(), cx, nx), x1 = cell_of(std::max(a.x(), b.x()), lo.x(), cx, nx);
        const int y0 = cell_of(std::min(a.y(), b.y()), lo.y(), cy, ny), y1 = cell_of(std::max(a.y(), b.y()), lo.y(), cy, ny);
        for (int x = x0; x <= x1; ++x)
            for (int y = y0; y <= y1; ++y) entries.push_back({std::int64_t(x) * ny + y, k});
    }
    std::sort(entries.begin(), entries.end());
    std::vector<std::pair<int, int>> candidates;
    for (size_t i = 0; i < entries.size();) {
        size_t j = i;
        while (j < entries.size() && entries[j].first == entries[i].first) ++j;
        for (size_t p = i; p < j; ++p)
            for (size_t q = p + 1; q < j; ++q) candidates.push_back({entries[p].second, entries[q].second});
        i = j;
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    for (const auto& [p, q] : candidates) {
        const Segment &s = segs[p], &t = segs[q];
        if (s.a == t.a || s.a == t.b || s.b == t.a || s.b == t.b) continue;
        if (segments_intersect(UV.row(s.a), UV.row(s.b), UV.row(t.a), UV.row(t.b)))
            crossings.push_back({s.face, t.face});
    }
    return crossings;
}

int count_boundary_self_intersections(const RowMatrix3i& FUV, const RowMatrix2d& UV) {
    return static_cast<int>(boundary_self_intersections(FUV, UV).size());
}

}  // namespace bfree
