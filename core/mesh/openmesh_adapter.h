#pragma once
// Conversion to OpenMesh's half-edge mesh. OpenMesh only prints when add_face fails
// ("complex edge", "patch re-linking failed"); here every failure is caught and returned.
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <vector>

#include "core/mesh/mesh.h"

namespace bfree {

struct OpenMeshTraits : public OpenMesh::DefaultTraits {
    typedef OpenMesh::Vec3d Point;
    typedef OpenMesh::Vec3d Normal;
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<OpenMeshTraits>;

struct OpenMeshConversion {
    TriMesh mesh;
    std::vector<int> rejected_faces;  // input faces add_face refused (non-manifold configurations)
};

OpenMeshConversion to_openmesh(const Mesh& mesh);

}  // namespace bfree
