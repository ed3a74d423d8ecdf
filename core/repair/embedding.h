#pragma once
// Embeddings by convex combinations: each movable vertex becomes a weighted mean of its
// neighbours, the other vertices fixed. With positive weights and a convex fixed ring the map
// has no folds (Tutte 1963; Floater 2003, "One-to-one piecewise linear mappings over
// triangulations").
//   - Tutte's uniform weights (w_ij = 1 per face beside edge ij).
//   - Floater's mean value weights (Floater, "Mean value coordinates", CAGD 20(1), 2003):
//       w_ij = (tan(a/2) + tan(b/2)) / |r_j - r_i|,
//     a and b the angles at i beside edge ij in the reference triangles. They are positive
//     whatever the triangles' shapes; unlike Tutte's, a planar mesh with its own boundary comes
//     back unchanged (linear precision), and a curved one keeps far more of its angles.
#include <vector>

#include "core/repair/untangle.h"

namespace bfree {

// Moves the `movable` rows of X (#X by 2) to Tutte's embedding of the triangles F (#T by 3),
// the other rows fixed. Returns false, X unchanged, when the solve fails (a movable row with no
// path to a fixed one).
bool tutte_embedding(const RowMatrix3i& F, const std::vector<char>& movable, RowMatrix2d& X);

// Moves the `movable` rows of X (#X by 2) to the mean value embedding of p's triangles
// (references from p.ref_inverse), the other rows fixed. Returns false, X unchanged, when the
// sparse LU fails (no fixed row reachable, or non-finite references).
bool mean_value_embedding(const UntangleProblem& p, const std::vector<char>& movable, RowMatrix2d& X);

}  // namespace bfree
