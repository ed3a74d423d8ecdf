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
// (METHOD.md "Solving"). Ordering the loop last costs fill; beyond this, two factorizations on
// two cores at once are faster. Measured (all four stages): outer loops of 72 and 152 vertices
// (lion 59K, head 47K faces) run 25% faster shared; 626 and 1,252 (camel 19.5K, 78K) 25-35%
// slower.
constexpr size_t kMaxSharedBoundary = 300;

// mesh: a disk (holes allowed). Throws TopologyError without boundary, SolverError on failure.
StageResult circle_conformal(const DiskGeometry& disk, const CircleParams& params = {}, SolverCache* cache = nullptr);
inline StageResult circle_conformal(const Mesh& mesh, const CircleParams& params = {}, SolverCache* cache = nullptr) {
    return circle_conformal(DiskGeometry(mesh), params, cache);
}

}  // namespace bfree
