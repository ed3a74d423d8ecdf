#pragma once
// Shortest paths on the edge graph with 3D edge lengths. Ties break towards the smaller vertex
// index, so paths are deterministic. Buffers are reused between queries and the search stops
// at the target, so one query on a 1M-face mesh stays interactive.
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/topology.h"

namespace bfree {

class EdgeGraph {
  public:
    explicit EdgeGraph(const Mesh& mesh);

    int num_vertices() const { return static_cast<int>(start_.size()) - 1; }

    // Vertices from source to target inclusive; empty when target is unreachable.
    // Throws InvalidInputError for indices out of range.
    std::vector<int> shortest_path(int source, int target) const;

    // Geodesic (edge-graph) distances from `sources` to every vertex (infinity if unreachable).
    std::vector<double> distances(const std::vector<int>& sources) const;

  private:
    std::vector<int> start_, neighbor_;  // CSR adjacency
    std::vector<double> length_;
    mutable std::vector<double> dist_;
    mutable std::vector<int> parent_, touched_;
};

// The concatenation of shortest paths v0 -> v1 -> ... -> vk. Throws InvalidInputError naming
// the pair when consecutive picks are not connected.
std::vector<int> path_through(const EdgeGraph& graph, const std::vector<int>& picks);

// Consecutive vertex pairs of each polyline as an edge list (duplicates removed, i < j).
EdgeList polyline_edges(const std::vector<std::vector<int>>& polylines);

}  // namespace bfree
