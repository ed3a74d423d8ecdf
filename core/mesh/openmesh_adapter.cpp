#include "core/mesh/openmesh_adapter.h"

#include <OpenMesh/Core/System/omstream.hh>

namespace bfree {

OpenMeshConversion to_openmesh(const Mesh& mesh) {
    OpenMeshConversion out;
    std::vector<TriMesh::VertexHandle> handles(mesh.num_vertices());
    for (int i = 0; i < mesh.num_vertices(); ++i)
        handles[i] = out.mesh.add_vertex(TriMesh::Point(mesh.V(i, 0), mesh.V(i, 1), mesh.V(i, 2)));
    // Silence OpenMesh's own error stream; failures are returned instead.
    const bool was_enabled = omerr().is_enabled();
    omerr().disable();
    for (int f = 0; f < mesh.num_faces(); ++f) {
        const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
        TriMesh::FaceHandle fh;
        if (a != b && b != c && a != c) fh = out.mesh.add_face(handles[a], handles[b], handles[c]);
        if (!fh.is_valid()) out.rejected_faces.push_back(f);
    }
    if (was_enabled) omerr().enable();
    return out;
}

}  // namespace bfree
