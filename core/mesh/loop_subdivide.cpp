#include "core/mesh/loop_subdivide.h"

#include <cmath>
#include <vector>

#include "core/mesh/topology.h"

namespace bfree {

Mesh loop_subdivide(const Mesh& mesh) {
    const int nv = mesh.num_vertices();
    const EdgeIncidence inc = edge_incidence(mesh.F);
    const int ne = static_cast<int>(inc.E.rows());
    // Opposite corners of each edge (for the 3/8, 1/8 rule) and vertex neighbourhoods.
    std::vector<int> opposite_sum_count(ne, 0);
    RowMatrix3d opposite = RowMatrix3d::Zero(ne, 3);
    std::vector<int> face_edge(3 * mesh.num_faces());
    for (int f = 0; f < mesh.num_faces(); ++f)
        for (int c = 0; c < 3; ++c) {
            const int e = find_edge(inc.E, mesh.F(f, c), mesh.F(f, (c + 1) % 3));
            face_edge[3 * f + c] = e;
            opposite.row(e) += mesh.V.row(mesh.F(f, (c + 2) % 3));
            ++opposite_sum_count[e];
        }
    std::vector<char> on_boundary(nv, 0);
    RowMatrix3d ring_sum = RowMatrix3d::Zero(nv, 3), boundary_sum = RowMatrix3d::Zero(nv, 3);
    std::vector<int> valence(nv, 0);
    for (int e = 0; e < ne; ++e) {
        const int a = inc.E(e, 0), b = inc.E(e, 1);
        ring_sum.row(a) += mesh.V.row(b);
        ring_sum.row(b) += mesh.V.row(a);
        ++valence[a];
        ++valence[b];
        if (inc.face_count[e] == 1) {
            on_boundary[a] = on_boundary[b] = 1;
            boundary_sum.row(a) += mesh.V.row(b);
            boundary_sum.row(b) += mesh.V.row(a);
        }
    }
    Mesh out;
    out.V.resize(nv + ne, 3);
    for (int v = 0; v < nv; ++v) {
        if (on_boundary[v]) {
            out.V.row(v) = 0.75 * mesh.V.row(v) + 0.125 * boundary_sum.row(v);
        } else {
            const double n = valence[v];
            const double t = 0.375 + 0.25 * std::cos(2.0 * M_PI / n);
            const double beta = (0.625 - t * t) / n;
            out.V.row(v) = (1.0 - n * beta) * mesh.V.row(v) + beta * ring_sum.row(v);
        }
    }
    for (int e = 0; e < ne; ++e) {
        const Eigen::RowVector3d a = mesh.V.row(inc.E(e, 0)), b = mesh.V.row(inc.E(e, 1));
        out.V.row(nv + e) = opposite_sum_count[e] == 2 ? Eigen::RowVector3d(0.375 * (a + b) + 0.125 * opposite.row(e))
                                                       : Eigen::RowVector3d(0.5 * (a + b));
    }
    out.F.resize(4 * mesh.num_faces(), 3);
    for (int f = 0; f < mesh.num_faces(); ++f) {
        const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
        const int ab = nv + face_edge[3 * f], bc = nv + face_edge[3 * f + 1], ca = nv + face_edge[3 * f + 2];
        out.F.row(4 * f) << a, ab, ca;
        out.F.row(4 * f + 1) << ab, b, bc;
        out.F.row(4 * f + 2) << ca, bc, c;
        out.F.row(4 * f + 3) << ab, bc, ca;
    }
    return out;
}

}  // namespace bfree
