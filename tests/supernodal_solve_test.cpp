#include <gtest/gtest.h>

#include "core/solve/cholmod_settings.h"
#include "core/solve/supernodal_solve.h"
#include "tests/test_util.h"

using namespace bfree;

// The own supernodal substitutions against CHOLMOD's cholmod_solve, on the pinned cot
// Laplacian of the cut camel (merged supernodes: blocks of every width and remainder), for the
// two-column fast path and the one-column-at-a-time path (1 and 3 columns), and each half of
// the solve on its own: L^{-1} B checked by multiplying back with L.
TEST(SupernodalSolve, MatchesCholmodForOneTwoAndThreeColumns) {
    const SparseMatrix A = test::pinned_laplacian(test::camel_disk());
    Cholmod chol;
    merge_supernodes(chol.cholmod());
    chol.compute(A);
    ASSERT_EQ(chol.info(), Eigen::Success);
    const cholmod_factor& L = *chol.factor();
    ASSERT_TRUE(L.is_super);
    for (int k : {1, 2, 3}) {
        const Eigen::MatrixXd B = Eigen::MatrixXd::Random(A.rows(), k);
        const Eigen::MatrixXd expected = chol.solve(B);
        const Eigen::MatrixXd X = supernodal_solve(L, B);
        EXPECT_LT((X - expected).norm() / expected.norm(), 1e-12) << k << " columns";
        EXPECT_LT((A * X - B).norm() / B.norm(), 1e-10) << k << " columns";
    }
    // L itself, in the factor's order, from CHOLMOD's sparse copy of it.
    cholmod_factor* copy = cholmod_copy_factor(chol.factor(), &chol.cholmod());
    cholmod_sparse* Ls = cholmod_factor_to_sparse(copy, &chol.cholmod());
    const SparseMatrix Lm = Eigen::viewAsEigen<double, Eigen::ColMajor, int>(*Ls);
    const RowMajorMatrix B = RowMajorMatrix::Random(A.rows(), 2);
    RowMajorMatrix Y = B;
    supernodal_forward(L, Y);
    EXPECT_LT((Lm * Y - B).norm() / B.norm(), 1e-12);
    RowMajorMatrix Z = B;
    supernodal_backward(L, Z);
    EXPECT_LT((Lm.transpose() * Z - B).norm() / B.norm(), 1e-12);
    cholmod_free_sparse(&Ls, &chol.cholmod());
    cholmod_free_factor(&copy, &chol.cholmod());
}
