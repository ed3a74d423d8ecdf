#pragma once
// What the stages need from the disk alone, computed once per mesh: its boundary (with the face
// beside each boundary edge), the assembly pattern every stage's operator shares, and the 3D cot
// Laplacian of stages 0 and 1. The Pipeline keeps one per mesh (measured at
// 1.25M faces: the boundary was found 9 times and the cot Laplacian assembled twice per run,
// 1.3 s in all); the stage functions given a plain Mesh build a temporary one.
#include <vector>

#include "core/mesh/mesh.h"
#include "core/ops/stiffness.h"
#include "core/param/boundary.h"

namespace bfree {

class DiskGeometry {
  public:
    // Keeps a reference: `mesh` must outlive this. Throws TopologyError when it has no boundary.
    explicit DiskGeometry(const Mesh& mesh);
    DiskGeometry(const DiskGeometry&) = delete;
    DiskGeometry& operator=(const DiskGeometry&) = delete;

    const Mesh& mesh() const { return *mesh_; }
    const Boundary& boundary() const { return boundary_; }
    const std::vector<int>& outer_loop() const { return boundary_.loops[boundary_.outer]; }
    // Vertex pinned by the boundary-free stages: the first vertex of the outer loop, so that the
    // pinned system contains stage 0's interior block (its factor can then serve stage 0 too).
    int pinned_vertex() const { return outer_loop()[0]; }
    const AssemblyPattern& pattern() const { return pattern_; }
    // #V by #V. Its blocks are not kept: recomputing them takes 0.04 s at 1.25M faces, keeping
    // them 90 MB.
    const SparseMatrix& cot_laplacian() const { return cot_laplacian_; }

  private:
    const Mesh* mesh_;
    Boundary boundary_;
    AssemblyPattern pattern_;
    SparseMatrix cot_laplacian_;
};

}  // namespace bfree
