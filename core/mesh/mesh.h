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

// |a - b|, without the underflow or overflow of its square.
double distance(const Eigen::RowVector3d& a, const Eigen::RowVector3d& b);

// Total 3D surface area.
double surface_area(const Mesh& mesh);

// Diagonal of the axis-aligned bounding box (0 for an empty mesh).
double bounding_diagonal(const Mesh& mesh);

}  // namespace bfree
