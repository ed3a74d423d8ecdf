#include "core/param/quasi_harmonic.h"

#include "core/parallel.h"

#include <algorithm>
#include <chrono>

#include "core/error.h"
#include "core/ops/tensors.h"
#include "core/timing.h"

namespace bfree {
namespace {

// First face whose block is not finite, or -1; the loop runs on all cores (exceptions cannot
// leave an OpenMP loop, so the check is a reduction).
template <typename Block>
int first_non_finite(const std::vector<Block>& blocks) {
    int first = static_cast<int>(blocks.size());
#pragma omp parallel for reduction(min : first) schedule(static) if (first >= kParallelMinFaces)
    for (int f = 0; f < int(blocks.size()); ++f)
        if (!blocks[f].allFinite()) first = std::min(first, f);
    return first == int(blocks.size()) ? -1 : first;
}

std::vector<Eigen::Matrix2d> tensors_of(const Mesh& mesh, const FaceTensors& t, Tensor option,
                                        const std::string& stage) {
    std::vector<Eigen::Matrix2d> M(mesh.num_faces());
#pragma omp parallel for schedule(static) if (mesh.num_faces() >= kParallelMinFaces)
    for (int f = 0; f < mesh.num_faces(); ++f)
        M[f] = option == Tensor::Inverse ? tensor_inverse(t, f) : tensor_literal(t, f);
    if (const int f = first_non_finite(M); f >= 0)
        throw SolverError(stage + ": tensor of face " + std::to_string(f) +
                          " is not finite (its triangle in the previous map is degenerate)");
    return M;
}

std::vector<Eigen::Matrix3d> stiffness_blocks(const Mesh& mesh, const FaceTensors& t,
                                              const std::vector<Eigen::Matrix2d>& M, const std::string& stage) {
    std::vector<Eigen::Matrix3d> K(mesh.num_faces());
#pragma omp parallel for schedule(static) if (mesh.num_faces() >= kParallelMinFaces)
    for (int f = 0; f < mesh.num_faces(); ++f) K[f] = tensor_stiffness(t.planar[f], M[f]);
    if (const int f = first_non_finite(K); f >= 0)
        throw SolverError(stage + ": stiffness of face " + std::to_string(f) +
                          " is not finite (zero-area triangle in the previous map)");
    return K;
}

}  // namespace

std::vector<Eigen::Matrix2d> quasi_harmonic_tensors(const Mesh& mesh, const RowMatrix2d& P, Tensor option,
                                                    const std::string& stage) {
    return tensors_of(mesh, face_tensors(mesh, P), option, stage);
}

PoissonSystem free_quasi_harmonic_system(const DiskGeometry& disk, const RowMatrix2d& UV1, Tensor option) {
    const Mesh& mesh = disk.mesh();
    const FaceTensors t = face_tensors(mesh, UV1);
    const auto K = stiffness_blocks(mesh, t, tensors_of(mesh, t, option, "free-qh"), "free-qh");
    return poisson_system(disk.pattern().assemble(K), mesh, K, t);
}

StageResult free_quasi_harmonic(const DiskGeometry& disk, const RowMatrix2d& UV1, Tensor option, SolverCache* cache) {
    const auto t0 = std::chrono::steady_clock::now();
    return solve_free_stage(disk, free_quasi_harmonic_system(disk, UV1, option), UV1, cache, "free-qh", t0);
}

SparseMatrix fixed_quasi_harmonic_operator(const DiskGeometry& disk, const RowMatrix2d& UV2, Tensor option) {
    const Mesh& mesh = disk.mesh();
    const FaceTensors t = face_tensors(mesh, UV2);
    return disk.pattern().assemble(stiffness_blocks(mesh, t, tensors_of(mesh, t, option, "fixed-qh"), "fixed-qh"));
}

StageResult fixed_quasi_harmonic(const DiskGeometry& disk, const RowMatrix2d& UV2, Tensor option, SolverCache* cache) {
    const auto t0 = std::chrono::steady_clock::now();
    const SparseMatrix L = fixed_quasi_harmonic_operator(disk, UV2, option);
    const std::vector<int> fixed = disk.boundary().all_vertices();
    RowMatrix2d fixed_uv(fixed.size(), 2);
    for (size_t k = 0; k < fixed.size(); ++k) fixed_uv.row(k) = UV2.row(fixed[k]);
    StageResult r;
    r.solve.assemble_seconds = seconds_since(t0);
    // Padded to stage 1's pattern, it shares stage 1's analysis (solve_with_fixed_padded).
    if (cache)
        r.UV = solve_with_fixed_padded(L, fixed, fixed_uv, {disk.pinned_vertex()}, *cache, "fixed-qh", r.solve);
    else
        r.UV = solve_with_fixed(L, fixed, fixed_uv, RowMatrix2d(), true, cache, "fixed-qh", r.solve);
    r.diagnostics = diagnose(disk, r.UV, &r.metrics);
    r.seconds = seconds_since(t0);
    return r;
}

}  // namespace bfree
