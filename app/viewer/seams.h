#pragma once
// Seam chains (core/cut/edge_chains.h), one colour per chain, so each seam's two sides in the UV
// layout can be drawn in the colour of the seam on the surface.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/mesh/topology.h"

namespace bfree::viewer {

class SeamChains {
  public:
    SeamChains() = default;
    SeamChains(const EdgeList& edges, int num_vertices);
    // Chain of the original edge (i, j) in any order, or -1 when it is not a cut edge.
    int chain_of(int i, int j) const;
    int count() const { return int(polylines_.size()); }
    const EdgeList& edges() const { return edges_; }
    int edge_chain(int e) const { return chain_[e]; }
    // Each chain as a vertex sequence (closed chains repeat their first vertex).
    const std::vector<std::vector<int>>& polylines() const { return polylines_; }

  private:
    static uint64_t key(int i, int j);
    EdgeList edges_ = EdgeList(0, 2);
    std::vector<int> chain_;
    std::unordered_map<uint64_t, int> index_;
    std::vector<std::vector<int>> polylines_;
};

}  // namespace bfree::viewer
