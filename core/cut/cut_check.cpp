#include "core/cut/cut_check.h"

#include "core/cut/cut_mesh.h"
#include "core/mesh/topology.h"

namespace bfree {

CutCheck check_cut(const Mesh& mesh, const EdgeList& edges) {
    CutCheck c;
    c.cut_edges = static_cast<int>(edges.rows());
    c.after = inspect(cut_along_edges(mesh, edges).mesh);
    const MeshReport& r = c.after;
    c.is_disk = r.is_disk();
    c.pieces = count_face_components(mesh.F, mesh.num_vertices());
    const size_t loops_before = boundary_loops(mesh.F, mesh.num_vertices()).size();
    if (c.is_disk && loops_before > 0 && r.boundary_loops.size() > loops_before && edges.rows() > 0) {
        c.message = "cut does not touch the boundary and leaves an interior slit (" + r.topology() + ")";
    } else if (c.is_disk && r.boundary_loops.size() == 2) {
        c.message = r.topology() + ": its map collapses unless the hole is joined to the outer loop or filled";
    } else if (c.is_disk) {
        c.message = r.topology();
    } else if (c.pieces > 1) {
        // The pieces were there before any cut: no cut can join them. Counted on the mesh as
        // read (the cut's seam copies would pass for a soup's coincident vertices).
        c.message = edges.rows() == 0 ? r.pieces_text() : inspect(mesh).pieces_text();
    } else if (r.components > 1) {
        c.message = "cut separates the mesh into " + std::to_string(r.components) + " pieces";
    } else if (!r.is_manifold()) {
        c.message = "mesh is non-manifold";
    } else if (r.boundary_loops.empty()) {
        c.message = edges.rows() == 0 ? "closed genus " + std::to_string(r.genus) + ": draw a cut"
                                      : "cut does not open the mesh yet: a path needs two or more edges";
    } else if (r.genus > 0) {
        c.message = "still genus " + std::to_string(r.genus) + ": add a cut through " +
                    (r.genus == 1 ? "the handle" : "each handle") + " (or cut it automatically)";
    }
    return c;
}

}  // namespace bfree
