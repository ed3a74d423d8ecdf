#pragma once
// The one place that decides how a mesh file is read: glTF/GLB through app/io/gltf_import
// (tinygltf), every other format through core's read_mesh, which stays free of file-format
// libraries.
#include <string>

#include "core/mesh/mesh_io.h"

namespace bfree {

// Throws IoError naming the file (unknown extensions list every format bfree reads).
MeshFile load_mesh_file(const std::string& path);

// Whether load_mesh_file reads `path`, by its extension: .obj .off .ply .stl .gltf .glb.
bool is_loadable_mesh(const std::string& path);

}  // namespace bfree
