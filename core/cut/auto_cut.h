#pragma once
// Automatic cuts for closed genus-0 meshes, the paper's way: landmarks at geodesic extremities
// (farthest-point sampling on the edge graph) joined by a tree of shortest paths.
#include <vector>

#include "core/cut/dijkstra.h"

namespace bfree {

struct AutoCut {
    std::vector<int> landmarks;           // in sampling order
    std::vector<std::vector<int>> paths;  // one polyline per landmark after the first
    EdgeList edges;                       // union of the paths
};

// k >= 2 landmarks; the first is the vertex farthest from vertex 0, each next one the vertex
// farthest from those chosen. Landmark i joins the tree of the earlier ones by its shortest path
// to the tree. Throws InvalidInputError for k < 2 or a mesh with fewer than k vertices.
AutoCut landmark_tree_cut(const Mesh& mesh, int k);

}  // namespace bfree
