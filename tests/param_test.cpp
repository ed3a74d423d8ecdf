#include <gtest/gtest.h>

#include <random>

#include <Eigen/LU>

#include "core/mesh/validate.h"
#include "core/cut/auto_cut.h"
#include "core/cut/cut_mesh.h"
#include "core/mesh/mesh_io.h"
#include "core/param/boundary.h"
#include "core/error.h"
#include "core/mesh/shapes.h"
#include "core/metrics/distortion.h"
#include "core/ops/tensors.h"
#include "core/param/circle_conformal.h"
#include "core/param/free_conformal.h"
#include "core/param/quasi_harmonic.h"
#include "core/pipeline/pipeline.h"
#include "tests/test_util.h"

using namespace bfree;

namespace {

// Best rotation+translation fit of B to A (Procrustes), returns max residual.
double rigid_residual(const RowMatrix2d& A, const RowMatrix2d& B) {
    const Eigen::RowVector2d ca = A.colwise().mean(), cb = B.colwise().mean();
    const Eigen::MatrixXd a = A.rowwise() - ca, b = B.rowwise() - cb;
    const Eigen::Matrix2d R = polar_orthogonal(b.transpose() * a);
    return ((b * R).rowwise() + ca - A).rowwise().norm().maxCoeff();
}

// A non-convex planar mesh (L-shape) with jittered interior vertices.
Mesh planar_l_shape() {
    Mesh g = grid(8, 8, 2.0, 2.0);
    std::vector<int> keep;
    for (int f = 0; f < g.num_faces(); ++f) {
        const Eigen::RowVector3d c = (g.V.row(g.F(f, 0)) + g.V.row(g.F(f, 1)) + g.V.row(g.F(f, 2))) / 3.0;
        if (!(c.x() > 1.0 && c.y() > 1.0)) keep.push_back(f);
    }
    Mesh m;
    m.F.resize(keep.size(), 3);
    for (size_t k = 0; k < keep.size(); ++k) m.F.row(k) = g.F.row(keep[k]);
    m.V = g.V;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> jitter(-0.06, 0.06);
    for (int i = 0; i < m.num_vertices(); ++i) {
        const double x = m.V(i, 0), y = m.V(i, 1);
        const bool border = x == 0 || y == 0 || x == 2 || y == 2 || (x >= 1 && y >= 1);
        if (!border) m.V.row(i) += Eigen::RowVector3d(jitter(rng), jitter(rng), 0.0);
    }
    return cut_along_edges(m, EdgeList(0, 2)).mesh;  // drop the vertices of removed faces
}

RowMatrix2d rigid_copy(const Mesh& m) {
    const double c = std::cos(1.1), s = std::sin(1.1);
    Eigen::Matrix2d R;
    R << c, -s, s, c;
    return (m.V.leftCols<2>() * R.transpose()).rowwise() + Eigen::RowVector2d(3.0, -2.0);
}

Mesh cut_cylinder(int rings, int sectors) {
    const Mesh c = open_cylinder(rings, sectors, 2.0);
    EdgeList seam(rings, 2);
    for (int r = 0; r < rings; ++r) seam.row(r) << r * sectors, (r + 1) * sectors;
    return cut_along_edges(c, seam).mesh;
}

}  // namespace

TEST(Stage0, PlanarDiskOnTheUnitCircleComesBackUnchanged) {
    const Mesh m = disk(6, 24);
    for (Weights w : {Weights::Cotan, Weights::MeanValue}) {
        const StageResult r = circle_conformal(m, {w});
        EXPECT_LT(rigid_residual(m.V.leftCols<2>(), r.UV), 1e-10);
        // The circle map fixes rotation only up to where the loop starts: centre stays at 0.
        EXPECT_LT(r.UV.row(0).norm(), 1e-10);
        EXPECT_EQ(r.solve.method, w == Weights::Cotan ? "cholmod-supernodal" : "umfpack");
    }
}

TEST(Stages123, PlanarMeshIsAFixedPointUpToItsRigidMotion) {
    const Mesh m = planar_l_shape();
    const RowMatrix2d prior = rigid_copy(m);
    const double size = bounding_diagonal(m);
    EXPECT_LT((free_conformal(m, prior).UV - prior).rowwise().norm().maxCoeff(), 1e-8 * size);
    for (Tensor t : {Tensor::Inverse, Tensor::Literal}) {
        EXPECT_LT((free_quasi_harmonic(m, prior, t).UV - prior).rowwise().norm().maxCoeff(), 1e-8 * size);
        EXPECT_LT((fixed_quasi_harmonic(m, prior, t).UV - prior).rowwise().norm().maxCoeff(), 1e-8 * size);
    }
}

TEST(Stages123, PlanarMeshThroughThePipelineIsNearlyIsometric) {
    // From the circle map the boundary-free stages move towards the true shape.
    const Mesh m = planar_l_shape();
    Pipeline p(m);
    ASSERT_TRUE(p.run_all());
    EXPECT_GT(p.record(Stage::Circle).result.metrics.area_log_abs_mean, 0.1);
    EXPECT_LT(p.record(Stage::FreeQH).result.metrics.area_log_abs_mean, 0.25 * p.record(Stage::Circle).result.metrics.area_log_abs_mean);
    EXPECT_LT(p.record(Stage::FreeConformal).result.metrics.qc_mean, p.record(Stage::Circle).result.metrics.qc_mean);
}

TEST(Pipeline, HemisphereAndCutCylinderAreFlipFreeAndStage1ShrinksAreaDistortion) {
    for (const Mesh& m : {hemisphere(12, 32), cut_cylinder(10, 24)}) {
        Pipeline p(m);
        ASSERT_TRUE(p.run_all());
        for (int k = 0; k < kNumPaperStages; ++k) {  // the two beyond the paper are skipped here
            ASSERT_TRUE(p.done(Stage(k))) << stage_name(Stage(k));
            EXPECT_EQ(p.record(Stage(k)).result.metrics.flipped, 0) << stage_name(Stage(k));
            EXPECT_EQ(p.record(Stage(k)).result.metrics.boundary_self_intersections, 0) << stage_name(Stage(k));
            EXPECT_EQ(p.record(Stage(k)).result.UV.rows(), m.num_vertices());
            EXPECT_TRUE(p.record(Stage(k)).result.UV.allFinite());
        }
        EXPECT_LT(p.record(Stage::FreeConformal).result.metrics.area_log_abs_mean,
                  p.record(Stage::Circle).result.metrics.area_log_abs_mean);
    }
}

// The method is scale-free, and so must the pipeline be: a hemisphere 1e-20 or 1e100 across maps
// to the same map, scaled (it had failed with "stiffness not finite" and "not positive definite";
// at 1e-200 validation had found every face zero-area: its edge lengths squared underflowed).
// Stages 1-3 are in 3D units up to a translation (the pinned vertex sits at its stage-0
// position, and stage 0's circle is a unit one in the pipeline's own units).
TEST(Pipeline, ExtremeScalesGiveTheSameMapScaled) {
    const Mesh h = hemisphere(6, 16);
    Pipeline unit(h);
    ASSERT_TRUE(unit.run_all());
    for (const double s : {1e-20, 1e-120, 1e-200, 1e-300, 1e100, 1e140}) {
        Mesh scaled = h;
        scaled.V *= s;
        EXPECT_EQ(inspect(scaled).zero_area_faces, 0) << s;
        Pipeline p(scaled);
        ASSERT_TRUE(p.run_all()) << s;
        EXPECT_EQ(p.mesh().V, scaled.V) << "mesh() is the caller's";
        for (int k = 0; k <= int(Stage::FixedQH); ++k) {
            EXPECT_NEAR(p.record(Stage(k)).result.metrics.qc_mean, unit.record(Stage(k)).result.metrics.qc_mean, 1e-9);
            EXPECT_NEAR(p.record(Stage(k)).result.metrics.area_log_abs_mean, unit.record(Stage(k)).result.metrics.area_log_abs_mean, 1e-9);
            if (k == 0) continue;
            const RowMatrix2d& a = unit.record(Stage(k)).result.UV;
            const RowMatrix2d b = p.record(Stage(k)).result.UV / s;
            const RowMatrix2d da = a.rowwise() - a.colwise().mean(), db = b.rowwise() - b.colwise().mean();
            EXPECT_LT((da - db).cwiseAbs().maxCoeff(), 1e-9 * da.cwiseAbs().maxCoeff()) << s << " stage " << k;
        }
    }
}

TEST(Energy, Stage1MatrixEnergyEqualsPerTriangleSum) {
    const Mesh m = hemisphere(5, 12);
    const RowMatrix2d UV0 = circle_conformal(m).UV;
    const PoissonSystem sys = free_conformal_system(m, UV0);
    const FaceTensors t = face_tensors(m, UV0);
    std::mt19937 rng(5);
    std::normal_distribution<double> n(0.0, 1.0);
    RowMatrix2d U(m.num_vertices(), 2);
    for (int i = 0; i < U.size(); ++i) U.data()[i] = n(rng);
    const double matrix_energy = (U.transpose() * sys.L * U).trace() - 2.0 * (sys.b.array() * U.array()).sum() + sys.constant;
    // Per triangle: A3 |J_u - R^T|_F^2 with J_u the map from the flat 3D triangle to U.
    double sum = 0.0;
    for (int f = 0; f < m.num_faces(); ++f) {
        Matrix32d u;
        for (int a = 0; a < 3; ++a) u.row(a) = U.row(m.F(f, a));
        const Eigen::Matrix2d J = edge_matrix(u) * edge_matrix(t.flat[f]).inverse();
        sum += 0.5 * edge_matrix(t.flat[f]).determinant() * (J - t.R[f].transpose()).squaredNorm();
    }
    EXPECT_NEAR(matrix_energy, sum, 1e-9 * sum);
}

TEST(Energy, Stage2MatrixEnergyEqualsPerTriangleSum) {
    const Mesh m = hemisphere(5, 12);
    const RowMatrix2d UV1 = free_conformal(m, circle_conformal(m).UV).UV;
    for (Tensor option : {Tensor::Inverse, Tensor::Literal}) {
        const PoissonSystem sys = free_quasi_harmonic_system(m, UV1, option);
        const FaceTensors t = face_tensors(m, UV1);
        const auto M = quasi_harmonic_tensors(m, UV1, option, "test");
        RowMatrix2d U = UV1 + RowMatrix2d::Constant(UV1.rows(), 2, 0.01);
        U.col(0) += 0.05 * UV1.col(1).cwiseAbs2();
        const double matrix_energy =
            (U.transpose() * sys.L * U).trace() - 2.0 * (sys.b.array() * U.array()).sum() + sys.constant;
        // sum_t |A_t| tr((Du - C_t) M_t (Du - C_t)^T) on stage 1's triangles.
        double sum = 0.0;
        for (int f = 0; f < m.num_faces(); ++f) {
            Matrix32d u;
            for (int a = 0; a < 3; ++a) u.row(a) = U.row(m.F(f, a));
            const Eigen::Matrix2d D2 = edge_matrix(t.planar[f]);
            const Eigen::Matrix2d Du = edge_matrix(u) * D2.inverse();
            const Eigen::Matrix2d C = t.R[f].transpose() * edge_matrix(t.flat[f]) * D2.inverse();
            sum += 0.5 * std::abs(D2.determinant()) * ((Du - C) * M[f] * (Du - C).transpose()).trace();
        }
        EXPECT_NEAR(matrix_energy, sum, 1e-8 * sum);
    }
}

TEST(Solver, ReusedAnalysisGivesTheSameResultAsAFreshOne) {
    const Mesh m = hemisphere(10, 24);
    SolverCache cache;
    const StageResult s0 = circle_conformal(m, {}, &cache);
    const StageResult s1 = free_conformal(m, s0.UV, &cache);
    const StageResult s2 = free_quasi_harmonic(m, s1.UV, Tensor::Inverse, &cache);
    // Stage 0 factors stage 1's matrix (interior first) and solves with its leading block;
    // stage 1 reuses that factor outright, stage 2 its analysis.
    EXPECT_TRUE(s1.solve.reused_factor);
    EXPECT_TRUE(s2.solve.reused_analysis);
    EXPECT_FALSE(s2.solve.reused_factor);
    EXPECT_EQ(cache.analyses(), 1);
    EXPECT_EQ(cache.factorizations(), 2);
    // The shared path gives stage 0's and stage 1's plain results.
    EXPECT_LT((circle_conformal(m).UV - s0.UV).norm(), 1e-10 * s0.UV.norm());
    EXPECT_LT((free_conformal(m, s0.UV).UV - s1.UV).norm(), 1e-10 * s1.UV.norm());
    const StageResult fresh = free_quasi_harmonic(m, s1.UV, Tensor::Inverse, nullptr);
    EXPECT_LT((fresh.UV - s2.UV).norm(), 1e-12 * s2.UV.norm());
    EXPECT_LT(s2.solve.residual, 1e-12);
}

// A long outer loop: stage 0's system is padded to stage 1's pattern, and once their one
// analysis exists, stage 1's matrix is factored on a copy of it on another thread while stage 0
// factors and solves; stage 1 finds the factor ready, stage 3 the analysis. Same results as
// plain solves.
TEST(Solver, FactorFromAnotherThreadGivesThePlainResult) {
    const Mesh m = hemisphere(4, int(kMaxSharedBoundary) + 100);
    SolverCache cache;
    const StageResult s0 = circle_conformal(m, {}, &cache);
    const StageResult s1 = free_conformal(m, s0.UV, &cache);
    EXPECT_FALSE(s0.solve.factored_ahead);
    EXPECT_FALSE(s0.solve.reused_analysis);
    EXPECT_GT(s0.solve.analyze_seconds, 0.0);
    EXPECT_TRUE(s1.solve.factored_ahead);
    EXPECT_TRUE(s1.solve.reused_factor);
    EXPECT_GT(s1.solve.factor_seconds, 0.0);
    EXPECT_EQ(cache.analyses(), 1);
    EXPECT_EQ(cache.factorizations(), 2);
    const StageResult s2 = free_quasi_harmonic(m, s1.UV, Tensor::Inverse, &cache);
    const StageResult s3 = fixed_quasi_harmonic(m, s2.UV, Tensor::Inverse, &cache);
    EXPECT_TRUE(s2.solve.reused_analysis);
    EXPECT_TRUE(s3.solve.reused_analysis);
    EXPECT_EQ(cache.analyses(), 1);
    EXPECT_EQ(cache.factorizations(), 4);
    EXPECT_LT((fixed_quasi_harmonic(m, s2.UV, Tensor::Inverse, nullptr).UV - s3.UV).norm(), 1e-12 * s3.UV.norm());
    EXPECT_LT((circle_conformal(m).UV - s0.UV).norm(), 1e-12 * s0.UV.norm());
    EXPECT_LT((free_conformal(m, s0.UV).UV - s1.UV).norm(), 1e-12 * s1.UV.norm());
    EXPECT_LT(s1.solve.residual, 1e-10);
}

// Only the last factor used stays numeric (each is ~490 MB at 1.25M faces); a pattern met again
// refactors on its kept analysis, with the same result. release_factors() drops the last one too.
TEST(Solver, OnlyTheLastFactorStaysNumeric) {
    const Mesh m = hemisphere(8, 30);
    const SparseMatrix L = cotan_laplacian(m);
    const int n = static_cast<int>(L.rows());
    const SparseMatrix A = L.bottomRightCorner(n - 1, n - 1), B = L.bottomRightCorner(n - 2, n - 2);
    const RowMatrix2d ba = RowMatrix2d::Random(n - 1, 2), bb = RowMatrix2d::Random(n - 2, 2);
    SolverCache cache;
    SolveInfo info;
    const RowMatrix2d first = cache.factor_and_solve(A, ba, "a", info);
    cache.factor_and_solve(B, bb, "b", info);
    const RowMatrix2d again = cache.factor_and_solve(A, ba, "a", info);
    EXPECT_TRUE(info.reused_analysis);
    EXPECT_FALSE(info.reused_factor);
    EXPECT_LT((again - first).norm(), 1e-12 * first.norm());
    cache.factor_and_solve(A, ba, "a", info);
    EXPECT_TRUE(info.reused_factor);
    cache.release_factors();
    const RowMatrix2d released = cache.factor_and_solve(A, ba, "a", info);
    EXPECT_FALSE(info.reused_factor);
    EXPECT_LT((released - first).norm(), 1e-12 * first.norm());
    EXPECT_EQ(cache.analyses(), 2);
    EXPECT_EQ(cache.factorizations(), 4);
}

namespace {

// x with x = X on `fixed` rows and A_FF x_F = rhs_F - A_FB X_B, by Eigen's simplicial LDLT: a
// solver that shares nothing with the pipeline's (no CHOLMOD, no kept analysis or factor).
RowMatrix2d plain_solve(const SparseMatrix& A, const std::vector<int>& fixed, const RowMatrix2d& X,
                        const RowMatrix2d& rhs) {
    const int n = static_cast<int>(A.rows());
    std::vector<int> index(n, 0);
    for (int v : fixed) index[v] = -1;
    int m = 0;
    for (int& i : index)
        if (i == 0) i = m++;
    RowMatrix2d x = X, b = RowMatrix2d::Zero(m, 2);
    std::vector<Eigen::Triplet<double>> t;
    for (int c = 0; c < n; ++c) {
        if (index[c] >= 0 && rhs.rows() == n) b.row(index[c]) += rhs.row(c);
        for (SparseMatrix::InnerIterator it(A, c); it; ++it) {
            const int r = static_cast<int>(it.row());
            if (index[r] < 0) continue;
            if (index[c] >= 0) t.emplace_back(index[r], index[c], it.value());
            else b.row(index[r]) -= it.value() * X.row(c);
        }
    }
    SparseMatrix Aff(m, m);
    Aff.setFromTriplets(t.begin(), t.end());
    const Eigen::SimplicialLDLT<SparseMatrix> ldlt(Aff);
    const Eigen::MatrixXd y = ldlt.solve(Eigen::MatrixXd(b));
    for (int v = 0; v < n; ++v)
        if (index[v] >= 0) x.row(v) = y.row(index[v]);
    return x;
}

double relative_difference(const RowMatrix2d& a, const RowMatrix2d& b) { return (a - b).norm() / b.norm(); }

}  // namespace

// Every fast path at once (the kept geometry and assembly pattern, stage 1 factored on the other
// core or stage 0 through its leading block, larger supernodes, a factor rebuilt after it was
// dropped) against plain sparse solves of each stage's system, built from the previous stage's
// map: the camel cut open (626 boundary vertices: prefactor path) and lion (152: shared factor).
TEST(Pipeline, StagesMatchPlainSparseSolves) {
    const Mesh closed = read_mesh(test::data_path("camel.off")).mesh;
    const Mesh meshes[] = {cut_along_edges(closed, auto_cut(closed).edges).mesh,
                           read_mesh(test::data_path("lion.off")).mesh};
    for (const Mesh& m : meshes) {
        Pipeline p(m);
        ASSERT_TRUE(p.run_all());
        const RowMatrix2d U0 = p.record(Stage::Circle).result.UV, U1 = p.record(Stage::FreeConformal).result.UV,
                          U2 = p.record(Stage::FreeQH).result.UV, U3 = p.record(Stage::FixedQH).result.UV;
        const Boundary b = find_boundary(m);
        const std::vector<int>& outer = b.loops[b.outer];
        const int pin = outer[0];
        RowMatrix2d circle = RowMatrix2d::Zero(m.num_vertices(), 2);
        for (int v : outer) circle.row(v) = U0.row(v);
        EXPECT_LT(relative_difference(U0, plain_solve(cotan_laplacian(m), outer, circle, RowMatrix2d())), 1e-9);
        const PoissonSystem s1 = free_conformal_system(m, U0), s2 = free_quasi_harmonic_system(m, U1, Tensor::Inverse);
        EXPECT_LT(relative_difference(U1, plain_solve(s1.L, {pin}, U0, s1.b)), 1e-9);
        EXPECT_LT(relative_difference(U2, plain_solve(s2.L, {pin}, U1, s2.b)), 1e-9);
        const SparseMatrix L3 = fixed_quasi_harmonic_operator(m, U2, Tensor::Inverse);
        EXPECT_LT(relative_difference(U3, plain_solve(L3, b.all_vertices(), U2, RowMatrix2d())), 1e-9);
    }
}

// A system padded to the pattern of one that fixes fewer vertices gives the plain solve, exact
// on the fixed rows, and its analysis serves that other system.
TEST(Solver, PaddedSystemGivesThePlainSolveAndSharesItsAnalysis) {
    const Mesh m = hemisphere(8, 30);
    const SparseMatrix L = cotan_laplacian(m);
    const std::vector<int> fixed = find_boundary(m).all_vertices();
    const RowMatrix2d X = RowMatrix2d::Random(fixed.size(), 2);
    SolverCache cache;
    SolveInfo padded, plain, pinned;
    const RowMatrix2d x = solve_with_fixed_padded(L, fixed, X, {fixed[3]}, cache, "padded", padded);
    const RowMatrix2d y = solve_with_fixed(L, fixed, X, RowMatrix2d(), true, nullptr, "plain", plain);
    EXPECT_LT(relative_difference(x, y), 1e-12);
    for (size_t k = 0; k < fixed.size(); ++k) EXPECT_EQ(x.row(fixed[k]), X.row(k));
    EXPECT_EQ(padded.unknowns, plain.unknowns);
    EXPECT_LT(padded.residual, 1e-12);
    const RowMatrix2d rhs = RowMatrix2d::Random(m.num_vertices(), 2);
    solve_with_fixed(L, {fixed[3]}, X.row(3), rhs, true, &cache, "pinned", pinned);
    EXPECT_TRUE(pinned.reused_analysis);
    EXPECT_EQ(cache.analyses(), 1);
    const int interior = 0;  // the pole
    ASSERT_EQ(std::count(fixed.begin(), fixed.end(), interior), 0);
    EXPECT_THROW(solve_with_fixed_padded(L, fixed, X, {interior}, cache, "padded", padded), InvalidInputError);
}

// A vertex fixed twice is refused: the reduced system had been sized for one row fewer than it
// has, and written past its end.
TEST(Solver, VertexFixedTwiceIsRefused) {
    const Mesh m = hemisphere(4, 12);
    const SparseMatrix L = cotan_laplacian(m);
    std::vector<int> fixed = find_boundary(m).all_vertices();
    fixed.push_back(fixed.front());
    const RowMatrix2d X = RowMatrix2d::Random(fixed.size(), 2);
    SolveInfo info;
    EXPECT_THROW(solve_with_fixed(L, fixed, X, RowMatrix2d(), true, nullptr, "twice", info), InvalidInputError);
    SolverCache cache;
    EXPECT_THROW(solve_with_fixed_padded(L, fixed, X, {fixed[1]}, cache, "twice", info), InvalidInputError);
}

// The leading block's factor is kept for its own leading rows only: the same matrix with other
// leading rows gets its own ordering (reusing the first had dropped the wrong rows).
TEST(Solver, LeadingBlockSolveKeepsEachLeadingSet) {
    const Mesh m = hemisphere(6, 20);
    const SparseMatrix L = cotan_laplacian(m);
    SparseMatrix I(L.rows(), L.cols());
    I.setIdentity();
    const SparseMatrix A = L + 1e-3 * I;
    const int n = int(A.rows());
    // A_LL^{-1} B from the dense block, to compare with.
    auto dense_block_solve = [&](const std::vector<char>& leading, const RowMatrix2d& B) {
        std::vector<int> rows;
        for (int i = 0; i < n; ++i)
            if (leading[i]) rows.push_back(i);
        const Eigen::MatrixXd D(A);
        Eigen::MatrixXd block(rows.size(), rows.size());
        for (size_t a = 0; a < rows.size(); ++a)
            for (size_t b = 0; b < rows.size(); ++b) block(a, b) = D(rows[a], rows[b]);
        return RowMatrix2d(block.lu().solve(Eigen::MatrixXd(B)));
    };
    std::vector<char> first(n, 0), second(n, 0);
    for (int i = 0; i < n / 3; ++i) first[i] = 1;
    for (int i = n / 2; i < n; ++i) second[i] = 1;
    const RowMatrix2d B1 = RowMatrix2d::Random(n / 3, 2), B2 = RowMatrix2d::Random(n - n / 2, 2);
    SolverCache cache;
    SolveInfo info;
    EXPECT_LT(relative_difference(cache.leading_block_solve(A, first, B1, "first", info), dense_block_solve(first, B1)), 1e-9);
    EXPECT_LT(relative_difference(cache.leading_block_solve(A, second, B2, "second", info), dense_block_solve(second, B2)), 1e-9);
    EXPECT_FALSE(info.reused_analysis);
    cache.leading_block_solve(A, second, B2, "again", info);
    EXPECT_TRUE(info.reused_analysis);
}

// A matrix prefactored on another thread that turns out not positive definite is reported by
// the solve that needs it, with the stage's name.
TEST(Solver, PrefactorFailureIsReportedByTheSolve) {
    SparseMatrix A(2, 2);
    A.insert(0, 0) = 1.0;
    A.insert(1, 0) = 2.0;
    A.insert(0, 1) = 2.0;
    A.insert(1, 1) = 1.0;  // eigenvalues 3 and -1
    A.makeCompressed();
    SolverCache cache;
    cache.prefactor(A);
    SolveInfo info;
    try {
        cache.factor_and_solve(A, RowMatrix2d::Ones(2, 2), "test-stage", info);
        FAIL() << "expected SolverError";
    } catch (const SolverError& e) {
        EXPECT_NE(std::string(e.what()).find("test-stage"), std::string::npos) << e.what();
    }
}

TEST(Pipeline, StalenessFollowsParameters) {
    Pipeline p(hemisphere(6, 16));
    ASSERT_TRUE(p.run_all());
    PipelineParams params = p.params();
    params.tensor = Tensor::Literal;
    p.set_params(params);
    EXPECT_TRUE(p.done(Stage::FreeConformal));
    EXPECT_EQ(p.record(Stage::FreeQH).state, StageState::Stale);
    EXPECT_EQ(p.record(Stage::FixedQH).state, StageState::Stale);
    params.fixed_qh = false;
    p.set_params(params);
    ASSERT_TRUE(p.run_all());
    EXPECT_EQ(p.record(Stage::FixedQH).state, StageState::Skipped);
    EXPECT_EQ(p.last_done(), Stage::FreeQH);
    params.weights = Weights::MeanValue;
    p.set_params(params);
    EXPECT_EQ(p.record(Stage::Circle).state, StageState::Stale);
}

// A refinement that folds more than its start says so (head: free-conformal's 20 flips, 116
// after 5 ARAP steps); one that does not, says nothing.
TEST(Pipeline, RefinementThatAddsFlipsWarns) {
    PipelineParams params;
    params.refine_iterations = 5;
    Pipeline head(read_mesh(test::data_path("head.off")).mesh, params);
    ASSERT_TRUE(head.run_all());
    const StageDiagnostics& d = head.record(Stage::Refined).result.diagnostics;
    ASSERT_GT(d.flipped_faces.size(), head.record(Stage::FreeConformal).result.diagnostics.flipped_faces.size());
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("flipped faces where its start, free-conformal, has "), std::string::npos) << d.warnings[0];
    Pipeline dome(hemisphere(6, 16), params);
    ASSERT_TRUE(dome.run_all());
    EXPECT_TRUE(dome.record(Stage::Refined).result.diagnostics.warnings.empty());
}

TEST(Pipeline, FailureIsRecordedNotThrown) {
    Pipeline p(icosphere(1));  // closed: no boundary for stage 0
    EXPECT_FALSE(p.run_all());
    EXPECT_EQ(p.record(Stage::Circle).state, StageState::Failed);
    EXPECT_NE(p.record(Stage::Circle).error.find("no boundary"), std::string::npos);
    EXPECT_EQ(p.record(Stage::FreeConformal).state, StageState::Stale);
}

TEST(Pipeline, ProgressReportsAndCancelStops) {
    Pipeline p(hemisphere(6, 16));
    std::vector<Stage> seen;
    p.set_progress([&](Stage s, double) {
        seen.push_back(s);
        return s != Stage::FreeQH;
    });
    EXPECT_FALSE(p.run_all());
    EXPECT_TRUE(p.cancelled());
    EXPECT_TRUE(p.done(Stage::FreeConformal));
    EXPECT_EQ(p.record(Stage::FreeQH).state, StageState::Stale);
    EXPECT_EQ(seen.size(), 3u);
}

TEST(Pipeline, HoleFillKeepsOnlyOriginalVertices) {
    // A short tube: with its far loop free (natural), stage 0's harmonic map squeezes it toward
    // the centre; filled, the hole keeps its size and the map is like a disk's. The fill's
    // vertices are internal: the maps have the tube's vertices only.
    const Mesh tube = open_cylinder(6, 24, 0.5);
    PipelineParams params;
    params.holes = Holes::Fill;
    Pipeline p(tube, params);
    ASSERT_TRUE(p.run_all());
    for (int k = 0; k < kNumPaperStages; ++k) {
        EXPECT_EQ(p.record(Stage(k)).result.UV.rows(), tube.num_vertices());
        EXPECT_EQ(p.record(Stage(k)).result.metrics.flipped, 0) << stage_name(Stage(k));
    }
    Pipeline natural(tube);
    ASSERT_TRUE(natural.run_all());
    const double filled = p.record(Stage::Circle).result.metrics.area_log_abs_mean;
    const double free_hole = natural.record(Stage::Circle).result.metrics.area_log_abs_mean;
    EXPECT_LT(filled, 0.5 * free_hole) << filled << " against " << free_hole;  // measured 0.25 / 0.68
}

TEST(Pipeline, SingleTriangleMapsToItsOwnShape) {
    Mesh t;
    t.V.resize(3, 3);
    t.V << 0, 0, 0, 3, 0, 0, 1, 2, 0;
    t.F.resize(1, 3);
    t.F << 0, 1, 2;
    Pipeline p(t);
    ASSERT_TRUE(p.run_all());
    EXPECT_LT(rigid_residual(t.V.leftCols<2>(), p.record(Stage::FreeConformal).result.UV), 1e-10);
    EXPECT_NEAR(p.record(Stage::FixedQH).result.metrics.qc_max, 1.0, 1e-10);
}
