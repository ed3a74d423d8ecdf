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
    const bool split = cotan && cache && cache->splits(mesh.num_vertices() - 1);
    const bool share = cotan && cache && outer.size() <= kMaxSharedBoundary && !split;
    // Otherwise this stage's system is padded to stage 1's pattern, so that all four stages
    // share one analysis, and stage 1's matrix is factored on that analysis on the other core
    // while this stage factors its own (not when each system is factored on both cores).
    // Measured against stage 1 analysing and factoring its own on the other core, in the same
    // hour (cut camel): the work of the four stages' solves 3.1-3.9 -> 2.7-2.9 floors at 19.5K
    // faces and 3.2-4.2 -> 2.7-2.9 at 78K, their wall 1.9-2.4 -> 1.95-2.16 and 2.12-2.30 ->
    // 2.20-2.46 floors (two numeric factorizations side by side slow each other more than two
    // analyses); cut edits (78K camel, 59K lion, 47K head) 269/211/164 -> 246/182/146 ms.
    if (share)
        r.UV = solve_with_fixed_shared(L, outer, circle, {disk.pinned_vertex()}, *cache, "circle", r.solve);
    else if (cotan && cache)
        r.UV = solve_with_fixed_padded(L, outer, circle, {disk.pinned_vertex()}, *cache, "circle", r.solve, true);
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
