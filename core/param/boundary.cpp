#include "core/param/boundary.h"

#include <cmath>

#include "core/error.h"
#include "core/mesh/topology.h"

namespace bfree {

std::vector<int> Boundary::all_vertices() const {
    std::vector<int> all;
    for (const auto& loop : loops) all.insert(all.end(), loop.begin(), loop.end());
    return all;
}

Boundary find_boundary(const Mesh& mesh) {
    Boundary b;
    b.loops = boundary_loops(mesh.F, mesh.num_vertices(), &b.faces);
    if (b.loops.empty()) throw TopologyError("find_boundary: mesh has no boundary loop (closed surface)");
    double longest = -1.0;
    for (int k = 0; k < int(b.loops.size()); ++k) {
        const double length = loop_length(mesh.V, b.loops[k]);
        if (length > longest) {
            longest = length;
            b.outer = k;
        }
    }
    return b;
}

RowMatrix2d circle_boundary(const RowMatrix3d& V, const std::vector<int>& loop, Spacing spacing) {
    const int n = static_cast<int>(loop.size());
    std::vector<double> step(n);
    for (int k = 0; k < n; ++k) {
        const double length = (V.row(loop[(k + 1) % n]) - V.row(loop[k])).norm();
        step[k] = spacing == Spacing::Uniform ? 1.0 : spacing == Spacing::SqrtLength ? std::sqrt(length) : length;
    }
    double total = 0.0;
    for (double s : step) total += s;
    RowMatrix2d P(n, 2);
    double s = 0.0;
    for (int k = 0; k < n; ++k) {
        const double t = 2.0 * M_PI * s / total;
        P.row(k) << std::cos(t), std::sin(t);
        s += step[k];
    }
    return P;
}

}  // namespace bfree
