#include "core/cut/dijkstra.h"

#include <algorithm>
#include <cmath>
#include <queue>

#include "core/error.h"

namespace bfree {

EdgeGraph::EdgeGraph(const Mesh& mesh) {
    const EdgeIncidence inc = edge_incidence(mesh.F);
    const int n = mesh.num_vertices();
    start_.assign(n + 1, 0);
    for (int e = 0; e < inc.E.rows(); ++e) {
        ++start_[inc.E(e, 0) + 1];
        ++start_[inc.E(e, 1) + 1];
    }
    for (int i = 0; i < n; ++i) start_[i + 1] += start_[i];
    neighbor_.resize(start_[n]);
    length_.resize(start_[n]);
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (int e = 0; e < inc.E.rows(); ++e) {
        const int a = inc.E(e, 0), b = inc.E(e, 1);
        const double l = (mesh.V.row(a) - mesh.V.row(b)).norm();
        neighbor_[fill[a]] = b;
        length_[fill[a]++] = l;
        neighbor_[fill[b]] = a;
        length_[fill[b]++] = l;
    }
    dist_.assign(n, INFINITY);
    parent_.assign(n, -1);
}

std::vector<int> EdgeGraph::shortest_path(int source, int target) const {
    const int n = num_vertices();
    if (source < 0 || source >= n || target < 0 || target >= n)
        throw InvalidInputError("shortest_path: vertex " + std::to_string(source < 0 || source >= n ? source : target) +
                                " out of range (mesh has " + std::to_string(n) + " vertices)");
    for (int v : touched_) {
        dist_[v] = INFINITY;
        parent_[v] = -1;
    }
    touched_.clear();
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    dist_[source] = 0.0;
    touched_.push_back(source);
    queue.push({0.0, source});
    while (!queue.empty()) {
        const auto [d, v] = queue.top();
        queue.pop();
        if (d > dist_[v]) continue;
        if (v == target) break;
        for (int k = start_[v]; k < start_[v + 1]; ++k) {
            const int w = neighbor_[k];
            const double nd = d + length_[k];
            if (nd < dist_[w] || (nd == dist_[w] && v < parent_[w])) {
                if (std::isinf(dist_[w])) touched_.push_back(w);
                dist_[w] = nd;
                parent_[w] = v;
                queue.push({nd, w});
            }
        }
    }
    std::vector<int> path;
    if (std::isinf(dist_[target])) return path;
    for (int v = target; v != -1; v = parent_[v]) path.push_back(v);
    std::reverse(path.begin(), path.end());
    return path;
}

std::vector<double> EdgeGraph::distances(const std::vector<int>& sources) const {
    std::vector<double> dist(num_vertices(), INFINITY);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (int s : sources) {
        dist[s] = 0.0;
        queue.push({0.0, s});
    }
    while (!queue.empty()) {
        const auto [d, v] = queue.top();
        queue.pop();
        if (d > dist[v]) continue;
        for (int k = start_[v]; k < start_[v + 1]; ++k)
            if (d + length_[k] < dist[neighbor_[k]]) {
                dist[neighbor_[k]] = d + length_[k];
                queue.push({dist[neighbor_[k]], neighbor_[k]});
            }
    }
    return dist;
}

std::vector<int> path_through(const EdgeGraph& graph, const std::vector<int>& picks) {
    std::vector<int> path;
    if (picks.size() == 1) {
        graph.shortest_path(picks[0], picks[0]);  // range check
        return {picks[0]};
    }
    for (size_t k = 0; k + 1 < picks.size(); ++k) {
        std::vector<int> piece = graph.shortest_path(picks[k], picks[k + 1]);
        if (piece.empty())
            throw InvalidInputError("path_through: no path from vertex " + std::to_string(picks[k]) + " to vertex " +
                                    std::to_string(picks[k + 1]) + " (different components)");
        path.insert(path.end(), piece.begin() + (path.empty() ? 0 : 1), piece.end());
    }
    return path;
}

EdgeList polyline_edges(const std::vector<std::vector<int>>& polylines) {
    std::vector<std::pair<int, int>> pairs;
    for (const auto& line : polylines)
        for (size_t k = 0; k + 1 < line.size(); ++k)
            pairs.push_back({std::min(line[k], line[k + 1]), std::max(line[k], line[k + 1])});
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    EdgeList E(pairs.size(), 2);
    for (size_t k = 0; k < pairs.size(); ++k) E.row(k) << pairs[k].first, pairs[k].second;
    return E;
}

}  // namespace bfree
