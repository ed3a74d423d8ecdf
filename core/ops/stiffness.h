#pragma once
// Per-triangle stiffness matrices and their assembly (METHOD.md "Conventions"):
// K_t = E_t M_t E_t^T / (4 |A_t|), rows of E_t the edges opposite each corner
// (e_0 = x2-x1, e_1 = x0-x2, e_2 = x1-x0), rotated by 90 degrees in the planar case.
#include <Eigen/Sparse>
#include <vector>

#include "core/mesh/mesh.h"

namespace bfree {

using SparseMatrix = Eigen::SparseMatrix<double>;  // column-major, int indices
using Matrix32d = Eigen::Matrix<double, 3, 2>;     // one triangle's planar corners, row per corner

// 3D cotangent stiffness: K[a][b] = -cot(theta_c)/2 off the diagonal, rows sum to zero.
Eigen::Matrix3d cot_stiffness(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& p2);

// Tensor (quasi-harmonic) stiffness of a planar triangle with a 2x2 SPD tensor M.
// With M = I this is the planar cotangent stiffness. Uses |A|, so either winding works.
Eigen::Matrix3d tensor_stiffness(const Matrix32d& corners, const Eigen::Matrix2d& M);

// Sums per-face 3x3 blocks into a #V by #V matrix on the connectivity F.
SparseMatrix assemble(const RowMatrix3i& F, int num_vertices, const std::vector<Eigen::Matrix3d>& K);

// Per-face 3D cot stiffness of every face of `mesh` (#F blocks).
std::vector<Eigen::Matrix3d> cot_stiffness_blocks(const Mesh& mesh);

// L = sum_t K_t with 3D cot stiffness: #V by #V, symmetric, positive diagonal.
SparseMatrix cotan_laplacian(const Mesh& mesh);

// b = sum_t K_t x_t: each block applied to its triangle's own corners (#F fragments), summed
// at the shared vertices. Returns #V by 2.
RowMatrix2d apply_blocks(const RowMatrix3i& F, int num_vertices, const std::vector<Eigen::Matrix3d>& K,
                         const std::vector<Matrix32d>& corners);

// Floater's mean-value weights as a #V by #V Laplacian-like matrix (row i: sum_j w_ij on the
// diagonal, -w_ij off it). Not symmetric.
SparseMatrix mean_value_laplacian(const Mesh& mesh);

}  // namespace bfree
