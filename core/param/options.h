#pragma once
// The options of METHOD.md, with their defaults.

namespace bfree {

// Inner boundary loops: free unknowns with natural boundary conditions (the paper), or closed
// by a temporary fan around a virtual centre for stages 0-2.
enum class Holes { Natural, Fill };

// Stage-0 weights: cotangent (symmetric, CHOLMOD) or Floater's mean-value (LU, UMFPACK).
enum class Weights { Cotan, MeanValue };

// Tensor weighting the quasi-harmonic operator: M = C^{-1} (default) or M = C (paper read literally).
enum class Tensor { Inverse, Literal };

// Stage-0 placement of the outer loop on the circle: by 3D arc length (the paper), one equal
// step per vertex, or by the square root of each edge's length (between the two: long edges
// of a cut through a thin part get less of the circle; the paper's "re-parameterization of
// the initial convex boundary curve" against overreaction).
enum class Spacing { ArcLength, Uniform, SqrtLength };

}  // namespace bfree
