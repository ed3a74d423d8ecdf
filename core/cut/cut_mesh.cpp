#include "core/cut/cut_mesh.h"

#include <numeric>

#include "core/error.h"

namespace bfree {

CutMesh cut_along_edges(const Mesh& mesh, const EdgeList& edges) {
    const EdgeIncidence incidence = edge_incidence(mesh.F);
    std::vector<char> is_cut(incidence.E.rows(), 0);
    for (int k = 0; k < edges.rows(); ++k) {
        const int e = find_edge(incidence.E, edges(k, 0), edges(k, 1));
        if (e < 0)
            throw InvalidInputError("cut_along_edges: (" + std::to_string(edges(k, 0)) + ", " +
                                    std::to_string(edges(k, 1)) + ") is not an edge of the mesh");
        is_cut[e] = 1;
    }
    const CornerVertices split = split_along_edges(mesh.F, mesh.num_vertices(), incidence, is_cut);
    CutMesh out;
    out.to_original = split.origin;
    out.mesh.F = split.corner_vertex;
    out.mesh.V.resize(split.origin.size(), 3);
    for (size_t i = 0; i < split.origin.size(); ++i) out.mesh.V.row(i) = mesh.V.row(split.origin[i]);
    return out;
}

CutMesh identity_cut(const Mesh& mesh) {
    CutMesh out;
    out.mesh = mesh;
    out.to_original.resize(mesh.num_vertices());
    std::iota(out.to_original.begin(), out.to_original.end(), 0);
    return out;
}

}  // namespace bfree
