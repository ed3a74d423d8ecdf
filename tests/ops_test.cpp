#include <gtest/gtest.h>

#include <random>

#include <Eigen/Eigenvalues>

#include "core/error.h"
#include "core/mesh/mesh_io.h"
#include "core/ops/stiffness.h"
#include "core/ops/tensors.h"

#include "test_util.h"

using namespace bfree;

TEST(Ops, PolarFactorIsOrthogonalWithSymmetricRest) {
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    for (int k = 0; k < 200; ++k) {
        Eigen::Matrix2d X;
        X << n(rng), n(rng), n(rng), n(rng);
        const Eigen::Matrix2d R = polar_orthogonal(X);
        EXPECT_LT((R.transpose() * R - Eigen::Matrix2d::Identity()).norm(), 1e-12);
        const Eigen::Matrix2d S = R.transpose() * X;
        EXPECT_LT(std::abs(S(0, 1) - S(1, 0)), 1e-12);
        EXPECT_GE(S.eigenvalues().real().minCoeff(), -1e-12);
        EXPECT_EQ(R.determinant() > 0, X.determinant() >= 0);
    }
}

TEST(Ops, CotStiffnessMatchesPlanarTensorStiffnessWithIdentity) {
    const Eigen::Vector3d p0(0.1, 0.2, 0.3), p1(1.3, 0.1, -0.2), p2(0.4, 1.1, 0.5);
    const Eigen::Matrix3d K3 = cot_stiffness(p0, p1, p2);
    const Eigen::Matrix3d K2 = tensor_stiffness(flatten_triangle(p0, p1, p2), Eigen::Matrix2d::Identity());
    EXPECT_LT((K3 - K2).norm(), 1e-12);
    EXPECT_LT(K3.rowwise().sum().norm(), 1e-12);
    // Off-diagonal = -cot(angle at the third corner) / 2.
    const Eigen::Vector3d a = p0 - p2, b = p1 - p2;
    EXPECT_NEAR(K3(0, 1), -0.5 * a.dot(b) / a.cross(b).norm(), 1e-12);
}

TEST(Ops, FragmentsAreIsometricAndMatchThePlanarTriangle) {
    Mesh m;
    m.V.resize(3, 3);
    m.V << 0, 0, 0, 2, 0, 0, 0, 1, 1;
    m.F.resize(1, 3);
    m.F << 0, 1, 2;
    RowMatrix2d UV(3, 2);
    const double c = std::cos(0.7), s = std::sin(0.7);
    const Matrix32d flat = flatten_triangle(m.V.row(0), m.V.row(1), m.V.row(2));
    Eigen::Matrix2d rot;
    rot << c, -s, s, c;
    UV = (flat * rot.transpose()) * 0.3;  // a rotated, scaled copy
    const FaceTensors t = face_tensors(m, UV);
    EXPECT_LT((t.fragment[0] - flat * rot.transpose()).norm(), 1e-12);
    EXPECT_LT((tensor_inverse(t, 0) - 0.3 * Eigen::Matrix2d::Identity()).norm(), 1e-12);
    EXPECT_LT((tensor_literal(t, 0) - Eigen::Matrix2d::Identity() / 0.3).norm(), 1e-12);
}

// The pattern's gather equals Eigen's triplet sum (in another order, so to rounding), on a real
// mesh with random blocks, and the same pattern serves a second set of blocks.
TEST(Ops, PatternAssemblyEqualsTripletAssembly) {
    const Mesh m = read_mesh(test::data_path("camel.off")).mesh;
    const AssemblyPattern pattern(m.F, m.num_vertices());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int round = 0; round < 2; ++round) {
        std::vector<Eigen::Matrix3d> K(m.num_faces());
        std::vector<Eigen::Triplet<double>> t;
        for (int f = 0; f < m.num_faces(); ++f)
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) t.emplace_back(m.F(f, a), m.F(f, b), K[f](a, b) = u(rng));
        SparseMatrix expected(m.num_vertices(), m.num_vertices());
        expected.setFromTriplets(t.begin(), t.end());
        const SparseMatrix L = pattern.assemble(K);
        ASSERT_EQ(L.nonZeros(), expected.nonZeros());
        EXPECT_LT((L - expected).norm(), 1e-14 * expected.norm());
        EXPECT_LT(SparseMatrix(assemble(m.F, m.num_vertices(), K) - expected).norm(), 1e-14 * expected.norm());
    }
    EXPECT_THROW(pattern.assemble(std::vector<Eigen::Matrix3d>(3)), InvalidInputError);
}
