#include "core/param/circle_conformal.h"

#include <chrono>

#include "core/param/boundary.h"
#include "core/param/free_conformal.h"

namespace bfree {

StageResult circle_conformal(const Mesh& mesh, const CircleParams& params, SolverCache* cache) {
    const auto t0 = std::chrono::steady_clock::now();
    const Boundary boundary = find_boundary(mesh);
    const std::vector<int>& outer = boundary.loops[boundary.outer];
    const RowMatrix2d circle = circle_boundary(mesh.V, outer, params.spacing);
    const bool cotan = params.weights == Weights::Cotan;
    const SparseMatrix L = cotan ? cotan_laplacian(mesh) : mean_value_laplacian(mesh);
    StageResult r;
    r.solve.assemble_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // With cotan weights the factor of stage 1's system (pinned at outer[0]) serves here too,
    // when the outer loop is short (kMaxSharedBoundary).
    const bool share = cotan && cache && outer.size() <= kMaxSharedBoundary;
    // Otherwise stage 1's matrix is factored on the other core while this stage solves.
    if (cotan && cache && !share) prefactor_with_fixed(L, {pinned_vertex(mesh)}, *cache);
    r.UV = share ? solve_with_fixed_shared(L, outer, circle, {pinned_vertex(mesh)}, *cache, "circle", r.solve)
                 : solve_with_fixed(L, outer, circle, RowMatrix2d(), cotan, cache, "circle", r.solve);
    r.diagnostics = diagnose(mesh, r.UV, &r.metrics);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

}  // namespace bfree
