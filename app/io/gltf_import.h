#pragma once
// Reading triangle meshes from glTF 2.0 (.gltf with its external or embedded buffers, .glb) with
// tinygltf: every triangle primitive of the default scene (node transforms applied) merged into
// one mesh, TEXCOORD_0 kept so maps made elsewhere can be measured. Core's read_mesh does not
// know glTF on purpose: core stays free of file-format libraries (app/io/mesh_loader.h joins the
// two).
#include <string>
#include <vector>

#include "core/mesh/mesh_io.h"

namespace bfree {

struct GltfMesh {
    RowMatrix3d V;                   // #N by 3 positions of the glTF vertices (seam copies stay separate)
    RowMatrix3i F;                   // #T by 3 into V, counter-clockwise as glTF prescribes
    RowMatrix2d UV;                  // #N by 2 TEXCOORD_0 with v up (1 - t); empty when a primitive has none
    // #N vertex of the uncut mesh per glTF vertex (bfree's own _BFREE_VERTEX, gltf_export.h);
    // empty unless the file is one primitive that has it, holding whole numbers in [0, #N).
    std::vector<int> source_vertex;
    int primitives = 0;              // triangle primitives merged
    std::vector<std::string> notes;  // non-fatal findings: merging, ignored primitives, ...
};

// Throws IoError naming `path` and the problem: missing or unreadable file, invalid glTF, a
// missing external .bin, sparse accessors, Draco (KHR_draco_mesh_compression) or other
// required extensions, indices out of range, no triangles at all (lines or points only).
GltfMesh read_gltf(const std::string& path);

// The files a .gltf names beside itself (buffers' and images' URIs, data: URIs left out), as
// paths next to it; empty for a .glb or a file that is no readable JSON. An export must not
// overwrite them: `-o out.gltf` writes out.bin.
std::vector<std::string> gltf_external_files(const std::string& path);

// read_gltf as a MeshFile: glTF's seam copies welded back into one vertex (by source_vertex where
// the file has it and each id has one position, else every vertex at identical positions),
// TEXCOORD_0 becomes UV with FUV the glTF indices.
MeshFile read_gltf_mesh(const std::string& path);

// .gltf or .glb, case-insensitive.
bool is_gltf_extension(const std::string& path);

}  // namespace bfree
