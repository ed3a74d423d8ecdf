#include "core/mesh/topology.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace bfree {
namespace {

struct UnionFind {
    std::vector<int> parent;
    explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    }
    void unite(int a, int b) {
        a = find(a);
        b = find(b);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
};

struct HalfEdge {
    int from, to, face, corner;  // corner = index of `from` in its face
};

std::vector<HalfEdge> half_edges(const RowMatrix3i& F) {
    std::vector<HalfEdge> h;
    h.reserve(3 * F.rows());
    for (int f = 0; f < F.rows(); ++f)
        for (int k = 0; k < 3; ++k) h.push_back({F(f, k), F(f, (k + 1) % 3), f, k});
    return h;
}

std::int64_t undirected_key(int i, int j, std::int64_t n) {
    return i < j ? i * n + j : j * n + i;
}

}  // namespace

EdgeIncidence edge_incidence(const RowMatrix3i& F) {
    std::int64_t n = F.size() ? std::int64_t(F.maxCoeff()) + 1 : 1;
    std::vector<std::pair<std::int64_t, int>> keys;  // (undirected key, +1 if i<j else -1)
    keys.reserve(3 * F.rows());
    for (const HalfEdge& h : half_edges(F))
        keys.push_back({undirected_key(h.from, h.to, n), h.from < h.to ? 1 : -1});
    std::sort(keys.begin(), keys.end());
    EdgeIncidence out;
    std::vector<std::pair<int, int>> edges;
    for (size_t a = 0; a < keys.size();) {
        size_t b = a;
        int forward = 0;
        while (b < keys.size() && keys[b].first == keys[a].first) forward += keys[b++].second > 0;
        int count = static_cast<int>(b - a);
        int backward = count - forward;
        edges.push_back({int(keys[a].first / n), int(keys[a].first % n)});
        out.face_count.push_back(count);
        out.same_winding.push_back(std::max(0, forward - 1) + std::max(0, backward - 1));
        a = b;
    }
    out.E.resize(edges.size(), 2);
    for (size_t e = 0; e < edges.size(); ++e) out.E.row(e) << edges[e].first, edges[e].second;
    return out;
}

int find_edge(const EdgeList& E, int i, int j) {
    if (i > j) std::swap(i, j);
    int lo = 0, hi = static_cast<int>(E.rows());
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        if (E(mid, 0) < i || (E(mid, 0) == i && E(mid, 1) < j))
            lo = mid + 1;
        else
            hi = mid;
    }
    return (lo < E.rows() && E(lo, 0) == i && E(lo, 1) == j) ? lo : -1;
}

std::vector<std::vector<int>> boundary_loops(const RowMatrix3i& F, int num_vertices) {
    std::vector<HalfEdge> h = half_edges(F);
    std::int64_t n = std::max(num_vertices, 1);
    std::vector<std::int64_t> directed(h.size());
    for (size_t k = 0; k < h.size(); ++k) directed[k] = h[k].from * n + h[k].to;
    std::vector<std::int64_t> sorted = directed;
    std::sort(sorted.begin(), sorted.end());
    // Outgoing boundary half-edges per vertex, in CSR form.
    std::vector<int> boundary;
    for (size_t k = 0; k < h.size(); ++k)
        if (!std::binary_search(sorted.begin(), sorted.end(), h[k].to * n + h[k].from))
            boundary.push_back(static_cast<int>(k));
    std::vector<int> start(num_vertices + 1, 0);
    for (int k : boundary) ++start[h[k].from + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<int> out_edges(boundary.size());
    std::vector<int> fill = start;
    for (int k : boundary) out_edges[fill[h[k].from]++] = k;
    std::vector<char> used(h.size(), 0);
    std::vector<int> next_slot(start.begin(), start.end() - 1);

    std::vector<std::vector<int>> loops;
    for (int first : boundary) {
        if (used[first]) continue;
        std::vector<int> loop;
        int k = first;
        while (k >= 0 && !used[k]) {
            used[k] = 1;
            loop.push_back(h[k].from);
            int v = h[k].to;
            k = -1;
            while (next_slot[v] < start[v + 1]) {
                int cand = out_edges[next_slot[v]++];
                if (!used[cand]) {
                    k = cand;
                    break;
                }
            }
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

double loop_length(const RowMatrix3d& V, const std::vector<int>& loop) {
    double length = 0.0;
    for (size_t k = 0; k < loop.size(); ++k)
        length += (V.row(loop[(k + 1) % loop.size()]) - V.row(loop[k])).norm();
    return length;
}

Components face_components(const RowMatrix3i& F, int num_vertices) {
    UnionFind uf(num_vertices);
    for (int f = 0; f < F.rows(); ++f) {
        uf.unite(F(f, 0), F(f, 1));
        uf.unite(F(f, 0), F(f, 2));
    }
    Components c;
    c.face_label.resize(F.rows());
    std::vector<int> label(num_vertices, -1);
    for (int f = 0; f < F.rows(); ++f) {
        int root = uf.find(F(f, 0));
        if (label[root] < 0) label[root] = c.count++;
        c.face_label[f] = label[root];
    }
    return c;
}

CornerVertices split_along_edges(const RowMatrix3i& F, int num_vertices,
                                 const EdgeIncidence& incidence,
                                 const std::vector<char>& is_cut) {
    // Corners c = 3 f + k. Join the corners of the two faces of every manifold, consistently
    // wound, uncut edge at both of its endpoints.
    std::int64_t n = std::max(num_vertices, 1);
    std::vector<std::pair<std::int64_t, int>> directed;  // (from*n+to, corner of `from`)
    directed.reserve(3 * F.rows());
    for (const HalfEdge& h : half_edges(F))
        directed.push_back({h.from * n + h.to, 3 * h.face + h.corner});
    std::sort(directed.begin(), directed.end());
    auto corner_of = [&](int from, int to) {
        auto it = std::lower_bound(directed.begin(), directed.end(),
                                   std::make_pair(from * n + to, -1));
        return (it != directed.end() && it->first == from * n + to) ? it->second : -1;
    };
    UnionFind uf(static_cast<int>(3 * F.rows()));
    for (int e = 0; e < incidence.E.rows(); ++e) {
        if (incidence.face_count[e] != 2 || incidence.same_winding[e] != 0 || is_cut[e]) continue;
        int i = incidence.E(e, 0), j = incidence.E(e, 1);
        int ci = corner_of(i, j), cj = corner_of(j, i);  // face A has i->j, face B has j->i
        if (ci < 0 || cj < 0) continue;
        int fa = ci / 3, fb = cj / 3;
        int a_j = 3 * fa + (ci % 3 + 1) % 3;  // corner of j in face A
        int b_i = 3 * fb + (cj % 3 + 1) % 3;  // corner of i in face B
        uf.unite(ci, b_i);
        uf.unite(a_j, cj);
    }
    // Roots are the smallest corner of their class, so (origin, root) orders classes.
    const int corners = static_cast<int>(3 * F.rows());
    std::vector<std::pair<int, int>> classes;
    for (int c = 0; c < corners; ++c)
        if (uf.find(c) == c) classes.push_back({F(c / 3, c % 3), c});
    std::sort(classes.begin(), classes.end());
    std::vector<int> id(corners, -1);
    CornerVertices out;
    for (const auto& [origin, root] : classes) {
        id[root] = static_cast<int>(out.origin.size());
        out.origin.push_back(origin);
    }
    out.corner_vertex.resize(F.rows(), 3);
    for (int c = 0; c < corners; ++c) out.corner_vertex(c / 3, c % 3) = id[uf.find(c)];
    return out;
}

}  // namespace bfree
