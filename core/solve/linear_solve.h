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
    bool reused_factor = false;  // an identical matrix was factored before (no numeric work)
    bool factored_ahead = false; // the factorization (and the analysis, where none was made
                                 // before) ran on another thread meanwhile
                                 // (SolverCache::prefactor); their seconds overlap earlier work
    double waited_seconds = 0.0; // how long this solve waited for that factorization to finish
    std::string method;          // "cholmod-supernodal", "umfpack" or "none" (no unknowns)
};

struct SolverOptions {
    // Larger supernodes than CHOLMOD's defaults: at 1.25M faces a factorization takes 0.95 s
    // instead of 1.35 s, and its factor 486 MB instead of 375 MB.
    bool merge_supernodes = true;
    // From this many rows on, a matrix is factored in two halves on both cores (SplitCholesky),
    // which pays even with its analysis (a METIS bisection, two smaller analyses) on the
    // critical path. Measured on the cut camel Loop-subdivided (solve wall of the four stages):
    // 0.16 s either way at 78K faces (40K rows; splitting every stage: 0.20 s), 0.84 -> 0.79 s
    // at 312K, 4.9 -> 3.7 s at 1.25M.
    int split_min_rows = 100000;
};

// Keeps symbolic factorizations (CHOLMOD's), one per distinct sparsity pattern, and numeric
// ones on them (prefactor() adds a second entry of a pattern, factored on a copy of its
// analysis).
class SolverCache {
  public:
    explicit SolverCache(SolverOptions options = {});
    ~SolverCache();
    SolverCache(const SolverCache&) = delete;
    SolverCache& operator=(const SolverCache&) = delete;

    // Solves SPD A X = B (#rows(A) by 2): no numeric work when the same matrix was factored
    // before, a numeric factorization on the kept analysis when only the pattern matches, else
    // analysis and factorization. Throws SolverError naming `stage` when A is not positive definite.
    // A large matrix (splits()) is factored in two halves on both cores (SplitCholesky) when it
    // has a good separator; `row_vertex` (the mesh vertex of each row, optional) lets the
    // systems of one mesh share one separator.
    RowMatrix2d factor_and_solve(const SparseMatrix& A, const RowMatrix2d& B, const std::string& stage,
                                 SolveInfo& info, const std::vector<int>& row_vertex = {});

    // Whether a matrix with this many rows is factored on both cores at once. prefactor() does
    // nothing for one: the solve's own factorization keeps both cores busy, and two large
    // factorizations side by side share the memory bandwidth (measured at 1.25M faces: 1.7 s
    // each, against 0.95 s alone).
    bool splits(int rows) const;

    // Solves A_LL X = B for the leading block L = {i : leading[i]} of SPD A (B: #L by 2) by
    // factoring all of A with L ordered first: the factor's leading block is A_LL's factor, so
    // one forward and one back substitution restricted to it give A_LL^{-1} B. The factor of A
    // is kept, and a later factor_and_solve(A) reuses it without numeric work.
    RowMatrix2d leading_block_solve(const SparseMatrix& A, const std::vector<char>& leading, const RowMatrix2d& B,
                                    const std::string& stage, SolveInfo& info);

    // The symbolic analysis of A's pattern, kept (nothing when one exists); its seconds.
    double analyze(const SparseMatrix& A);

    // Starts the factorization of SPD A on another thread and returns at once; a later
    // factor_and_solve(A) waits for it. When A's pattern was analysed already (analyze()), the
    // thread factors on a copy of that analysis, so two systems of one pattern are factored side
    // by side on one analysis; else it analyses too. Stage 0 uses this for stage 1's matrix.
    // Nothing for a matrix that splits() (two large factorizations side by side share the
    // memory bandwidth).
    void prefactor(const SparseMatrix& A);

    // Frees every numeric factor but one that prefactor() is computing; the analyses stay. Only
    // one factor is kept anyway (the last one used), so this is for a stage that knows its own
    // factor is done with while the next stage's is being computed.
    void release_factors();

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

// The same solution as solve_with_fixed(A, fixed, X_fixed, {}, true, &cache, ...), through a
// matrix with the pattern of the larger system that fixes only `pinned` (a subset of `fixed`):
// the rows and columns of the other fixed vertices keep their diagonal and hold explicit zeros
// elsewhere. So the systems of one mesh that fix different vertex sets share one symbolic
// analysis (a split one: a METIS bisection and two analyses, 0.07 s at 312K faces).
// `factor_pinned_ahead`: once that analysis exists, the larger system itself (A with only
// `pinned` fixed: stage 1's matrix when A is the cot Laplacian) is factored on another core
// meanwhile (SolverCache::prefactor), for the next solve.
RowMatrix2d solve_with_fixed_padded(const SparseMatrix& A, const std::vector<int>& fixed,
                                    const RowMatrix2d& X_fixed, const std::vector<int>& pinned,
                                    SolverCache& cache, const std::string& stage, SolveInfo& info,
                                    bool factor_pinned_ahead = false);

// The same system A_FF x_F = -A_FB x_B (symmetric A, zero rhs), solved through the factor of the
// larger system that fixes only `pinned` (a subset of `fixed`), which stays in `cache` for the
// next stage (METHOD.md "Solving": stage 0's matrix is the interior block of stage 1's).
RowMatrix2d solve_with_fixed_shared(const SparseMatrix& A, const std::vector<int>& fixed,
                                    const RowMatrix2d& X_fixed, const std::vector<int>& pinned,
                                    SolverCache& cache, const std::string& stage, SolveInfo& info);

}  // namespace bfree
