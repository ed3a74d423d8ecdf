#include "core/cut/edge_chains.h"

#include <unordered_map>

namespace bfree {
namespace {

// Each chain's label, walking from every unlabelled edge through vertices of degree 2 both ways.
std::vector<int> label_chains(const EdgeList& edges, const std::vector<std::vector<int>>& incident, int& count) {
    std::vector<int> chain(static_cast<size_t>(edges.rows()), -1);
    for (int start = 0; start < edges.rows(); ++start) {
        if (chain[start] >= 0) continue;
        const int label = count++;
        chain[start] = label;
        for (int side = 0; side < 2; ++side) {
            int e = start, v = edges(start, side);
            while (incident[v].size() == 2) {
                const int next = incident[v][0] == e ? incident[v][1] : incident[v][0];
                if (chain[next] >= 0) break;
                chain[next] = label;
                v = edges(next, 0) == v ? edges(next, 1) : edges(next, 0);
                e = next;
            }
        }
    }
    return chain;
}

// One chain's vertices in order, walked from an end (a vertex used once) where it has one.
std::vector<int> ordered(const EdgeList& edges, const std::vector<int>& members) {
    std::unordered_map<int, std::vector<int>> at;
    for (int e : members) {
        at[edges(e, 0)].push_back(e);
        at[edges(e, 1)].push_back(e);
    }
    int v = edges(members[0], 0);
    for (const auto& [vertex, es] : at)
        if (es.size() == 1) v = vertex;
    std::unordered_map<int, char> used;
    std::vector<int> line{v};
    for (bool moved = true; moved;) {
        moved = false;
        for (int e : at[v]) {
            if (used[e]) continue;
            used[e] = 1;
            v = edges(e, 0) == v ? edges(e, 1) : edges(e, 0);
            line.push_back(v);
            moved = true;
            break;
        }
    }
    return line;
}

}  // namespace

EdgeChains edge_chains(const EdgeList& edges, int num_vertices) {
    std::vector<std::vector<int>> incident(static_cast<size_t>(num_vertices));
    for (int e = 0; e < edges.rows(); ++e) {
        incident[edges(e, 0)].push_back(e);
        incident[edges(e, 1)].push_back(e);
    }
    int count = 0;
    EdgeChains c;
    c.chain = label_chains(edges, incident, count);
    std::vector<std::vector<int>> members(static_cast<size_t>(count));
    for (int e = 0; e < edges.rows(); ++e) members[c.chain[e]].push_back(e);
    for (const std::vector<int>& m : members) c.polylines.push_back(ordered(edges, m));
    return c;
}

}  // namespace bfree
