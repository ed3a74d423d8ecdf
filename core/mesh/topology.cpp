#include "core/mesh/topology.h"

#include "core/parallel.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <tuple>
#include <utility>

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

// Half-edges c = 3 f + k (from F(f,k) to F(f,k+1)) bucketed by their start vertex (a counting
// sort), each bucket sorted by target, so a lookup is a binary search: a scan had cost the
// degree, and a 400K-triangle fan (one vertex of degree 400K) took minutes.
struct Outgoing {
    std::vector<int> start, corner, target;  // target[k]: where corner[k]'s half-edge goes
    const RowMatrix3i* F;
    Outgoing(const RowMatrix3i& faces, int n)
        : start(n + 1, 0), corner(3 * faces.rows()), target(3 * faces.rows()), F(&faces) {
        for (int c = 0; c < int(corner.size()); ++c) ++start[faces(c / 3, c % 3) + 1];
        for (int v = 0; v < n; ++v) start[v + 1] += start[v];
        std::vector<int> fill(start.begin(), start.end() - 1);
        for (int f = 0; f < faces.rows(); ++f)
            for (int k = 0; k < 3; ++k) {
                const int slot = fill[faces(f, k)]++;
                corner[slot] = 3 * f + k;
                target[slot] = faces(f, (k + 1) % 3);
            }
        std::vector<std::pair<int, int>> run;
        for (int v = 0; v < n; ++v) {
            if (start[v + 1] - start[v] < 2) continue;
            run.clear();
            for (int k = start[v]; k < start[v + 1]; ++k) run.emplace_back(target[k], corner[k]);
            std::sort(run.begin(), run.end());  // by target, then corner: the first match as before
            for (int k = start[v]; k < start[v + 1]; ++k) std::tie(target[k], corner[k]) = run[k - start[v]];
        }
    }
    int to(int c) const { return (*F)(c / 3, (c % 3 + 1) % 3); }
    // The first corner of `from` (in face order) whose half-edge goes to `target`, or -1.
    int find(int from, int to_vertex) const {
        const auto first = target.begin() + start[from], last = target.begin() + start[from + 1];
        const auto it = std::lower_bound(first, last, to_vertex);
        return it != last && *it == to_vertex ? corner[it - target.begin()] : -1;
    }
};

int vertex_count(const RowMatrix3i& F) { return F.size() ? F.maxCoeff() + 1 : 0; }

}  // namespace

EdgeIncidence edge_incidence(const RowMatrix3i& F) {
    // Bucket half-edges by their smaller endpoint (counting sort), then sort each small bucket.
    // A key packs the larger endpoint with the direction, so buckets sort as plain integers.
    const int n = vertex_count(F), m = static_cast<int>(F.rows());
    std::vector<int> start(n + 1, 0);
    for (int f = 0; f < m; ++f)
        for (int k = 0; k < 3; ++k) ++start[std::min(F(f, k), F(f, (k + 1) % 3)) + 1];
    for (int v = 0; v < n; ++v) start[v + 1] += start[v];
    std::vector<int64_t> key(start[n]);  // 2 * larger endpoint + (1 if min -> max)
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < m; ++f)
        for (int k = 0; k < 3; ++k) {
            const int a = F(f, k), b = F(f, (k + 1) % 3);
            key[fill[std::min(a, b)]++] = 2 * int64_t(std::max(a, b)) + (a < b ? 1 : 0);
        }
    EdgeIncidence out;
    std::vector<int> first, second;
    const size_t guess = size_t(start[n]) / 2 + 16;  // manifold: each edge twice
    for (std::vector<int>* v : {&first, &second, &out.face_count, &out.same_winding}) v->reserve(guess);
    for (int v = 0; v < n; ++v) {
        const auto lo = key.begin() + start[v], hi = key.begin() + start[v + 1];
        std::sort(lo, hi);
        for (auto a = lo; a != hi;) {
            auto b = a;
            int forward = 0;
            while (b != hi && (*b >> 1) == (*a >> 1)) forward += int(*b++ & 1);
            const int count = int(b - a), backward = count - forward;
            first.push_back(v);
            second.push_back(int(*a >> 1));
            out.face_count.push_back(count);
            out.same_winding.push_back(std::max(0, forward - 1) + std::max(0, backward - 1));
            a = b;
        }
    }
    out.E.resize(first.size(), 2);
    for (size_t e = 0; e < first.size(); ++e) out.E.row(e) << first[e], second[e];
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

std::vector<std::vector<int>> boundary_loops(const RowMatrix3i& F, int num_vertices,
                                             std::vector<std::vector<int>>* faces) {
    const Outgoing out(F, num_vertices);
    // A boundary half-edge has no opposite; per vertex keep its outgoing boundary half-edges.
    const int corners = 3 * static_cast<int>(F.rows());
    std::vector<char> is_boundary(corners, 0), used(corners, 0);
#pragma omp parallel for schedule(static) if (F.rows() >= kParallelMinFaces)
    for (int c = 0; c < corners; ++c) is_boundary[c] = out.find(out.to(c), F(c / 3, c % 3)) < 0;
    // Each vertex's boundary half-edges in corner order, with a cursor past the used ones: the
    // walk had scanned all of a vertex's half-edges at each step (a "book" of 100K faces on one
    // edge: 17 s).
    std::vector<int> boundary, from_start(num_vertices + 1, 0);
    for (int c = 0; c < corners; ++c)
        if (is_boundary[c]) {
            boundary.push_back(c);
            ++from_start[F(c / 3, c % 3) + 1];
        }
    for (int v = 0; v < num_vertices; ++v) from_start[v + 1] += from_start[v];
    std::vector<int> by_vertex(boundary.size()), cursor(from_start.begin(), from_start.end() - 1);
    for (int c : boundary) by_vertex[cursor[F(c / 3, c % 3)]++] = c;
    std::copy(from_start.begin(), from_start.end() - 1, cursor.begin());
    std::vector<std::vector<int>> loops;
    for (int first : boundary) {
        if (used[first]) continue;
        std::vector<int> loop, owners;
        for (int c = first; c >= 0 && !used[c];) {
            used[c] = 1;
            loop.push_back(F(c / 3, c % 3));
            owners.push_back(c / 3);
            const int v = out.to(c);
            while (cursor[v] < from_start[v + 1] && used[by_vertex[cursor[v]]]) ++cursor[v];
            c = cursor[v] < from_start[v + 1] ? by_vertex[cursor[v]] : -1;
        }
        loops.push_back(std::move(loop));
        if (faces) faces->push_back(std::move(owners));
    }
    return loops;
}

double loop_length(const RowMatrix3d& V, const std::vector<int>& loop) {
    double length = 0.0;
    for (size_t k = 0; k < loop.size(); ++k)
        length += distance(V.row(loop[k]), V.row(loop[(k + 1) % loop.size()]));
    return length;
}

int count_face_components(const RowMatrix3i& F, int num_vertices) {
    UnionFind uf(num_vertices);
    for (int f = 0; f < F.rows(); ++f) {
        uf.unite(F(f, 0), F(f, 1));
        uf.unite(F(f, 0), F(f, 2));
    }
    std::vector<char> root(num_vertices, 0);
    int count = 0;
    for (int f = 0; f < F.rows(); ++f) {
        const int r = uf.find(F(f, 0));
        count += !root[r];
        root[r] = 1;
    }
    return count;
}

CornerVertices split_along_edges(const RowMatrix3i& F, int num_vertices,
                                 const EdgeIncidence& incidence,
                                 const std::vector<char>& is_cut) {
    // Corners c = 3 f + k. Join the corners of the two faces of every manifold, consistently
    // wound, uncut edge at both of its endpoints.
    const Outgoing outgoing(F, num_vertices);
    auto corner_of = [&](int from, int to) { return outgoing.find(from, to); };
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
