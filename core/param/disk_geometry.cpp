#include "core/param/disk_geometry.h"

namespace bfree {

DiskGeometry::DiskGeometry(const Mesh& mesh)
    : mesh_(&mesh),
      boundary_(find_boundary(mesh)),
      pattern_(mesh.F, mesh.num_vertices()),
      cot_laplacian_(pattern_.assemble(cot_stiffness_blocks(mesh))) {}

}  // namespace bfree
