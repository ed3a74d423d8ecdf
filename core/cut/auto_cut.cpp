#include "core/cut/auto_cut.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace bfree {
namespace {

int farthest(const std::vector<double>& dist) {
    int best = 0;
    for (int i = 1; i < int(dist.size()); ++i)
        if (std::isfinite(dist[i]) && (!std::isfinite(dist[best]) || dist[i] > dist[best])) best = i;
    return best;
}

}  // namespace

AutoCut landmark_tree_cut(const Mesh& mesh, int k) {
    if (k < 2 || k > mesh.num_vertices())
        throw InvalidInputError("landmark_tree_cut: need 2 <= landmarks <= vertices, got " + std::to_string(k));
    const EdgeGraph graph(mesh);
    AutoCut cut;
    cut.landmarks.push_back(farthest(graph.distances({0})));
    while (int(cut.landmarks.size()) < k) cut.landmarks.push_back(farthest(graph.distances(cut.landmarks)));
    std::vector<int> tree{cut.landmarks[0]};
    for (int i = 1; i < k; ++i) {
        // The tree vertex closest to landmark i, then the path between them.
        const std::vector<double> dist = graph.distances({cut.landmarks[i]});
        const int target = *std::min_element(tree.begin(), tree.end(), [&](int a, int b) { return dist[a] < dist[b]; });
        std::vector<int> path = graph.shortest_path(cut.landmarks[i], target);
        if (path.empty()) throw InvalidInputError("landmark_tree_cut: landmarks lie in different components");
        tree.insert(tree.end(), path.begin(), path.end());
        cut.paths.push_back(std::move(path));
    }
    cut.edges = polyline_edges(cut.paths);
    return cut;
}

}  // namespace bfree
