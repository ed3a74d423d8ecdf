#pragma once
// holes=fill (METHOD.md): every inner boundary loop is closed by a fan around a virtual centre
// vertex (the loop's 3D centroid) for stages 0-2. Virtual vertices are appended after the
// original ones and virtual faces after the original faces, so truncation removes them.
#include <vector>

#include "core/mesh/mesh.h"
#include "core/param/boundary.h"

namespace bfree {

struct FilledMesh {
    Mesh mesh;                // original vertices and faces first
    int original_vertices = 0;
};

FilledMesh fill_holes(const Mesh& mesh, const Boundary& boundary);

// The fan closing the hole `loop` (it runs a->b along its faces' half-edges) around the vertex
// `centre`: #loop triangles (b, a, centre), wound as the faces around it. Also the repair's
// virtual hole fans (core/repair/region.cpp).
std::vector<Eigen::RowVector3i> hole_fan(const std::vector<int>& loop, int centre);

}  // namespace bfree
