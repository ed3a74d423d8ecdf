#pragma once
// A boundary loop whose map crosses itself only in small curls (a few edges that loop over
// their neighbours, where a cut ends or a hole collapsed) made simple again: each curl's
// vertices are laid on a shallow outward arc between the curl's two ends. SCAF's start needs a
// simple outer loop, and the input's own loop, where simple, is far closer to SCAF's end than
// a circle (whole_chart_start in repair.cpp).
#include <vector>

#include "core/mesh/mesh.h"

namespace bfree {

// Straightens the curls of `loop` (a counter-clockwise vertex loop, edge k from loop[k] to
// loop[k + 1]) in X (#X by 2, rows of loop vertices moved), spacing each curl's
// vertices by their 3D edge lengths in V (#V by 3). A curl is the shorter chain between two
// crossing edges, and only chains of at most `max_edges` edges are touched. Returns the number
// of curls straightened, or -1 when crossings are left (X then partly changed).
int straighten_curls(const std::vector<int>& loop, const RowMatrix3d& V, int max_edges, RowMatrix2d& X);

}  // namespace bfree
