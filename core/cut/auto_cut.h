#pragma once
// Automatic cuts that open any connected manifold mesh into a disk (holes allowed):
// - closed genus 0: landmarks at geodesic extremities (farthest-point sampling on the edge graph)
//   joined by a tree of shortest paths, the paper's way;
// - genus g > 0: a tree-cotree cut graph (Eppstein 2003) made of 2g loops that are as short as
//   the greedy system of Erickson & Whittlesey (SODA 2005): shortest-path tree, maximum spanning
//   dual tree by loop length; dangling branches pruned. Holes are closed by a temporary fan while
//   the loops are found, and loops crossing a hole become arcs between its boundary vertices.
//   Then branches out to the extremities still far from the cut (extremity_branches), as the
//   landmarks do for genus 0;
// - extra boundary loops: joined to the outer loop by shortest paths when asked, and always for an
//   annulus (two loops), whose map collapses otherwise (METHOD.md).
#include <string>
#include <vector>

#include "core/cut/dijkstra.h"

namespace bfree {

struct AutoCutOptions {
    // Closed genus 0: landmarks joined by a tree; genus > 0: branches from the handle cut out to
    // this many extremities. 0 = chosen from the shape (2..12 landmarks, 0..12 branches).
    int landmarks = 0;
    bool cut_holes = false;  // join every inner boundary loop to the outer one
};

struct AutoCut {
    std::vector<int> landmarks;           // closed genus 0: in sampling order
    std::vector<std::vector<int>> paths;  // polylines of the cut (vertex indices of the mesh)
    EdgeList edges;                       // the whole cut, #E by 2
    std::string method;                   // what was done, for messages
};

// Throws TopologyError for non-manifold or disconnected meshes, InvalidInputError for bad
// options. The result always cuts `mesh` into a disk (checked).
AutoCut auto_cut(const Mesh& mesh, const AutoCutOptions& options = {});

// k >= 2 landmarks: the first is the vertex farthest from vertex 0, each next one the vertex
// farthest from those chosen; landmark i joins the earlier tree by its shortest path to it.
AutoCut landmark_tree_cut(const Mesh& mesh, int k);

// Landmark count for a closed genus-0 mesh: farthest-point samples whose distance to the earlier
// samples is at least 40% of the first sample distance (a diameter estimate), clamped to [2, 12].
int default_landmark_count(const Mesh& mesh);

// Removes cut edges that end at a vertex of cut degree 1, repeatedly; with keep_boundary_ends,
// ends on the mesh boundary stay (a path to the boundary is not dangling there).
EdgeList prune_dangling(const Mesh& mesh, const EdgeList& edges, bool keep_boundary_ends = true);

// Shortest paths from `cut` (#E by 2) or the boundary out to the vertices farthest from them,
// each added before the next is chosen: `count` of them, or with count 0 each one whose end is
// at least 40% of a diameter estimate away from the cut so far (at most 12).
std::vector<std::vector<int>> extremity_branches(const Mesh& mesh, const EdgeList& cut, int count);

// The 2g-loop cut graph of a genus-g mesh (see above), pruned; empty for genus 0.
EdgeList handle_cut(const Mesh& mesh);

}  // namespace bfree
