#include "core/repair/straighten_curls.h"

#include <algorithm>
#include <numeric>

#include "core/metrics/boundary_intersections.h"

namespace bfree {
namespace {

// Sagitta of the arc a curl is laid on, as a share of its chord: enough to keep the chain's
// triangles away from zero area, small enough to stay clear of the loop beside it.
constexpr double kBulge = 0.1;

// Lays loop[first + 1 .. last] (indices modulo the loop size) on the arc from loop[first] to
// loop[last + 1], bulging to the right of the chord: outward on a counter-clockwise loop.
void lay_on_arc(const std::vector<int>& loop, const RowMatrix3d& V, int first, int last, RowMatrix2d& X) {
    const int n = int(loop.size());
    auto at = [&](int k) { return loop[((k % n) + n) % n]; };
    std::vector<double> along{0.0};
    for (int k = first; k <= last; ++k) along.push_back(along.back() + (V.row(at(k + 1)) - V.row(at(k))).norm());
    const Eigen::RowVector2d p = X.row(at(first)), q = X.row(at(last + 1)), chord = q - p;
    const Eigen::RowVector2d outward(chord.y(), -chord.x());
    for (int k = first + 1; k <= last; ++k) {
        const double t = along.back() > 0 ? along[size_t(k - first)] / along.back() : double(k - first) / (last + 1 - first);
        X.row(at(k)) = p + t * chord + 4.0 * kBulge * t * (1.0 - t) * outward;
    }
}

}  // namespace

int straighten_curls(const std::vector<int>& loop, const RowMatrix3d& V, int max_edges, RowMatrix2d& X) {
    const int n = int(loop.size());
    // Each edge "owned" by its own index, so that the crossings come back as pairs of edges.
    std::vector<std::vector<int>> loops{loop}, owners{std::vector<int>(size_t(n))};
    std::iota(owners[0].begin(), owners[0].end(), 0);
    std::vector<std::pair<int, int>> crossings = boundary_self_intersections(loops, owners, X);
    // A loop with more crossings than a curl may have edges is tangled, not curled (cheese: 2,031).
    if (int(crossings.size()) > max_edges) return -1;
    // Each pass straightens one curl and looks again: a curl's arc can meet its neighbour's.
    const int passes = 4 * int(crossings.size()) + 4;
    for (int straightened = 0; straightened < passes; ++straightened) {
        if (crossings.empty()) return straightened;
        const int i = std::min(crossings[0].first, crossings[0].second), j = std::max(crossings[0].first, crossings[0].second);
        // The chain between the two edges, the shorter way round: edge i ... edge j.
        const bool forward = j - i <= n - (j - i);
        const int first = forward ? i : j, last = forward ? j : i + n;
        if (last - first > max_edges) return -1;
        lay_on_arc(loop, V, first, last, X);
        crossings = boundary_self_intersections(loops, owners, X);
        if (int(crossings.size()) > max_edges) return -1;
    }
    return -1;
}

}  // namespace bfree
