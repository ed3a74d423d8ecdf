#pragma once
// Refinement (beyond the paper, METHOD.md): more local/global steps of the kind stage 1 takes
// once — fragments of the current map, then the 3D cot Laplacian solve with one pinned vertex —
// i.e. ARAP (Liu, Zhang, Xu, Gotsman, Gortler, "A Local/Global Approach to Mesh
// Parameterization", SGP 2008) started from a paper stage. The matrix never changes, so every
// step reuses stage 1's factorization.
#include "core/param/stage_result.h"

namespace bfree {

struct RefineParams {
    int iterations = 0;       // at most this many steps
    double tolerance = 1e-3;  // stop when a step lowers the ARAP energy by less than this fraction
};

// ARAP energy sum_t |A_t| |J_t - R_t|_F^2 (J: flat 3D triangle -> UV, R its closest rotation),
// evaluated as the quadratic u^T L u - 2 b.u + c of the system built from UV's own fragments.
double arap_energy(const Mesh& mesh, const RowMatrix2d& UV);

// UV: #V by 2, the starting map (stage 1 or 2). The stage-1 system's pinned vertex keeps its place.
StageResult refine_arap(const DiskGeometry& disk, const RowMatrix2d& UV, const RefineParams& params,
                        SolverCache* cache = nullptr);
inline StageResult refine_arap(const Mesh& mesh, const RowMatrix2d& UV, const RefineParams& params,
                               SolverCache* cache = nullptr) {
    return refine_arap(DiskGeometry(mesh), UV, params, cache);
}

}  // namespace bfree
