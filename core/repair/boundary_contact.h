#pragma once
// How far a map's boundary may move before it touches itself: the step bound of Smith and
// Schaefer, "Bijective Parameterization with Free Boundaries", ACM TOG 34(4), 2015, section 5.
// Two edges of a moving boundary can only start to cross where a vertex first meets an edge, so
// the first vertex-edge contact along the step bounds it. The rounds and the polish, which
// refuse every step that makes a boundary crossing, start their line search below it instead of
// halving from a full step (repair.h).
#include <vector>

#include "core/mesh/mesh.h"

namespace bfree {

// The largest t in [0, 1] such that no vertex of `loops` (closed vertex loops) touches an edge
// of them it does not end, while every row v of X (#X by 2) moves to X.row(v) + t D.row(v)
// (D #X by 2; zero for rows that stay). 1 when nothing touches within the step.
double boundary_contact_step(const std::vector<std::vector<int>>& loops, const RowMatrix2d& X, const RowMatrix2d& D);

}  // namespace bfree
