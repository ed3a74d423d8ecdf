#pragma once
// The indexed triangle mesh every core algorithm takes: plain Eigen arrays, double precision.
#include <Eigen/Core>
#include <Eigen/LU>  // determinant() and inverse() of the small fixed-size matrices

namespace bfree {

using RowMatrix3d = Eigen::Matrix<double, Eigen::Dynamic, 3>;
using RowMatrix2d = Eigen::Matrix<double, Eigen::Dynamic, 2>;
using RowMatrix3i = Eigen::Matrix<int, Eigen::Dynamic, 3>;

struct Mesh {
    RowMatrix3d V;  // #V by 3 vertex positions
    RowMatrix3i F;  // #F by 3 vertex indices, counter-clockwise seen from outside

    int num_vertices() const { return static_cast<int>(V.rows()); }
    int num_faces() const { return static_cast<int>(F.rows()); }
};

// 3D area of face f.
double face_area(const Mesh& mesh, int f);

// Length of the longest edge of face f; at any scale (norm() squares: 1e-200 gave 0, 1e300 inf).
double longest_edge(const Mesh& mesh, int f);

// |d|, without the underflow or overflow of its square (at 1e-170 norm() gives 0): norm()
// itself where that is safe, so ordinary meshes get the same bits; NaN stays NaN.
template <class Vector>
double safe_norm(const Vector& d) {
    const double n = d.norm();
    if ((n > 1e-150 && n < 1e150) || n != n) return n;
    const double m = d.cwiseAbs().maxCoeff();
    return m > 0.0 && m < INFINITY ? m * (d / m).norm() : m;
}

// |a - b| by safe_norm.
double distance(const Eigen::RowVector3d& a, const Eigen::RowVector3d& b);

// Total 3D surface area.
double surface_area(const Mesh& mesh);

// Diagonal of the axis-aligned bounding box (0 for an empty mesh).
double bounding_diagonal(const Mesh& mesh);

}  // namespace bfree
