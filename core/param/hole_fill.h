#pragma once
// holes=fill (METHOD.md): every inner boundary loop is closed by a fan around a virtual centre
// vertex (the loop's 3D centroid) for stages 0-2. Virtual vertices are appended after the
// original ones and virtual faces after the original faces, so truncation removes them.
#include "core/mesh/mesh.h"
#include "core/param/boundary.h"

namespace bfree {

struct FilledMesh {
    Mesh mesh;                // original vertices and faces first
    int original_vertices = 0;
};

FilledMesh fill_holes(const Mesh& mesh, const Boundary& boundary);

}  // namespace bfree
