#pragma once
// Combinatorial queries on an indexed triangle list: edges, boundary loops, components, fans.
#include <vector>

#include "core/mesh/mesh.h"

namespace bfree {

using EdgeList = Eigen::Matrix<int, Eigen::Dynamic, 2>;  // #E by 2, each row (i, j) with i < j

struct EdgeIncidence {
    EdgeList E;                    // #E by 2 unique undirected edges, sorted
    std::vector<int> face_count;   // #E faces using each edge
    std::vector<int> same_winding; // #E pairs of faces that traverse the edge in the same direction
};

// Unique undirected edges of F with their face counts. O(#F log #F).
EdgeIncidence edge_incidence(const RowMatrix3i& F);

// Index of edge (i, j) in a sorted EdgeList, or -1.
int find_edge(const EdgeList& E, int i, int j);

// Boundary loops: chains of half-edges that have no opposite, in face-orientation order
// (counter-clockwise around the outer boundary of a counter-clockwise disk). Robust to
// non-manifold input (every boundary half-edge lands in exactly one chain).
// `faces`, when given, receives per loop the face owning each edge loop[i] -> loop[i+1].
std::vector<std::vector<int>> boundary_loops(const RowMatrix3i& F, int num_vertices,
                                             std::vector<std::vector<int>>* faces = nullptr);

// 3D length of a closed vertex loop.
double loop_length(const RowMatrix3d& V, const std::vector<int>& loop);

// How many pieces the faces form (faces sharing a vertex are connected).
int count_face_components(const RowMatrix3i& F, int num_vertices);

// Splits every vertex into its fans: the corners around a vertex stay one vertex while their
// faces are joined through manifold, consistently wound edges that are not cut.
// New vertices are numbered in the order of their original vertex (ties: first corner), so
// with no cut and no unreferenced or non-manifold vertex the numbering is the identity.
struct CornerVertices {
    RowMatrix3i corner_vertex;  // #F by 3 new vertex ids
    std::vector<int> origin;    // #new: original vertex of each new vertex
};
// is_cut: one flag per row of incidence.E (1 = cut, 0 = joined).
CornerVertices split_along_edges(const RowMatrix3i& F, int num_vertices,
                                 const EdgeIncidence& incidence, const std::vector<char>& is_cut);

}  // namespace bfree
