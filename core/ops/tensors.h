#pragma once
// Per-triangle distortion tensors of a planar map P relative to the 3D mesh (METHOD.md):
// J_t maps P's triangle to the 3D triangle (in its own plane), J_t = R_t C_t (polar), and the
// fragment of t is R_t^T applied to the 3D triangle laid flat: isometric to the 3D triangle,
// rotated to best match P. R_t comes from D3 adj(D2), so P's area is never divided by.
#include <vector>

#include "core/mesh/mesh.h"
#include "core/ops/stiffness.h"

namespace bfree {

// The 3D triangle laid flat isometrically: rows (0,0), (|p1-p0|, 0), p2 above the x axis.
Matrix32d flatten_triangle(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2);

// Orthogonal factor R of X = R S (S symmetric positive semi-definite), closed form for 2x2:
// a rotation when det X >= 0, a reflection otherwise.
Eigen::Matrix2d polar_orthogonal(const Eigen::Matrix2d& X);

struct FaceTensors {
    std::vector<Eigen::Matrix2d> R;  // #F polar factor of J_t
    std::vector<Matrix32d> flat;     // #F 3D triangle laid flat
    std::vector<Matrix32d> fragment; // #F fragment corners, R_t^T applied to `flat`
    std::vector<Matrix32d> planar;   // #F P's corners
};

// Tensors of the planar map UV (#V by 2) over mesh (#F faces).
FaceTensors face_tensors(const Mesh& mesh, const RowMatrix2d& UV);

// C_t^{-1} = D2 D3^{-1} R_t (the `inverse` tensor option), never divides by P's area.
Eigen::Matrix2d tensor_inverse(const FaceTensors& t, int f);

// C_t = R_t^T D3 D2^{-1} (the `literal` tensor option); non-finite when P's triangle is degenerate.
Eigen::Matrix2d tensor_literal(const FaceTensors& t, int f);

// 2x2 edge matrix [x1-x0, x2-x0] (columns) of a triangle's planar corners.
Eigen::Matrix2d edge_matrix(const Matrix32d& corners);

}  // namespace bfree
