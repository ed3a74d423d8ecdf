#pragma once
// Boundary loops of a disk-like mesh and the stage-0 circle boundary.
#include <vector>

#include "core/mesh/mesh.h"
#include "core/param/options.h"

namespace bfree {

struct Boundary {
    std::vector<std::vector<int>> loops;  // face-orientation order (counter-clockwise outer loop)
    std::vector<std::vector<int>> faces;  // faces[l][k]: the face of edge loops[l][k] -> loops[l][k + 1]
    int outer = -1;                       // index of the longest loop by 3D length
    std::vector<int> all_vertices() const;  // every boundary vertex, loop by loop
};

// Throws TopologyError when the mesh has no boundary.
Boundary find_boundary(const Mesh& mesh);

// Positions on the unit circle, loop[0] at angle 0, counter-clockwise, spaced by 3D arc
// length or another Spacing. Returns #loop by 2.
RowMatrix2d circle_boundary(const RowMatrix3d& V, const std::vector<int>& loop, Spacing spacing);

}  // namespace bfree
