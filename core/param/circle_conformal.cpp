#include "core/param/circle_conformal.h"

#include <chrono>

#include "core/timing.h"

namespace bfree {

StageResult circle_conformal(const DiskGeometry& disk, const CircleParams& params, SolverCache* cache) {
    const auto t0 = std::chrono::steady_clock::now();
    const Mesh& mesh = disk.mesh();
    const std::vector<int>& outer = disk.outer_loop();
    const RowMatrix2d circle = circle_boundary(mesh.V, outer, params.spacing);
    const bool cotan = params.weights == Weights::Cotan;
    const SparseMatrix mean_value = cotan ? SparseMatrix() : mean_value_laplacian(mesh);
    const SparseMatrix& L = cotan ? disk.cot_laplacian() : mean_value;
    StageResult r;
    r.solve.assemble_seconds = seconds_since(t0);
    // With cotan weights the factor of stage 1's system (pinned at outer[0]) serves here too,
    // when the outer loop is short (kMaxSharedBoundary) and the mesh not so large that each
    // system is factored on both cores (SolverCache::splits).
    // When it is (each system factored on both cores), this stage's system is padded to stage
    // 1's pattern so that all four stages share one split analysis.
    const bool split = cotan && cache && cache->splits(mesh.num_vertices() - 1);
    const bool share = cotan && cache && outer.size() <= kMaxSharedBoundary && !split;
    // Otherwise stage 1's matrix is factored on the other core while this stage solves.
    if (cotan && cache && !share) prefactor_with_fixed(L, {disk.pinned_vertex()}, *cache);
    if (share)
        r.UV = solve_with_fixed_shared(L, outer, circle, {disk.pinned_vertex()}, *cache, "circle", r.solve);
    else if (split)
        r.UV = solve_with_fixed_padded(L, outer, circle, {disk.pinned_vertex()}, *cache, "circle", r.solve);
    else
        r.UV = solve_with_fixed(L, outer, circle, RowMatrix2d(), cotan, cache, "circle", r.solve);
    // Stage 3 reuses this stage's analysis, never its factor: free the factor before stage 1
    // builds its system beside the one computed meanwhile (measured peak at 1.25M faces: 1.88 GB).
    if (cotan && cache && !share) cache->release_factors();
    r.diagnostics = diagnose(disk, r.UV, &r.metrics);
    r.seconds = seconds_since(t0);
    return r;
}

}  // namespace bfree
