#include "core/param/hole_fill.h"

namespace bfree {

FilledMesh fill_holes(const Mesh& mesh, const Boundary& boundary) {
    FilledMesh out;
    out.original_vertices = mesh.num_vertices();
    int extra_v = 0, extra_f = 0;
    for (int k = 0; k < int(boundary.loops.size()); ++k)
        if (k != boundary.outer) {
            ++extra_v;
            extra_f += static_cast<int>(boundary.loops[k].size());
        }
    out.mesh.V.resize(mesh.num_vertices() + extra_v, 3);
    out.mesh.V.topRows(mesh.num_vertices()) = mesh.V;
    out.mesh.F.resize(mesh.num_faces() + extra_f, 3);
    out.mesh.F.topRows(mesh.num_faces()) = mesh.F;
    int v = mesh.num_vertices(), f = mesh.num_faces();
    for (int k = 0; k < int(boundary.loops.size()); ++k) {
        if (k == boundary.outer) continue;
        const std::vector<int>& loop = boundary.loops[k];
        Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
        for (int i : loop) centre += mesh.V.row(i);
        out.mesh.V.row(v) = centre / double(loop.size());
        for (const Eigen::RowVector3i& t : hole_fan(loop, v)) out.mesh.F.row(f++) = t;
        ++v;
    }
    return out;
}

std::vector<Eigen::RowVector3i> hole_fan(const std::vector<int>& loop, int centre) {
    std::vector<Eigen::RowVector3i> fan;
    for (size_t j = 0; j < loop.size(); ++j) fan.emplace_back(loop[(j + 1) % loop.size()], loop[j], centre);
    return fan;
}

}  // namespace bfree
