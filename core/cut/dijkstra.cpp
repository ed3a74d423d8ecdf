#include "core/cut/dijkstra.h"

#include <algorithm>
#include <cmath>
#include <queue>

#include "core/error.h"

namespace bfree {

EdgeGraph::EdgeGraph(const Mesh& mesh, double boundary_scale) : V_(mesh.V) {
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
    for (int e = 0; e < inc.E.rows(); ++e) {  // edges are sorted, so neighbours are too
        const int a = inc.E(e, 0), b = inc.E(e, 1);
        // (distance: norm() squares, and at 1e-170 every edge was 0 long: the cut ran out of memory)
        const double l = distance(mesh.V.row(a), mesh.V.row(b)) * (inc.face_count[e] == 1 ? boundary_scale : 1.0);
        neighbor_[fill[a]] = b;
        length_[fill[a]++] = l;
        neighbor_[fill[b]] = a;
        length_[fill[b]++] = l;
    }
    dist_.assign(n, INFINITY);
    parent_.assign(n, -1);
}

// Best-first search from `sources`; returns the first vertex popped with goal(v), or -1.
// dist_/parent_ hold the search tree afterwards (reset lazily through touched_).
template <typename Heuristic, typename IsGoal>
int EdgeGraph::search(const std::vector<int>& sources, Heuristic h, IsGoal goal) const {
    for (int v : touched_) {
        dist_[v] = INFINITY;
        parent_[v] = -1;
    }
    touched_.clear();
    using Item = std::pair<double, int>;  // (dist + heuristic, vertex): ties to the smaller index
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (int s : sources) {
        if (dist_[s] == 0.0) continue;
        dist_[s] = 0.0;
        touched_.push_back(s);
        queue.push({h(s), s});
    }
    while (!queue.empty()) {
        const auto [key, v] = queue.top();
        queue.pop();
        const double d = dist_[v];
        if (key > d + h(v)) continue;  // stale entry
        if (goal(v)) return v;
        for (int k = start_[v]; k < start_[v + 1]; ++k) {
            const int w = neighbor_[k];
            const double nd = d + length_[k];
            if (nd < dist_[w] || (nd == dist_[w] && v < parent_[w])) {
                if (std::isinf(dist_[w])) touched_.push_back(w);
                dist_[w] = nd;
                parent_[w] = v;
                queue.push({nd + h(w), w});
            }
        }
    }
    return -1;
}

std::vector<int> EdgeGraph::trace(int target) const {
    std::vector<int> path;
    for (int v = target; v != -1; v = parent_[v]) path.push_back(v);
    std::reverse(path.begin(), path.end());
    return path;
}

std::vector<int> EdgeGraph::shortest_path(int source, int target) const {
    const int n = num_vertices();
    for (int v : {source, target})
        if (v < 0 || v >= n)
            throw InvalidInputError("path: vertex " + std::to_string(v) + " out of range (mesh has " +
                                    std::to_string(n) + " vertices)");
    const Eigen::RowVector3d t = V_.row(target);
    const int hit = search({source}, [&](int v) { return (V_.row(v) - t).norm(); }, [&](int v) { return v == target; });
    return hit < 0 ? std::vector<int>{} : trace(hit);
}

std::vector<int> EdgeGraph::shortest_path_to_any(int source, const std::vector<char>& is_target) const {
    const int hit = search({source}, [](int) { return 0.0; }, [&](int v) { return is_target[v] != 0; });
    return hit < 0 ? std::vector<int>{} : trace(hit);
}

std::vector<double> EdgeGraph::distances(const std::vector<int>& sources) const {
    search(sources, [](int) { return 0.0; }, [](int) { return false; });
    return dist_;
}

std::vector<int> EdgeGraph::shortest_path_tree(int root, std::vector<double>* dist) const {
    search({root}, [](int) { return 0.0; }, [](int) { return false; });
    if (dist) *dist = dist_;
    return parent_;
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
