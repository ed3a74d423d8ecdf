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

// Where each face's 3x3 block lands in the #V by #V matrix of a connectivity F: the sparsity
// pattern and, per stored entry, the block entries that sum into it. Every stage's operator
// has this one pattern, so a Pipeline builds it once and each assembly is a parallel gather.
class AssemblyPattern {
  public:
    AssemblyPattern(const RowMatrix3i& F, int num_vertices);
    // Sums the blocks (#F, one per face of F) into the pattern; every entry adds its faces in
    // ascending order, so the values do not depend on the number of threads.
    SparseMatrix assemble(const std::vector<Eigen::Matrix3d>& K) const;
    int faces() const { return faces_; }

  private:
    int faces_;
    SparseMatrix pattern_;           // values unused
    std::vector<int> source_start_;  // #nonzeros + 1: entry k sums sources [start[k], start[k+1])
    std::vector<int> source_;        // 9 #F: block entry 9 f + 3 b + a, i.e. K[f](a, b)
};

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
