#pragma once
// Stage 0: conformal map with the outer boundary fixed to the unit circle by 3D arc length.
// Interior and inner-loop vertices solve L_II u_I = -L_IB u_B (3D cot Laplacian, or mean-value
// weights with LU).
#include "core/param/options.h"
#include "core/param/stage_result.h"

namespace bfree {

struct CircleParams {
    Weights weights = Weights::Cotan;
    Spacing spacing = Spacing::ArcLength;
};

// Longest outer loop for which stage 0 solves with the leading block of stage 1's factor
// (METHOD.md "Solving"); its dense trailing block costs about n_B^3 / 3 flops.
constexpr size_t kMaxSharedBoundary = 1500;

// mesh: a disk (holes allowed). Throws TopologyError without boundary, SolverError on failure.
StageResult circle_conformal(const Mesh& mesh, const CircleParams& params = {}, SolverCache* cache = nullptr);

}  // namespace bfree
