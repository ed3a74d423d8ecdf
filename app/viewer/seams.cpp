#include "app/viewer/seams.h"

#include <algorithm>

namespace bfree::viewer {

uint64_t SeamChains::key(int i, int j) {
    if (i > j) std::swap(i, j);
    return (uint64_t(uint32_t(i)) << 32) | uint32_t(j);
}

SeamChains::SeamChains(const EdgeList& edges, int num_vertices) : edges_(edges), chain_(edges.rows(), -1) {
    std::vector<std::vector<int>> incident(num_vertices);
    for (int e = 0; e < edges.rows(); ++e) {
        index_[key(edges(e, 0), edges(e, 1))] = e;
        incident[edges(e, 0)].push_back(e);
        incident[edges(e, 1)].push_back(e);
    }
    // Walk from every unlabelled edge through vertices of degree 2 in both directions.
    for (int start = 0; start < edges.rows(); ++start) {
        if (chain_[start] >= 0) continue;
        const int label = count_++;
        chain_[start] = label;
        for (int side = 0; side < 2; ++side) {
            int e = start, v = edges(start, side);
            while (incident[v].size() == 2) {
                const int next = incident[v][0] == e ? incident[v][1] : incident[v][0];
                if (chain_[next] >= 0) break;
                chain_[next] = label;
                v = edges(next, 0) == v ? edges(next, 1) : edges(next, 0);
                e = next;
            }
        }
    }
}

std::vector<std::vector<int>> SeamChains::polylines() const {
    std::vector<std::vector<int>> out(count_);
    std::vector<std::vector<int>> edges_of(count_);
    for (int e = 0; e < edges_.rows(); ++e) edges_of[chain_[e]].push_back(e);
    for (int c = 0; c < count_; ++c) {
        // Order the chain's edges by walking from an end (a vertex used once), if there is one.
        std::unordered_map<int, std::vector<int>> at;
        for (int e : edges_of[c]) {
            at[edges_(e, 0)].push_back(e);
            at[edges_(e, 1)].push_back(e);
        }
        int v = edges_(edges_of[c][0], 0);
        for (const auto& [vertex, es] : at)
            if (es.size() == 1) v = vertex;
        std::vector<char> used(edges_.rows(), 0);
        out[c].push_back(v);
        for (bool moved = true; moved;) {
            moved = false;
            for (int e : at[v]) {
                if (used[e]) continue;
                used[e] = 1;
                v = edges_(e, 0) == v ? edges_(e, 1) : edges_(e, 0);
                out[c].push_back(v);
                moved = true;
                break;
            }
        }
    }
    return out;
}

int SeamChains::chain_of(int i, int j) const {
    const auto it = index_.find(key(i, j));
    return it == index_.end() ? -1 : chain_[it->second];
}

}  // namespace bfree::viewer
