#pragma once
// The cut a map made elsewhere, or an exported bfree map, was cut along: its texture seams.
#include "core/cut/cut_check.h"
#include "core/mesh/topology.h"

namespace bfree {

// The edges of `mesh` whose two faces give an endpoint different texture coordinates (FUV, #F by
// 3 indices into the file's texture coordinates), #S by 2.
EdgeList uv_seam_edges(const Mesh& mesh, const RowMatrix3i& FUV);

// The seams as the mesh's cut, where they make it a disk: on a mesh that is no disk (an export of
// a closed mesh), or on a holed disk whose seams join holes to the outer loop (an export with its
// holes cut open); a slit seam of a disk is no cut. Empty (0 rows) otherwise, or when FUV has not
// one row per face.
EdgeList seam_cut(const Mesh& mesh, const RowMatrix3i& FUV);

}  // namespace bfree
