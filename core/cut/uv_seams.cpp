#include "core/cut/uv_seams.h"

#include <algorithm>
#include <array>
#include <vector>

#include "core/mesh/validate.h"

namespace bfree {

EdgeList uv_seam_edges(const Mesh& mesh, const RowMatrix3i& FUV) {
    std::vector<std::array<int, 4>> sides;  // per face edge: its vertices (low, high) and their uv indices
    sides.reserve(size_t(mesh.num_faces()) * 3);
    for (int f = 0; f < mesh.num_faces(); ++f)
        for (int c = 0; c < 3; ++c) {
            int a = mesh.F(f, c), b = mesh.F(f, (c + 1) % 3), ua = FUV(f, c), ub = FUV(f, (c + 1) % 3);
            if (a > b) std::swap(a, b), std::swap(ua, ub);
            sides.push_back({a, b, ua, ub});
        }
    std::sort(sides.begin(), sides.end());  // an edge's two sides next to each other
    std::vector<std::array<int, 2>> seams;
    for (size_t k = 1; k < sides.size(); ++k)
        if (sides[k][0] == sides[k - 1][0] && sides[k][1] == sides[k - 1][1] &&
            (sides[k][2] != sides[k - 1][2] || sides[k][3] != sides[k - 1][3]))
            seams.push_back({sides[k][0], sides[k][1]});
    EdgeList edges(Eigen::Index(seams.size()), 2);
    for (size_t k = 0; k < seams.size(); ++k) edges.row(Eigen::Index(k)) << seams[k][0], seams[k][1];
    return edges;
}

EdgeList seam_cut(const Mesh& mesh, const RowMatrix3i& FUV) {
    if (FUV.rows() != mesh.num_faces()) return EdgeList(0, 2);
    const EdgeList seams = uv_seam_edges(mesh, FUV);
    if (seams.rows() == 0) return seams;
    const CutCheck cut = check_cut(mesh, seams);
    const MeshReport uncut = inspect(mesh);
    if (!cut.is_disk || (uncut.is_disk() && cut.after.boundary_loops.size() >= uncut.boundary_loops.size()))
        return EdgeList(0, 2);
    return seams;
}

}  // namespace bfree
