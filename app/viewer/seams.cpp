#include "app/viewer/seams.h"

#include <algorithm>

#include "core/cut/edge_chains.h"

namespace bfree::viewer {

uint64_t SeamChains::key(int i, int j) {
    if (i > j) std::swap(i, j);
    return (uint64_t(uint32_t(i)) << 32) | uint32_t(j);
}

SeamChains::SeamChains(const EdgeList& edges, int num_vertices) : edges_(edges) {
    EdgeChains c = edge_chains(edges, num_vertices);
    chain_ = std::move(c.chain);
    polylines_ = std::move(c.polylines);
    for (int e = 0; e < edges.rows(); ++e) index_[key(edges(e, 0), edges(e, 1))] = e;
}

int SeamChains::chain_of(int i, int j) const {
    const auto it = index_.find(key(i, j));
    return it == index_.end() ? -1 : chain_[it->second];
}

}  // namespace bfree::viewer
