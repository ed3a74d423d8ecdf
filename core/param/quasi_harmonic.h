#pragma once
// Stages 2 and 3: quasi-harmonic maps whose tensors come from the previous map P.
// Stage 2 (boundary-free): L^M = sum_t K^M_t on P's triangles, b = sum_t K^M_t x''_t, one pinned
// vertex; it minimizes sum_t |A_t| tr((Du - C_t) M_t (Du - C_t)^T).
// Stage 3 (fixed boundary): every boundary vertex stays at P's position, L^M_II u_I = -L^M_IB u_B.
#include "core/param/free_conformal.h"
#include "core/param/options.h"

namespace bfree {

// Per-face tensor M_t of the chosen option from P (#V by 2). Throws SolverError naming
// `stage` and the face when a tensor is not finite (degenerate triangle in P).
std::vector<Eigen::Matrix2d> quasi_harmonic_tensors(const Mesh& mesh, const RowMatrix2d& P, Tensor option,
                                                    const std::string& stage);

// The stage-2 system from the stage-1 map UV1.
PoissonSystem free_quasi_harmonic_system(const DiskGeometry& disk, const RowMatrix2d& UV1, Tensor option);
inline PoissonSystem free_quasi_harmonic_system(const Mesh& mesh, const RowMatrix2d& UV1, Tensor option) {
    return free_quasi_harmonic_system(DiskGeometry(mesh), UV1, option);
}

StageResult free_quasi_harmonic(const DiskGeometry& disk, const RowMatrix2d& UV1, Tensor option = Tensor::Inverse,
                                SolverCache* cache = nullptr);
inline StageResult free_quasi_harmonic(const Mesh& mesh, const RowMatrix2d& UV1, Tensor option = Tensor::Inverse,
                                       SolverCache* cache = nullptr) {
    return free_quasi_harmonic(DiskGeometry(mesh), UV1, option, cache);
}

// The stage-3 operator L^M on stage 2's triangles (#V by #V).
SparseMatrix fixed_quasi_harmonic_operator(const DiskGeometry& disk, const RowMatrix2d& UV2, Tensor option);
inline SparseMatrix fixed_quasi_harmonic_operator(const Mesh& mesh, const RowMatrix2d& UV2, Tensor option) {
    return fixed_quasi_harmonic_operator(DiskGeometry(mesh), UV2, option);
}

StageResult fixed_quasi_harmonic(const DiskGeometry& disk, const RowMatrix2d& UV2, Tensor option = Tensor::Inverse,
                                 SolverCache* cache = nullptr);
inline StageResult fixed_quasi_harmonic(const Mesh& mesh, const RowMatrix2d& UV2, Tensor option = Tensor::Inverse,
                                        SolverCache* cache = nullptr) {
    return fixed_quasi_harmonic(DiskGeometry(mesh), UV2, option, cache);
}

}  // namespace bfree
