#pragma once
// The untangling problem of a region of the chart (repair.h): which faces are faults, which
// vertices move, each triangle's reference shape, hole fans and the scaffold around the outer
// loop. Internal to core/repair.
#include <utility>
#include <vector>

#include "core/param/boundary.h"
#include "core/param/stage_result.h"
#include "core/repair/repair.h"
#include "core/repair/scaffold.h"
#include "core/repair/untangle.h"

namespace bfree::repair_detail {

// What a round knows to be wrong: its region grows from these, and they aim for their 3D shape.
struct Faults {
    std::vector<char> bad_face;       // #F
    std::vector<char> sliver;         // #F not a fault, but too distorted in UV to aim for
    std::vector<char> loop_involved;  // #loops: an inner loop to close by a fan
    bool outer_crossing = false;      // the outer loop crosses something: scaffold needed
};

// Twice the signed area of triangle t (a row of F) in X: positive when counter-clockwise.
double twice_area(const RowMatrix2d& X, const Eigen::RowVector3i& t);

// Adds the faults of `d` to `faults`.
void add_faults(const Mesh& mesh, const StageDiagnostics& d, const Boundary& b, const std::vector<int>& loop_of,
                Faults& faults);

// Vertices of the bad faces and of the involved holes, and `rings` face rings around them: a
// hole fan can only open when the whole hole may move.
std::vector<char> grow_region(const RowMatrix3i& F, int num_vertices, const Faults& faults, const Boundary& b,
                              int rings);

// Map scale (UV length per 3D length) per vertex, from the good faces around it and spread
// into the bad areas from their neighbours.
std::vector<double> vertex_scales(const Mesh& mesh, const RowMatrix2d& X, const std::vector<char>& bad_face);

// A triangle's reference: its 3D shape laid flat at scale s; an equilateral triangle of the
// same perimeter when the 3D triangle itself is degenerate (no shape to aim for). Returns the
// inverse of its edge matrix and its area.
std::pair<Eigen::Matrix2d, double> reference_3d(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                                const Eigen::Vector3d& p2, double s);

// A region's untangling problem: the chart's triangles, then its hole fans, then its scaffold.
struct Augmented {
    UntangleProblem problem;
    RowMatrix2d X;  // chart vertices, fan centres, scaffold vertices
    int fans = 0, scaffold_vertices = 0, free_chart = 0;
};

// Whether a's start has more than kHopelessStart of its moving triangles inverted.
bool hopeless_start(const Augmented& a);

// X0: the input map (references of the good faces), start: where this round begins.
// scale: #V map scale of the 3D references (vertex_scales).
Augmented augment(const Mesh& mesh, const RowMatrix2d& X0, const RowMatrix2d& start, const Boundary& b, const Faults& faults,
                  const std::vector<double>& scale, const std::vector<char>& free_chart, bool scaffold, bool whole_scaffold,
                  const RepairParams& params);

// The map scale that gives the chart its 3D area: sqrt(sum |A2| / sum A3).
double global_scale(const Mesh& mesh, const RowMatrix2d& X);

// `chart` (all free) and the scaffold `sc` (fixed, its rows after the chart's) as one problem.
UntangleProblem with_scaffold(const UntangleProblem& chart, const Scaffold& sc, double scaffold_weight);

}  // namespace bfree::repair_detail
