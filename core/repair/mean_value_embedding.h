#pragma once
// Floater's mean value embedding (Floater, "Mean value coordinates", CAGD 20(1), 2003): each
// movable vertex becomes the combination of its neighbours with weights
//   w_ij = (tan(a/2) + tan(b/2)) / |r_j - r_i|,
// a and b the angles at i beside edge ij in the reference triangles. The weights are positive
// whatever the triangles' shapes, so with a convex fixed ring the map has no folds, as Tutte's
// uniform one (Floater 2003, "One-to-one piecewise linear mappings over triangulations"); unlike
// it, a planar mesh with its own boundary comes back unchanged (linear precision), and a curved
// one keeps far more of its angles.
#include <vector>

#include "core/repair/untangle.h"

namespace bfree {

// Moves the `movable` rows of X (#X by 2) to the embedding of p's triangles (references from
// p.ref_inverse), the other rows fixed. Returns false, X unchanged, when the sparse LU fails
// (no fixed row reachable, or non-finite references).
bool mean_value_embedding(const UntangleProblem& p, const std::vector<char>& movable, RowMatrix2d& X);

}  // namespace bfree
