#pragma once
// A sparse Cholesky factorization split by a vertex separator (one level of nested dissection)
// so that both cores factor at once. Rows split into two halves D1, D2 that no entry couples,
// and a separator S. Each half's principal submatrix M_i = A[D_i + S] is SPD; factored with S
// last, its trailing block T_i satisfies T_i T_i^T = A_SS - A_SDi A_DiDi^{-1} A_DiS, so the
// Schur complement of A on S is T_1 T_1^T + T_2 T_2^T - A_SS (dense, #S by #S), and the two
// halves' factors and that one give A's factor. Measured in the pipeline on the cut camel
// Loop-subdivided (separators of 47 to 197 rows): 0.025 s against 0.040 s for one
// factorization at 78K faces, 0.12 s against 0.19 s at 312K, 0.53-0.58 s against 0.92-0.95 s
// at 1.25M.
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "core/ops/stiffness.h"

namespace bfree {

enum : signed char { kHalf0 = 0, kHalf1 = 1, kSeparator = 2, kUnassigned = -1 };

// A vertex separator of symmetric A's graph (METIS through CHOLMOD's cholmod_bisect): per row
// kHalf0, kHalf1 or kSeparator, no entry of A between the two halves. Empty when CHOLMOD fails.
std::vector<signed char> vertex_separator(const SparseMatrix& A);

// `part` (per row of A; kUnassigned where not known, e.g. rows a separator of another matrix
// of the same mesh did not have) completed so that it still separates: a row joins the half
// of its assigned neighbours, the separator when they lie in both halves, half 0 when none is
// assigned yet (a later neighbour on the other side then joins the separator).
std::vector<signed char> complete_separator(const SparseMatrix& A, std::vector<signed char> part);

// Whether no entry of A couples a row of half 0 with one of half 1.
bool separates(const SparseMatrix& A, const std::vector<signed char>& part);

// Whether splitting by `part` pays: halves of at least a fifth of the rows each and a separator
// of at most sqrt(#rows) rows, so that its dense Schur complement stays cheap.
bool worth_splitting(const std::vector<signed char>& part);

class SplitCholesky {
  public:
    // Symbolic analysis of both halves (both cores). `part` as from vertex_separator().
    SplitCholesky(const SparseMatrix& A, const std::vector<signed char>& part, bool merge_supernodes);
    ~SplitCholesky();
    SplitCholesky(const SplitCholesky&) = delete;
    SplitCholesky& operator=(const SplitCholesky&) = delete;

    // Numeric factorization of A (the analysed pattern): false when A is not positive definite.
    bool factorize(const SparseMatrix& A);
    // A^{-1} B for B #rows(A) by k, after factorize().
    Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const;
    // Frees the numeric factors; the analysis stays for the next factorize().
    void drop_numeric();
    int separator_size() const { return static_cast<int>(separator_.size()); }

  private:
    struct Half;
    class Partner;
    std::unique_ptr<Half> halves_[2];
    std::vector<int> separator_;                   // rows of S, in A's order ("S-local" index)
    std::vector<std::pair<int, int>> schur_entries_;  // A_SS: S-local (row, col) per entry
    std::vector<int> schur_values_;                // ... and its index into A's values
    Eigen::LLT<Eigen::MatrixXd> schur_;            // of the Schur complement on S
};

}  // namespace bfree
