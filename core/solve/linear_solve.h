#pragma once
// Sparse solves with fixed (Dirichlet) rows: factor once, solve both UV columns together.
// SPD systems go to CHOLMOD supernodal (Eigen's CholmodSupport); symbolic analyses are kept in
// a SolverCache keyed by sparsity pattern, so stages sharing a pattern share the analysis.
// Non-symmetric systems (mean-value weights) go to UMFPACK.
#include <memory>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/ops/stiffness.h"

namespace bfree {

struct SolveInfo {
    int unknowns = 0;
    double residual = 0.0;       // relative: |A x - r| / |r| (absolute when r = 0)
    double assemble_seconds = 0.0;
    double analyze_seconds = 0.0;
    double factor_seconds = 0.0;
    double solve_seconds = 0.0;
    bool reused_analysis = false;
    std::string method;          // "cholmod-supernodal", "umfpack" or "none" (no unknowns)
};

// Keeps CHOLMOD symbolic factorizations, one per distinct sparsity pattern.
class SolverCache {
  public:
    SolverCache();
    ~SolverCache();
    SolverCache(const SolverCache&) = delete;
    SolverCache& operator=(const SolverCache&) = delete;

    // Numeric factorization of SPD A, reusing the analysis of an earlier matrix with the same
    // pattern. Throws SolverError naming `stage` when A is not positive definite.
    // Solves A X = B for #rows(A) by 2 B.
    RowMatrix2d factor_and_solve(const SparseMatrix& A, const RowMatrix2d& B, const std::string& stage,
                                 SolveInfo& info);

    int analyses() const;        // how many symbolic analyses were made
    int factorizations() const;  // how many numeric factorizations were made

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Solves A x = rhs on the free rows, with x fixed on `fixed` rows:
// A_FF x_F = rhs_F - A_FB x_B. A is #V by #V, X_fixed #fixed by 2, rhs #V by 2 or empty (zero).
// Returns #V by 2. `symmetric` chooses CHOLMOD (through `cache`, may be null) or UMFPACK.
// Throws SolverError naming `stage` on factorization failure, non-finite output or a relative
// residual above 1e-8.
RowMatrix2d solve_with_fixed(const SparseMatrix& A, const std::vector<int>& fixed,
                             const RowMatrix2d& X_fixed, const RowMatrix2d& rhs, bool symmetric,
                             SolverCache* cache, const std::string& stage, SolveInfo& info);

}  // namespace bfree
