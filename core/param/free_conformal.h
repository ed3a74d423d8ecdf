#pragma once
// Stage 1: boundary-free conformal map (Poisson). Fragments of stage 0's map give
// b = sum_t K3_t x'_t; L u = b is solved on all vertices with the 3D cot Laplacian, one vertex
// pinned at its stage-0 position (sum b = 0 keeps the pinned system consistent).
#include <chrono>
#include <vector>

#include "core/param/stage_result.h"

namespace bfree {

struct PoissonSystem {
    SparseMatrix L;  // #V by #V
    RowMatrix2d b;   // #V by 2
    double constant = 0.0;  // sum_t x_t^T K_t x_t, so E(u) = u^T L u - 2 b.u + constant >= 0
};

// The stage-1 system built from a stage-0 map UV0 (#V by 2).
PoissonSystem free_conformal_system(const DiskGeometry& disk, const RowMatrix2d& UV0);
inline PoissonSystem free_conformal_system(const Mesh& mesh, const RowMatrix2d& UV0) {
    return free_conformal_system(DiskGeometry(mesh), UV0);
}

StageResult free_conformal(const DiskGeometry& disk, const RowMatrix2d& UV0, SolverCache* cache = nullptr);
inline StageResult free_conformal(const Mesh& mesh, const RowMatrix2d& UV0, SolverCache* cache = nullptr) {
    return free_conformal(DiskGeometry(mesh), UV0, cache);
}

// Solves a Poisson system with disk.pinned_vertex() fixed at `anchor`'s position.
RowMatrix2d solve_pinned(const DiskGeometry& disk, const PoissonSystem& system, const RowMatrix2d& anchor,
                         SolverCache* cache, const std::string& stage, SolveInfo& info);

// The system of the stiffness blocks K (#F of them, 3 by 3) and the previous map's fragments
// (stages 1 and 2): b = sum_t K_t x'_t and its constant; L is given.
struct FaceTensors;
PoissonSystem poisson_system(SparseMatrix L, const Mesh& mesh, const std::vector<Eigen::Matrix3d>& K,
                             const FaceTensors& t);

// Stages 1 and 2 from their system: the pinned solve and its diagnostics, timed from `t0`.
StageResult solve_free_stage(const DiskGeometry& disk, const PoissonSystem& system, const RowMatrix2d& anchor,
                             SolverCache* cache, const std::string& stage, std::chrono::steady_clock::time_point t0);

}  // namespace bfree
