#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include "core/param/boundary.h"
#include "core/param/circle_conformal.h"
#include "core/param/disk_geometry.h"
#include "core/param/free_conformal.h"
#include "core/param/quasi_harmonic.h"
#include "core/solve/linear_solve.h"
#include "core/solve/split_cholesky.h"
#include "tests/test_util.h"

using namespace bfree;

namespace {

Eigen::MatrixXd plain_solve(const SparseMatrix& A, const Eigen::MatrixXd& B) {
    const Eigen::SimplicialLDLT<SparseMatrix> ldlt(A);
    return ldlt.solve(B);
}

double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

std::vector<int> rows_of(const std::vector<signed char>& part, signed char which) {
    std::vector<int> rows;
    for (size_t i = 0; i < part.size(); ++i)
        if (part[i] == which) rows.push_back(static_cast<int>(i));
    return rows;
}

}  // namespace

TEST(SplitCholesky, SolvesAndRefactorsLikeOneFactorization) {
    SparseMatrix A = test::pinned_laplacian(test::camel_disk());
    const std::vector<signed char> part = vertex_separator(A);
    ASSERT_EQ(part.size(), size_t(A.rows()));
    EXPECT_TRUE(separates(A, part));
    ASSERT_TRUE(worth_splitting(part));
    SplitCholesky split(A, part, true);
    EXPECT_EQ(split.separator_size(), int(rows_of(part, kSeparator).size()));
    const Eigen::MatrixXd B = Eigen::MatrixXd::Random(A.rows(), 2);
    ASSERT_TRUE(split.factorize(A));
    EXPECT_LT(relative_difference(split.solve(B), plain_solve(A, B)), 1e-10);
    // Another matrix with the pattern (stage 2's to stage 1's), after the factor was dropped.
    split.drop_numeric();
    for (int k = 0; k < A.outerSize(); ++k)
        for (SparseMatrix::InnerIterator it(A, k); it; ++it)
            if (it.row() == it.col()) it.valueRef() *= 1.0 + 0.5 * ((k * 7919) % 13) / 13.0;
    ASSERT_TRUE(split.factorize(A));
    EXPECT_LT(relative_difference(split.solve(B), plain_solve(A, B)), 1e-10);
}

// A negative pivot in either half or in the separator's Schur complement is found.
TEST(SplitCholesky, ReportsAMatrixThatIsNotPositiveDefinite) {
    const SparseMatrix A = test::pinned_laplacian(test::camel_disk());
    const std::vector<signed char> part = vertex_separator(A);
    for (signed char where : {kHalf0, kHalf1, kSeparator}) {
        SparseMatrix bad = A;
        const int row = rows_of(part, where)[0];
        bad.coeffRef(row, row) = -bad.coeff(row, row);
        SplitCholesky split(bad, part, true);
        EXPECT_FALSE(split.factorize(bad)) << "part " << int(where);
    }
}

// Stage 0's separator (interior rows) completed on stage 1's matrix (the boundary rows too)
// still separates, and a coupling between the halves is caught.
TEST(SplitCholesky, ACompletedSeparatorStillSeparates) {
    const Mesh& m = test::camel_disk();
    const SparseMatrix L = cotan_laplacian(m);
    const Boundary b = find_boundary(m);
    std::vector<char> on_boundary(m.num_vertices(), 0);
    for (int v : b.all_vertices()) on_boundary[v] = 1;
    std::vector<int> interior;
    for (int v = 0; v < m.num_vertices(); ++v)
        if (!on_boundary[v]) interior.push_back(v);
    SparseMatrix LII(interior.size(), interior.size());
    std::vector<int> local(m.num_vertices(), -1);
    for (size_t k = 0; k < interior.size(); ++k) local[interior[k]] = static_cast<int>(k);
    std::vector<Eigen::Triplet<double>> t;
    for (int c : interior)
        for (SparseMatrix::InnerIterator it(L, c); it; ++it)
            if (local[it.row()] >= 0) t.emplace_back(local[it.row()], local[c], it.value());
    LII.setFromTriplets(t.begin(), t.end());
    const std::vector<signed char> inner = vertex_separator(LII);
    std::vector<signed char> part(m.num_vertices(), kUnassigned);
    for (size_t k = 0; k < interior.size(); ++k) part[interior[k]] = inner[k];
    const std::vector<signed char> full = complete_separator(L, part);
    EXPECT_EQ(std::count(full.begin(), full.end(), kUnassigned), 0);
    EXPECT_TRUE(separates(L, full));
    EXPECT_TRUE(worth_splitting(full));
    // Rows moved into the other half next to the separator couple the halves.
    std::vector<signed char> wrong = full;
    const int s = rows_of(full, kSeparator)[0];
    for (SparseMatrix::InnerIterator it(L, s); it; ++it) wrong[it.row()] = kHalf0;
    wrong[s] = kHalf1;
    EXPECT_FALSE(separates(L, wrong));
    EXPECT_FALSE(worth_splitting(std::vector<signed char>(100, kHalf0)));
}

// With the threshold lowered, the cache factors every stage's system on both cores, stages 1-3
// reuse stage 0's split analysis (stages 0 and 3 padded to stage 1's pattern), and each stage
// matches its solve on one core.
TEST(SplitCholesky, CacheSplitsEveryStageWithTheSameResults) {
    const DiskGeometry disk(test::camel_disk());
    SolverOptions options;
    options.split_min_rows = 1000;
    SolverCache cache(options);
    const StageResult s0 = circle_conformal(disk, {}, &cache);
    const StageResult s1 = free_conformal(disk, s0.UV, &cache);
    const StageResult s2 = free_quasi_harmonic(disk, s1.UV, Tensor::Inverse, &cache);
    const StageResult s3 = fixed_quasi_harmonic(disk, s2.UV, Tensor::Inverse, &cache);
    for (const StageResult* s : {&s0, &s1, &s2, &s3}) {
        EXPECT_NE(s->solve.method.find("split on 2 cores"), std::string::npos) << s->solve.method;
        EXPECT_FALSE(s->solve.factored_ahead);
        EXPECT_LT(s->solve.residual, 1e-10);
    }
    EXPECT_FALSE(s0.solve.reused_analysis);
    for (const StageResult* s : {&s1, &s2, &s3}) EXPECT_TRUE(s->solve.reused_analysis);
    EXPECT_EQ(s0.solve.unknowns, disk.mesh().num_vertices() - int(disk.outer_loop().size()));
    EXPECT_EQ(s3.solve.unknowns, s0.solve.unknowns);
    EXPECT_EQ(cache.analyses(), 1);
    EXPECT_EQ(cache.factorizations(), 4);
    const StageResult p0 = circle_conformal(disk, {}, nullptr);
    const StageResult p1 = free_conformal(disk, s0.UV, nullptr);
    const StageResult p2 = free_quasi_harmonic(disk, s1.UV, Tensor::Inverse, nullptr);
    const StageResult p3 = fixed_quasi_harmonic(disk, s2.UV, Tensor::Inverse, nullptr);
    EXPECT_LT(relative_difference(s0.UV, p0.UV), 1e-10);
    EXPECT_LT(relative_difference(s1.UV, p1.UV), 1e-10);
    EXPECT_LT(relative_difference(s2.UV, p2.UV), 1e-10);
    EXPECT_LT(relative_difference(s3.UV, p3.UV), 1e-10);
}
