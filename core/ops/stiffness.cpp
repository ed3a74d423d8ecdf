#include "core/ops/stiffness.h"

#include <Eigen/Geometry>
#include <cmath>

namespace bfree {

Eigen::Matrix3d cot_stiffness(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& p2) {
    Eigen::Matrix3d E;
    E.row(0) = p2 - p1;
    E.row(1) = p0 - p2;
    E.row(2) = p1 - p0;
    const double area = 0.5 * (p1 - p0).cross(p2 - p0).norm();
    return E * E.transpose() / (4.0 * area);
}

Eigen::Matrix3d tensor_stiffness(const Matrix32d& x, const Eigen::Matrix2d& M) {
    Matrix32d E;
    E.row(0) = x.row(2) - x.row(1);
    E.row(1) = x.row(0) - x.row(2);
    E.row(2) = x.row(1) - x.row(0);
    Matrix32d Eperp;  // e_perp = (-e_y, e_x)
    Eperp.col(0) = -E.col(1);
    Eperp.col(1) = E.col(0);
    const double area = 0.5 * std::abs(E(2, 0) * (-E(1, 1)) - E(2, 1) * (-E(1, 0)));
    return Eperp * M * Eperp.transpose() / (4.0 * area);
}

SparseMatrix assemble(const RowMatrix3i& F, int num_vertices, const std::vector<Eigen::Matrix3d>& K) {
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(9 * F.rows());
    for (int f = 0; f < F.rows(); ++f)
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) triplets.emplace_back(F(f, a), F(f, b), K[f](a, b));
    SparseMatrix L(num_vertices, num_vertices);
    L.setFromTriplets(triplets.begin(), triplets.end());
    L.makeCompressed();
    return L;
}

std::vector<Eigen::Matrix3d> cot_stiffness_blocks(const Mesh& mesh) {
    std::vector<Eigen::Matrix3d> K(mesh.num_faces());
    for (int f = 0; f < mesh.num_faces(); ++f)
        K[f] = cot_stiffness(mesh.V.row(mesh.F(f, 0)), mesh.V.row(mesh.F(f, 1)), mesh.V.row(mesh.F(f, 2)));
    return K;
}

SparseMatrix cotan_laplacian(const Mesh& mesh) {
    return assemble(mesh.F, mesh.num_vertices(), cot_stiffness_blocks(mesh));
}

RowMatrix2d apply_blocks(const RowMatrix3i& F, int num_vertices, const std::vector<Eigen::Matrix3d>& K,
                         const std::vector<Matrix32d>& corners) {
    RowMatrix2d b = RowMatrix2d::Zero(num_vertices, 2);
    for (int f = 0; f < F.rows(); ++f) {
        const Matrix32d local = K[f] * corners[f];
        for (int a = 0; a < 3; ++a) b.row(F(f, a)) += local.row(a);
    }
    return b;
}

SparseMatrix mean_value_laplacian(const Mesh& mesh) {
    // w_ij = (tan(alpha/2) + tan(beta/2)) / |x_i - x_j|, alpha and beta the angles at i of the
    // two triangles beside edge ij; each triangle contributes its half at corner i.
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(12 * mesh.num_faces());
    for (int f = 0; f < mesh.num_faces(); ++f) {
        for (int a = 0; a < 3; ++a) {
            const int i = mesh.F(f, a), j = mesh.F(f, (a + 1) % 3), k = mesh.F(f, (a + 2) % 3);
            const Eigen::Vector3d dj = (mesh.V.row(j) - mesh.V.row(i)).transpose();
            const Eigen::Vector3d dk = (mesh.V.row(k) - mesh.V.row(i)).transpose();
            const double angle = std::atan2(dj.cross(dk).norm(), dj.dot(dk));
            const double t = std::tan(angle / 2.0);
            for (const auto& [n, d] : {std::pair<int, double>{j, dj.norm()}, {k, dk.norm()}}) {
                triplets.emplace_back(i, n, -t / d);
                triplets.emplace_back(i, i, t / d);
            }
        }
    }
    SparseMatrix W(mesh.num_vertices(), mesh.num_vertices());
    W.setFromTriplets(triplets.begin(), triplets.end());
    W.makeCompressed();
    return W;
}

}  // namespace bfree
