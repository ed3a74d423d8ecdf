#include "core/ops/tensors.h"

#include "core/parallel.h"

#include <Eigen/Geometry>
#include <cmath>

namespace bfree {

Matrix32d flatten_triangle(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
    const Eigen::Vector3d e1 = p1 - p0, e2 = p2 - p0;
    const double l1 = e1.norm();
    const double x = e1.dot(e2) / l1;
    const double y = e1.cross(e2).norm() / l1;
    Matrix32d q;
    q << 0.0, 0.0, l1, 0.0, x, y;
    return q;
}

Eigen::Matrix2d polar_orthogonal(const Eigen::Matrix2d& X) {
    const double a = X(0, 0), b = X(0, 1), c = X(1, 0), d = X(1, 1);
    Eigen::Matrix2d R;
    if (a * d - b * c >= 0.0) {
        const double t = std::atan2(c - b, a + d);
        R << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
    } else {
        const double t = std::atan2(c + b, a - d);
        R << std::cos(t), std::sin(t), std::sin(t), -std::cos(t);
    }
    return R;
}

Eigen::Matrix2d edge_matrix(const Matrix32d& x) {
    Eigen::Matrix2d D;
    D.col(0) = (x.row(1) - x.row(0)).transpose();
    D.col(1) = (x.row(2) - x.row(0)).transpose();
    return D;
}

namespace {
Eigen::Matrix2d adjugate(const Eigen::Matrix2d& D) {
    Eigen::Matrix2d A;
    A << D(1, 1), -D(0, 1), -D(1, 0), D(0, 0);
    return A;
}
}  // namespace

FaceTensors face_tensors(const Mesh& mesh, const RowMatrix2d& UV) {
    const int nf = mesh.num_faces();
    FaceTensors t;
    t.R.resize(nf);
    t.flat.resize(nf);
    t.fragment.resize(nf);
    t.planar.resize(nf);
#pragma omp parallel for schedule(static) if (nf >= kParallelMinFaces)
    for (int f = 0; f < nf; ++f) {
        t.flat[f] = flatten_triangle(mesh.V.row(mesh.F(f, 0)), mesh.V.row(mesh.F(f, 1)), mesh.V.row(mesh.F(f, 2)));
        for (int a = 0; a < 3; ++a) t.planar[f].row(a) = UV.row(mesh.F(f, a));
        const Eigen::Matrix2d D2 = edge_matrix(t.planar[f]);
        // J = D3 D2^{-1} = D3 adj(D2) / det(D2): the polar factor flips with det(D2)'s sign.
        const double sign = D2.determinant() < 0.0 ? -1.0 : 1.0;
        t.R[f] = sign * polar_orthogonal(edge_matrix(t.flat[f]) * adjugate(D2));
        t.fragment[f] = t.flat[f] * t.R[f];  // rows: (R^T q)^T = q^T R
    }
    return t;
}

Eigen::Matrix2d tensor_inverse(const FaceTensors& t, int f) {
    const Eigen::Matrix2d M = edge_matrix(t.planar[f]) * edge_matrix(t.flat[f]).inverse() * t.R[f];
    return 0.5 * (M + M.transpose());  // symmetric in exact arithmetic
}

Eigen::Matrix2d tensor_literal(const FaceTensors& t, int f) {
    const Eigen::Matrix2d M = t.R[f].transpose() * edge_matrix(t.flat[f]) * edge_matrix(t.planar[f]).inverse();
    return 0.5 * (M + M.transpose());
}

}  // namespace bfree
