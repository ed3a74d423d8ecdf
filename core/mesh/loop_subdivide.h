#pragma once
// Loop subdivision (Loop 1987): every triangle splits into four; boundary curves use the cubic
// B-spline rules, so a cut disk stays a disk with the same topology and 4x the faces.
#include "core/mesh/mesh.h"

namespace bfree {

// One subdivision step. `mesh` must be manifold.
Mesh loop_subdivide(const Mesh& mesh);

}  // namespace bfree
