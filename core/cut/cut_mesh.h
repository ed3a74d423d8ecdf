#pragma once
// Cutting a mesh open along edges: returns a new mesh plus the map back to the original
// vertices; the original is never edited. Faces keep their order and count.
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/topology.h"

namespace bfree {

struct CutMesh {
    Mesh mesh;                     // vertices split along the cut; unreferenced vertices dropped
    std::vector<int> to_original;  // #V(mesh) original vertex of each new vertex
};

// edges: #E by 2 vertex pairs (any order); each must be an edge of `mesh`, else
// InvalidInputError. An empty list only compacts away unreferenced vertices.
// Paths ending in the interior open a slit; edges on the boundary change nothing.
CutMesh cut_along_edges(const Mesh& mesh, const EdgeList& edges);

// The mesh as it is, with the identity map: what cut_along_edges(mesh, {}) returns when the
// mesh is manifold and has no unreferenced vertex (inspect() tells), without its edge pass.
CutMesh identity_cut(const Mesh& mesh);

}  // namespace bfree
