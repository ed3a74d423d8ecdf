#pragma once
// Pairs of UV boundary edges that cross: a map can have no flipped triangle and still overlap
// itself along its boundary (METRICS.md).
#include <utility>
#include <vector>

#include "core/mesh/mesh.h"

namespace bfree {

// Boundary edges of the UV connectivity FUV (#F by 3) whose segments in UV (#U by 2) intersect,
// excluding pairs that share an endpoint. Uniform-grid broad phase, O(m) for m boundary edges
// of similar length. Returns the crossing pairs as pairs of faces owning the two edges.
std::vector<std::pair<int, int>> boundary_self_intersections(const RowMatrix3i& FUV, const RowMatrix2d& UV);

// The same for boundary loops already known: loops[l] a closed vertex loop, faces[l][k] the face
// of its edge loops[l][k] -> loops[l][k + 1] (boundary_loops gives both).
std::vector<std::pair<int, int>> boundary_self_intersections(const std::vector<std::vector<int>>& loops,
                                                             const std::vector<std::vector<int>>& faces,
                                                             const RowMatrix2d& UV);

int count_boundary_self_intersections(const RowMatrix3i& FUV, const RowMatrix2d& UV);

}  // namespace bfree
