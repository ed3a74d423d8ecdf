#include "core/repair/scaffold.h"

#include <algorithm>
#include <cmath>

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

}  // namespace bfree
