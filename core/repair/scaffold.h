#pragma once
// A scaffold around a chart's outer boundary (the idea of SCAF: Jiang, Schaefer, Jin, Panozzo,
// "Simplicial Complex Augmentation Framework for Bijective Maps", SIGGRAPH Asia 2017): triangles
// filling the space between the chart and an enclosing circle. With the circle fixed, a map of
// chart + scaffold with every triangle positive is injective, so the chart boundary cannot
// cross itself. SCAF re-triangulates the outside with a constrained Delaunay triangulation,
// which needs a boundary that does not cross itself yet (triangulate_exterior, for the whole-
// chart solve, which starts from a valid embedding). The repair's rounds start from one that does, so their
// scaffold is an annulus of fixed connectivity (build_scaffold: rings of the loop's size,
// denser near the chart) whose initial folds the untangler removes.
#include <vector>

#include "core/mesh/mesh.h"

namespace bfree {

struct Scaffold {
    RowMatrix2d X;                             // #S by 2 initial positions of the scaffold's own vertices
    RowMatrix3i F;                             // triangles; loop vertices by their chart index,
                                               // scaffold vertex s as first_index + s
    std::vector<Eigen::Matrix2d> ref_inverse;  // #F inverse reference edge matrices (an ideal annulus)
    Eigen::VectorXd ref_area;                  // #F reference areas
    std::vector<char> fixed;                   // #S 1 on the enclosing circle
};

// loop: the outer loop (counter-clockwise in X), X: #V by 2 chart positions, rings >= 1
// (scaffold vertex rings between the loop and the circle, the circle included).
Scaffold build_scaffold(const RowMatrix2d& X, const std::vector<int>& loop, int first_index, int rings);

// SCAF's own scaffold, for a chart whose outer loop does not cross itself: the constrained
// Delaunay triangulation (CGAL) of the space between the loop and a square around all of X
// (margin: the square's half side over the half diagonal of X's bounding box), its four
// corners the only scaffold vertices (all fixed). Reference shapes: the triangles themselves.
// Returns nothing (no triangles) when the loop crosses itself or two of its vertices coincide.
Scaffold triangulate_exterior(const RowMatrix2d& X, const std::vector<int>& loop, int first_index, double margin = 1.5);

}  // namespace bfree
