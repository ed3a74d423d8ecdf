#pragma once
// Stage 0: conformal map with the outer boundary fixed to the unit circle by 3D arc length.
// Interior and inner-loop vertices solve L_II u_I = -L_IB u_B (3D cot Laplacian, or mean-value
// weights with LU).
#include "core/param/options.h"
#include "core/param/stage_result.h"

namespace bfree {

struct CircleParams {
    Weights weights = Weights::Cotan;
};

// mesh: a disk (holes allowed). Throws TopologyError without boundary, SolverError on failure.
StageResult circle_conformal(const Mesh& mesh, const CircleParams& params = {}, SolverCache* cache = nullptr);

}  // namespace bfree
