#include "core/cut/auto_cut.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "core/cut/cut_check.h"
#include "core/cut/cut_mesh.h"
#include "core/cut/edge_chains.h"
#include "core/error.h"
#include "core/param/boundary.h"

namespace bfree {
namespace {

int farthest(const std::vector<double>& dist) {
    int best = 0;
    for (int i = 1; i < int(dist.size()); ++i)
        if (std::isfinite(dist[i]) && (!std::isfinite(dist[best]) || dist[i] > dist[best])) best = i;
    return best;
}

std::vector<char> boundary_mask(const Mesh& mesh) {
    std::vector<char> on(mesh.num_vertices(), 0);
    for (const auto& loop : boundary_loops(mesh.F, mesh.num_vertices()))
        for (int v : loop) on[v] = 1;
    return on;
}

EdgeList concat(const EdgeList& a, const EdgeList& b) {
    EdgeList all(a.rows() + b.rows(), 2);
    all << a, b;
    std::vector<std::vector<int>> lines;
    for (int k = 0; k < all.rows(); ++k) lines.push_back({all(k, 0), all(k, 1)});
    return polyline_edges(lines);  // sorts and removes duplicates
}

struct DisjointSets {
    std::vector<int> p;
    explicit DisjointSets(int n) : p(n) { std::iota(p.begin(), p.end(), 0); }
    int find(int x) { return p[x] == x ? x : p[x] = find(p[x]); }
    bool unite(int a, int b) {
        a = find(a), b = find(b);
        if (a == b) return false;
        p[a] = b;
        return true;
    }
};

// Paths joining every non-outer loop of `mesh` to the outer loop (or to earlier joins).
std::vector<std::vector<int>> join_loops(const Mesh& mesh) {
    const Boundary b = find_boundary(mesh);
    const EdgeGraph graph(mesh);
    std::vector<char> reached(mesh.num_vertices(), 0);
    for (int v : b.loops[b.outer]) reached[v] = 1;
    std::vector<std::vector<int>> paths;
    // Nearest loops first keeps the joins short.
    std::vector<int> order;
    for (int k = 0; k < int(b.loops.size()); ++k)
        if (k != b.outer) order.push_back(k);
    const std::vector<double> d = graph.distances(b.loops[b.outer]);
    std::sort(order.begin(), order.end(), [&](int x, int y) { return d[b.loops[x][0]] < d[b.loops[y][0]]; });
    for (int k : order) {
        std::vector<int> best;
        for (int v : b.loops[k]) {  // the loop vertex closest to what is reached
            std::vector<int> p = graph.shortest_path_to_any(v, reached);
            auto length = [&](const std::vector<int>& q) {
                double s = 0;
                for (size_t i = 0; i + 1 < q.size(); ++i) s += distance(mesh.V.row(q[i]), mesh.V.row(q[i + 1]));
                return s;
            };
            if (!p.empty() && (best.empty() || length(p) < length(best))) best = p;
        }
        if (best.empty()) throw TopologyError("automatic cut: a boundary loop is not connected to the outer one");
        for (int v : best) reached[v] = 1;
        for (int v : b.loops[k]) reached[v] = 1;
        paths.push_back(best);
    }
    return paths;
}

// The extremity rule shared by genus 0's landmarks and genus > 0's branches: an extremity is
// one at least this share of the diameter estimate from what is chosen, and at most this many.
constexpr double kFarShare = 0.4;
constexpr int kMaxExtremities = 12;

// Graph diameter estimate: the distance from the vertex farthest from vertex 0 to its own farthest.
double diameter_estimate(const EdgeGraph& graph) {
    const std::vector<double> d = graph.distances({farthest(graph.distances({0}))});
    return d[farthest(d)];
}

}  // namespace

std::vector<std::vector<int>> extremity_branches(const Mesh& mesh, const EdgeList& cut, int count) {
    const EdgeGraph graph(mesh);
    const double diameter = diameter_estimate(graph);
    std::vector<char> in_cut = boundary_mask(mesh);  // a boundary loop opens the surface as a cut does
    for (int k = 0; k < cut.rows(); ++k) in_cut[cut(k, 0)] = in_cut[cut(k, 1)] = 1;
    std::vector<int> sources;
    for (int v = 0; v < mesh.num_vertices(); ++v)
        if (in_cut[v]) sources.push_back(v);
    std::vector<std::vector<int>> branches;
    while (!sources.empty() && int(branches.size()) < (count > 0 ? count : kMaxExtremities)) {
        const std::vector<double> d = graph.distances(sources);
        const int v = farthest(d);
        if (count == 0 && !(d[v] >= kFarShare * diameter)) break;
        std::vector<int> path = graph.shortest_path_to_any(v, in_cut);
        if (path.size() < 2) break;
        for (int u : path)
            if (!in_cut[u]) in_cut[u] = 1, sources.push_back(u);
        branches.push_back(std::move(path));
    }
    return branches;
}

int default_landmark_count(const Mesh& mesh) {
    const EdgeGraph graph(mesh);
    std::vector<int> chosen{farthest(graph.distances({0}))};
    std::vector<double> d = graph.distances(chosen);
    const double diameter = d[farthest(d)];
    while (int(chosen.size()) < kMaxExtremities) {
        const int next = farthest(d);
        if (chosen.size() >= 2 && d[next] < kFarShare * diameter) break;
        chosen.push_back(next);
        d = graph.distances(chosen);
    }
    return static_cast<int>(chosen.size());
}

AutoCut landmark_tree_cut(const Mesh& mesh, int k) {
    if (k < 2 || k > mesh.num_vertices())
        throw InvalidInputError("landmark cut: need 2 <= landmarks <= vertices, got " + std::to_string(k));
    const EdgeGraph graph(mesh);
    AutoCut cut;
    cut.landmarks.push_back(farthest(graph.distances({0})));
    while (int(cut.landmarks.size()) < k) cut.landmarks.push_back(farthest(graph.distances(cut.landmarks)));
    std::vector<char> in_tree(mesh.num_vertices(), 0);
    in_tree[cut.landmarks[0]] = 1;
    for (int i = 1; i < k; ++i) {
        std::vector<int> path = graph.shortest_path_to_any(cut.landmarks[i], in_tree);
        if (path.empty()) throw InvalidInputError("landmark cut: landmarks lie in different components");
        for (int v : path) in_tree[v] = 1;
        cut.paths.push_back(std::move(path));
    }
    cut.edges = polyline_edges(cut.paths);
    cut.method = "tree of shortest paths joining " + std::to_string(k) + " landmarks";
    return cut;
}

EdgeList prune_dangling(const Mesh& mesh, const EdgeList& edges, bool keep_boundary_ends) {
    const std::vector<char> on_boundary =
        keep_boundary_ends ? boundary_mask(mesh) : std::vector<char>(mesh.num_vertices(), 0);
    std::vector<std::vector<int>> incident(mesh.num_vertices());
    for (int e = 0; e < edges.rows(); ++e)
        for (int c = 0; c < 2; ++c) incident[edges(e, c)].push_back(e);
    std::vector<char> removed(edges.rows(), 0);
    std::vector<int> degree(mesh.num_vertices(), 0), queue;
    for (int v = 0; v < mesh.num_vertices(); ++v) {
        degree[v] = static_cast<int>(incident[v].size());
        if (degree[v] == 1 && !on_boundary[v]) queue.push_back(v);
    }
    while (!queue.empty()) {
        const int v = queue.back();
        queue.pop_back();
        if (degree[v] != 1) continue;
        for (int e : incident[v]) {
            if (removed[e]) continue;
            removed[e] = 1;
            for (int c = 0; c < 2; ++c) {
                const int w = edges(e, c);
                if (--degree[w] == 1 && !on_boundary[w]) queue.push_back(w);
            }
        }
    }
    std::vector<std::vector<int>> kept;
    for (int e = 0; e < edges.rows(); ++e)
        if (!removed[e]) kept.push_back({edges(e, 0), edges(e, 1)});
    return polyline_edges(kept);
}

EdgeList handle_cut(const Mesh& mesh) {
    // Tree-cotree on the surface with boundary: the shortest-path tree runs along each boundary
    // loop (boundary edges nearly free), so all but one edge of every loop are tree edges; the
    // dual cotree spans the faces through interior edges; exactly 2g interior edges are left,
    // each closing one generator loop through the tree.
    const EdgeGraph graph(mesh, 1e-9);
    std::vector<double> dist;
    const std::vector<int> parent = graph.shortest_path_tree(0, &dist);
    const EdgeIncidence inc = edge_incidence(mesh.F);
    std::vector<std::array<int, 2>> faces_of(inc.E.rows(), {-1, -1});
    for (int f = 0; f < mesh.num_faces(); ++f)
        for (int c = 0; c < 3; ++c) {
            const int e = find_edge(inc.E, mesh.F(f, c), mesh.F(f, (c + 1) % 3));
            faces_of[e][faces_of[e][0] < 0 ? 0 : 1] = f;
        }
    auto in_tree = [&](int e) { return parent[inc.E(e, 0)] == inc.E(e, 1) || parent[inc.E(e, 1)] == inc.E(e, 0); };
    auto loop_length = [&](int e) {
        return dist[inc.E(e, 0)] + dist[inc.E(e, 1)] + distance(mesh.V.row(inc.E(e, 0)), mesh.V.row(inc.E(e, 1)));
    };
    std::vector<int> order;  // interior non-tree edges, longest loop first (maximum spanning cotree)
    for (int e = 0; e < inc.E.rows(); ++e)
        if (!in_tree(e) && inc.face_count[e] == 2) order.push_back(e);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return loop_length(a) > loop_length(b); });
    DisjointSets dual(mesh.num_faces());
    std::vector<std::vector<int>> loops;
    for (int e : order) {
        if (dual.unite(faces_of[e][0], faces_of[e][1])) continue;  // a cotree edge
        std::vector<int> loop;                                      // generator: u -> root -> v
        for (int v = inc.E(e, 0); v != -1; v = parent[v]) loop.push_back(v);
        std::reverse(loop.begin(), loop.end());
        for (int v = inc.E(e, 1); v != -1; v = parent[v]) loop.push_back(v);
        loops.push_back(loop);
    }
    // Cutting only the loops keeps holes as holes; where a loop touches a hole boundary twice
    // that can split the surface, and the branches joining the holes are kept instead.
    const EdgeList all = polyline_edges(loops);
    const EdgeList loops_only = prune_dangling(mesh, all, false);
    if (check_cut(mesh, loops_only).is_disk) return loops_only;
    return prune_dangling(mesh, all, true);
}

AutoCut auto_cut(const Mesh& mesh, const AutoCutOptions& options) {
    if (options.landmarks == 1 || options.landmarks < 0)
        throw InvalidInputError("automatic cut: landmarks must be 0 (automatic) or at least 2");
    const MeshReport r = inspect(mesh);
    if (!r.is_manifold()) throw TopologyError("automatic cut: mesh is non-manifold");
    if (r.components != 1)
        throw TopologyError("automatic cut: " + r.pieces_text());
    AutoCut cut;
    std::vector<std::string> steps;
    if (r.boundary_loops.empty() && r.genus == 0) {
        cut = landmark_tree_cut(mesh, options.landmarks ? options.landmarks : default_landmark_count(mesh));
        steps.push_back(cut.method);
    } else if (r.genus > 0) {
        cut.edges = handle_cut(mesh);
        // As runs between branch points, not one path per edge (elephant-with-holes: 236 edges, 15 runs).
        cut.paths = edge_chains(cut.edges, mesh.num_vertices()).polylines;
        steps.push_back("tree-cotree cut through " + std::to_string(r.genus) + (r.genus == 1 ? " handle" : " handles"));
        // The loops alone leave long protrusions uncut, and stage 0 squeezes them (METHOD.md's
        // first failure mode): femur's fixed-qh area_log_abs_mean 4.10 -> 0.55 with branches.
        const std::vector<std::vector<int>> branches = extremity_branches(mesh, cut.edges, options.landmarks);
        if (!branches.empty()) {
            cut.paths.insert(cut.paths.end(), branches.begin(), branches.end());
            cut.edges = concat(cut.edges, polyline_edges(branches));
            steps.push_back(std::to_string(branches.size()) + (branches.size() == 1 ? " branch" : " branches") +
                            " out to far extremities");
        }
    }
    const CutMesh opened = cut_along_edges(mesh, cut.edges);
    const int loops = static_cast<int>(inspect(opened.mesh).boundary_loops.size());
    if (loops > 1 && (options.cut_holes || loops == 2)) {
        std::vector<std::vector<int>> joins;
        for (const auto& path : join_loops(opened.mesh)) {
            std::vector<int> original;
            for (int v : path) original.push_back(opened.to_original[v]);
            joins.push_back(original);
        }
        cut.paths.insert(cut.paths.end(), joins.begin(), joins.end());
        cut.edges = concat(cut.edges, polyline_edges(joins));
        steps.push_back("joined " + std::to_string(loops - 1) + (loops == 2 ? " inner loop" : " inner loops") +
                        " to the outer one");
    }
    cut.method = steps.empty() ? "no cut needed" : steps[0];
    for (size_t i = 1; i < steps.size(); ++i) cut.method += ", then " + steps[i];
    const CutCheck check = check_cut(mesh, cut.edges);
    // (Two landmarks joined by one edge open nothing: a tetrahedron's farthest pair.)
    if (!check.is_disk)
        throw TopologyError("automatic cut (" + cut.method + ") did not make a disk: " + check.message +
                            (options.landmarks ? "; try more landmarks" : ""));
    return cut;
}

}  // namespace bfree
