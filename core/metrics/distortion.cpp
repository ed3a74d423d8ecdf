#include "core/metrics/distortion.h"

#include "core/parallel.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/metrics/boundary_intersections.h"
#include "core/ops/tensors.h"

namespace bfree {
namespace {

double corner_angle(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
}

// |(x, y)|: sqrt of the sum of squares, and std::hypot only where that would overflow or
// underflow (entries beyond 1e150 or below 1e-150). hypot's guard on every face had made the
// repair's quick check of lion's 15K faces take 1.93 ms instead of 1.23.
double norm2(double x, double y) {
    const double q = x * x + y * y;
    return q > 1e-300 && q < 1e300 ? std::sqrt(q) : std::hypot(x, y);
}

// Singular values of a 2x2 matrix, closed form of METRICS.md.
void singular_values(const Eigen::Matrix2d& J, double& s1, double& s2) {
    const double a = J(0, 0), b = J(0, 1), c = J(1, 0), d = J(1, 1);
    const double cq = norm2(a + d, c - b) / 2.0, aq = norm2(a - d, c + b) / 2.0;
    s1 = cq + aq;
    s2 = std::abs(cq - aq);
}

// A power of two that brings X's typical edge (the median of each face's first edge) near 1
// where it is far from 1 (beyond 1e+-40), else 1. Products of four coordinates (areas
// squared, angles' dot and cross products) had over- or underflowed at 1e+-80 (a mesh at 1e80:
// qc null, angle error 22 deg instead of 2.7). The median, not the extent: one far vertex no
// face uses must not shrink the rest to nothing; a power of two keeps every bit.
template <class Matrix>
double rescale_factor(const Matrix& X, const RowMatrix3i& F) {
    double lo = INFINITY, hi = -INFINITY;  // the cheap test first: ordinary meshes stop here
    for (int r = 0; r < X.rows(); ++r)
        for (int c = 0; c < X.cols(); ++c)
            if (std::isfinite(X(r, c))) lo = std::min(lo, X(r, c)), hi = std::max(hi, X(r, c));
    if (!(hi > lo) || (hi - lo <= 1e40 && hi - lo >= 1e-40)) return 1.0;
    std::vector<double> edges;
    edges.reserve(F.rows());
    for (int f = 0; f < F.rows(); ++f) {
        const double e = safe_norm(X.row(F(f, 1)) - X.row(F(f, 0)));  // norm() alone: 0 at 1e-300
        if (e > 0.0 && std::isfinite(e)) edges.push_back(e);
    }
    if (edges.empty()) return 1.0;
    std::nth_element(edges.begin(), edges.begin() + edges.size() / 2, edges.end());
    const double typical = edges[edges.size() / 2];
    return typical > 1e40 || typical < 1e-40 ? std::ldexp(1.0, -std::ilogb(typical)) : 1.0;
}

}  // namespace

FaceDistortion face_distortion(const RowMatrix3d& V, const RowMatrix3i& F, const RowMatrix2d& UV,
                               const RowMatrix3i& FUV, Measure measure) {
    // Every value is scale-free but s1, s2 and the areas, which only ever weigh or are
    // normalized; far-out scales are computed at unit size.
    if (const double sv = rescale_factor(V, F), su = rescale_factor(UV, FUV); sv != 1.0 || su != 1.0)
        return face_distortion(V * sv, F, UV * su, FUV, measure);
    const int nf = static_cast<int>(F.rows());
    const bool angles = measure == Measure::All;
    FaceDistortion d;
    d.area3.resize(nf);
    d.area2.resize(nf);
    d.s1.resize(nf);
    d.s2.resize(nf);
    d.qc.resize(nf);
    d.log_area.setZero(nf);
    d.angle_ratio.resize(angles ? nf : 0, 3);
    d.angle_err_deg.resize(angles ? nf : 0, 3);
    d.flipped.assign(nf, 0);
    d.degenerate.assign(nf, 0);
    d.measure = measure;
#pragma omp parallel for schedule(static) if (nf >= kParallelMinFaces)
    for (int f = 0; f < nf; ++f) {
        const Matrix32d q = flatten_triangle(V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2)));
        Matrix32d u;
        for (int a = 0; a < 3; ++a) u.row(a) = UV.row(FUV(f, a));
        const Eigen::Matrix2d DU = edge_matrix(u), DQ = edge_matrix(q);
        d.area3(f) = 0.5 * DQ.determinant();
        d.area2(f) = 0.5 * DU.determinant();
        double longest = 0.0;
        for (int a = 0; a < 3; ++a) {
            const Eigen::Vector2d eu1 = u.row((a + 1) % 3) - u.row(a), eu2 = u.row((a + 2) % 3) - u.row(a);
            longest = std::max(longest, eu1.squaredNorm());
            if (!angles) continue;
            const Eigen::Vector2d eq1 = q.row((a + 1) % 3) - q.row(a), eq2 = q.row((a + 2) % 3) - q.row(a);
            const double uv_angle = corner_angle(eu1, eu2), angle3 = corner_angle(eq1, eq2);
            d.angle_ratio(f, a) = uv_angle / angle3;
            d.angle_err_deg(f, a) = std::abs(uv_angle - angle3) * 180.0 / M_PI;
        }
        d.degenerate[f] = !u.allFinite() || !(std::abs(2.0 * d.area2(f)) > 1e-12 * longest) ||
                          !(d.area3(f) > 0.0);
        singular_values(DU * DQ.inverse(), d.s1(f), d.s2(f));
        d.qc(f) = d.degenerate[f] ? INFINITY : d.s1(f) / d.s2(f);
    }
    // Majority orientation by 3D area (over faces with a sign); areas normalized over the whole
    // map (every face with finite UV), as METRICS.md defines them.
    double positive = 0, negative = 0, sum2 = 0, sum3 = 0;
    for (int f = 0; f < nf; ++f) {
        if (std::isfinite(d.area2(f)) && std::isfinite(d.area3(f))) {  // a repeated corner has NaN 3D area
            sum2 += std::abs(d.area2(f));
            sum3 += d.area3(f);
        }
        if (!d.degenerate[f]) (d.area2(f) > 0 ? positive : negative) += d.area3(f);
    }
    d.majority_sign = positive >= negative ? 1 : -1;
    for (int f = 0; f < nf; ++f) {
        if (d.degenerate[f]) continue;
        d.flipped[f] = d.area2(f) * d.majority_sign < 0;
        d.log_area(f) = std::log((std::abs(d.area2(f)) / sum2) / (d.area3(f) / sum3));
    }
    return d;
}

double weighted_percentile(const Eigen::VectorXd& values, const Eigen::VectorXd& weights,
                           const std::vector<char>& mask, double q) {
    // The first value in ascending order whose cumulative weight reaches q * total, found by
    // weighted quickselect: expected O(n), where sorting 1.25M faces took 0.4 s per call. Ties
    // share one value, so the answer does not depend on how they are ordered.
    std::vector<std::pair<double, double>> vw;  // (value, weight)
    vw.reserve(values.size());
    double total = 0.0;
    for (int i = 0; i < values.size(); ++i)
        if (mask[i]) {
            vw.push_back({values(i), weights(i)});
            total += weights(i);
        }
    if (vw.empty()) return 0.0;
    const double target = q * total;
    auto by_value = [](const auto& a, const auto& b) { return a.first < b.first; };
    size_t lo = 0, hi = vw.size();
    double below = 0.0;  // weight of the elements before lo
    while (hi - lo > 1) {
        const size_t mid = lo + (hi - lo) / 2;
        std::nth_element(vw.begin() + lo, vw.begin() + mid, vw.begin() + hi, by_value);
        double left = 0.0;
        for (size_t k = lo; k < mid; ++k) left += vw[k].second;
        if (below + left >= target) {
            hi = mid;
        } else if (below + left + vw[mid].second >= target) {
            return vw[mid].first;
        } else {
            below += left + vw[mid].second;
            lo = mid + 1;
        }
    }
    return lo < vw.size() ? vw[lo].first : std::max_element(vw.begin(), vw.end(), by_value)->first;
}

DistortionSummary summarize(const FaceDistortion& d, int boundary_self_intersections) {
    DistortionSummary s;
    const int nf = static_cast<int>(d.qc.size());
    s.faces = nf;
    s.boundary_self_intersections = boundary_self_intersections;
    std::vector<char> valid(nf);
    double weight = 0, sum2 = 0, sum3 = 0;  // weight: 3D area of the faces in the statistics
    for (int f = 0; f < nf; ++f) {
        valid[f] = !d.degenerate[f];
        s.flipped += d.flipped[f];
        s.degenerate += d.degenerate[f];
        if (std::isfinite(d.area2(f)) && std::isfinite(d.area3(f))) {  // a repeated corner has NaN 3D area
            sum2 += std::abs(d.area2(f));
            sum3 += d.area3(f);
        }
        if (valid[f]) weight += d.area3(f);
    }
    const Eigen::VectorXd log_abs = d.log_area.cwiseAbs();
    // Scale making sum|A2| = sum A3 over the whole map: singular values scale by the square
    // root of the area ratio.
    const double k = sum2 > 0 ? std::sqrt(sum3 / sum2) : 1.0;
    for (int f = 0; f < nf; ++f) {
        if (!valid[f]) continue;
        const double w = d.area3(f);
        s.qc_mean += w * d.qc(f);
        s.qc_max = std::max(s.qc_max, d.qc(f));
        s.area_log_abs_mean += w * log_abs(f);
        const double a = k * d.s1(f), b = k * d.s2(f);
        s.sym_dirichlet += w * (a * a + b * b + 1.0 / (a * a) + 1.0 / (b * b)) / 4.0;
    }
    if (weight > 0) {
        s.qc_mean /= weight;
        s.area_log_abs_mean /= weight;
        s.sym_dirichlet /= weight;
    }
    if (d.measure == Measure::NoAngles) {  // a quick check
        s.qc_p95 = s.area_log_abs_p95 = s.angle_err_mean_deg = std::numeric_limits<double>::quiet_NaN();
        return s;
    }
    s.qc_p95 = weighted_percentile(d.qc, d.area3, valid, 0.95);
    s.area_log_abs_p95 = weighted_percentile(log_abs, d.area3, valid, 0.95);
    double angle_sum = 0;
    int corners = 0;
    for (int f = 0; f < nf; ++f)
        for (int a = 0; a < 3; ++a)
            if (std::isfinite(d.angle_err_deg(f, a))) {
                angle_sum += d.angle_err_deg(f, a);
                ++corners;
            }
    s.angle_err_mean_deg = corners ? angle_sum / corners : 0.0;
    return s;
}

namespace {

// Union-find over UV vertices: the islands of orient_per_island().
struct UvIslands {
    std::vector<int> parent;
    explicit UvIslands(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int x) {
        while (parent[size_t(x)] != x) x = parent[size_t(x)] = parent[size_t(parent[size_t(x)])];
        return x;
    }
    void join(int a, int b) { parent[size_t(find(a))] = find(b); }
};

// Faces joined through a shared UV vertex, or across a 3D edge whose two ends have equal UV
// values on both sides (a file that gives each face its own vt, or a glTF split at hard
// normals, shares no UV index, and every face had been an island of its own).
UvIslands uv_islands(const RowMatrix3i& F, const RowMatrix2d& UV, const RowMatrix3i& FUV) {
    UvIslands islands(size_t(FUV.size() > 0 ? FUV.maxCoeff() + 1 : 0));
    const int nf = int(FUV.rows());
    for (int f = 0; f < nf; ++f)
        for (int c = 1; c < 3; ++c) islands.join(FUV(f, c), FUV(f, 0));
    struct Side {
        int lo, hi, face, lo_corner, hi_corner;
    };
    std::vector<Side> sides;
    sides.reserve(size_t(nf) * 3);
    for (int f = 0; f < nf; ++f)
        for (int c = 0; c < 3; ++c) {
            const int a = F(f, c), b = F(f, (c + 1) % 3), ca = c, cb = (c + 1) % 3;
            sides.push_back(a < b ? Side{a, b, f, ca, cb} : Side{b, a, f, cb, ca});
        }
    std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) { return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi; });
    for (size_t k = 0; k + 1 < sides.size(); ++k) {
        const Side &s = sides[k], &t = sides[k + 1];
        if (s.lo != t.lo || s.hi != t.hi) continue;
        const int s_lo = FUV(s.face, s.lo_corner), s_hi = FUV(s.face, s.hi_corner);
        const int t_lo = FUV(t.face, t.lo_corner), t_hi = FUV(t.face, t.hi_corner);
        if (UV.row(s_lo) == UV.row(t_lo) && UV.row(s_hi) == UV.row(t_hi)) islands.join(s_lo, t_lo);
    }
    return islands;
}

}  // namespace

int orient_per_island(FaceDistortion& d, const RowMatrix3i& F, const RowMatrix2d& UV, const RowMatrix3i& FUV) {
    const int nf = int(FUV.rows());
    UvIslands islands = uv_islands(F, UV, FUV);
    std::vector<double> positive(islands.parent.size(), 0.0), negative(islands.parent.size(), 0.0);
    std::vector<char> is_root(islands.parent.size(), 0);
    for (int f = 0; f < nf; ++f) {
        const int root = islands.find(FUV(f, 0));
        is_root[size_t(root)] = 1;
        if (!d.degenerate[f]) (d.area2(f) > 0 ? positive : negative)[size_t(root)] += d.area3(f);
    }
    for (int f = 0; f < nf; ++f) {
        const int root = islands.find(FUV(f, 0));
        const int sign = positive[size_t(root)] >= negative[size_t(root)] ? 1 : -1;
        d.flipped[f] = !d.degenerate[f] && d.area2(f) * sign < 0;
    }
    return int(std::count(is_root.begin(), is_root.end(), 1));
}

DistortionSummary distortion_summary(const RowMatrix3d& V, const RowMatrix3i& F, const RowMatrix2d& UV,
                                     const RowMatrix3i& FUV) {
    FaceDistortion d = face_distortion(V, F, UV, FUV);
    orient_per_island(d, F, UV, FUV);
    return summarize(d, count_boundary_self_intersections(FUV, UV));
}

}  // namespace bfree
