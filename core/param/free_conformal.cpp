#include "core/param/free_conformal.h"

#include <chrono>

#include "core/ops/tensors.h"
#include "core/timing.h"

namespace bfree {

PoissonSystem free_conformal_system(const DiskGeometry& disk, const RowMatrix2d& UV0) {
    const Mesh& mesh = disk.mesh();
    const FaceTensors t = face_tensors(mesh, UV0);
    const std::vector<Eigen::Matrix3d> K = cot_stiffness_blocks(mesh);
    return poisson_system(disk.cot_laplacian(), mesh, K, t);
}

PoissonSystem poisson_system(SparseMatrix L, const Mesh& mesh, const std::vector<Eigen::Matrix3d>& K,
                             const FaceTensors& t) {
    PoissonSystem s;
    s.L = std::move(L);
    s.b = apply_blocks(mesh.F, mesh.num_vertices(), K, t.fragment);
    for (int f = 0; f < mesh.num_faces(); ++f) s.constant += (t.fragment[f].transpose() * K[f] * t.fragment[f]).trace();
    return s;
}

StageResult solve_free_stage(const DiskGeometry& disk, const PoissonSystem& system, const RowMatrix2d& anchor,
                             SolverCache* cache, const std::string& stage, std::chrono::steady_clock::time_point t0) {
    StageResult r;
    r.solve.assemble_seconds = seconds_since(t0);
    r.UV = solve_pinned(disk, system, anchor, cache, stage, r.solve);
    r.diagnostics = diagnose(disk, r.UV, &r.metrics);
    r.seconds = seconds_since(t0);
    return r;
}

RowMatrix2d solve_pinned(const DiskGeometry& disk, const PoissonSystem& system, const RowMatrix2d& anchor,
                         SolverCache* cache, const std::string& stage, SolveInfo& info) {
    const int pin = disk.pinned_vertex();
    return solve_with_fixed(system.L, {pin}, anchor.row(pin), system.b, true, cache, stage, info);
}

StageResult free_conformal(const DiskGeometry& disk, const RowMatrix2d& UV0, SolverCache* cache) {
    const auto t0 = std::chrono::steady_clock::now();
    return solve_free_stage(disk, free_conformal_system(disk, UV0), UV0, cache, "free-conformal", t0);
}

}  // namespace bfree
