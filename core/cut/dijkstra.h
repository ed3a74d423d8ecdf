#pragma once
// Shortest paths on the edge graph with 3D edge lengths. Ties break towards the smaller vertex
// index, so paths are deterministic. Point-to-point queries are A* with the straight-line
// distance as heuristic (consistent, so the paths are exact shortest paths), stop at the
// target and reuse their buffers: one query on a 1M-face mesh stays interactive.
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/topology.h"

namespace bfree {

class EdgeGraph {
  public:
    // boundary_scale multiplies the length of boundary edges (a small value makes shortest-path
    // trees run along boundary loops; 1 keeps true 3D lengths).
    explicit EdgeGraph(const Mesh& mesh, double boundary_scale = 1.0);

    int num_vertices() const { return static_cast<int>(start_.size()) - 1; }

    // Vertices from source to target inclusive; empty when target is unreachable.
    // Throws InvalidInputError for indices out of range. Not thread-safe (shared buffers).
    std::vector<int> shortest_path(int source, int target) const;

    // Shortest path from `source` to the nearest vertex with is_target[v] != 0 (inclusive);
    // empty when none is reachable.
    std::vector<int> shortest_path_to_any(int source, const std::vector<char>& is_target) const;

    // Geodesic (edge-graph) distances from `sources` to every vertex (infinity if unreachable).
    std::vector<double> distances(const std::vector<int>& sources) const;

    // Shortest-path tree from `root`: parent per vertex (-1 for the root and unreachable ones).
    std::vector<int> shortest_path_tree(int root, std::vector<double>* dist = nullptr) const;

  private:
    template <typename Heuristic, typename IsGoal>
    int search(const std::vector<int>& sources, Heuristic h, IsGoal goal) const;
    std::vector<int> trace(int target) const;

    std::vector<int> start_, neighbor_;  // CSR adjacency
    std::vector<double> length_;
    RowMatrix3d V_;
    mutable std::vector<double> dist_;
    mutable std::vector<int> parent_, touched_;
};

// The concatenation of shortest paths v0 -> v1 -> ... -> vk. Throws InvalidInputError naming
// the pair when consecutive picks are not connected.
std::vector<int> path_through(const EdgeGraph& graph, const std::vector<int>& picks);

// Consecutive vertex pairs of each polyline as an edge list (duplicates removed, i < j).
EdgeList polyline_edges(const std::vector<std::vector<int>>& polylines);

}  // namespace bfree
