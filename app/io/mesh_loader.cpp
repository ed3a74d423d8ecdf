#include "app/io/mesh_loader.h"

#include "app/io/file_set.h"
#include "app/io/gltf_import.h"
#include "core/error.h"
#include "core/mesh/mesh_io.h"

namespace bfree {

MeshFile load_mesh_file(const std::string& path) {
    if (is_gltf_extension(path)) return read_gltf_mesh(path);
    if (!is_mesh_extension(path))
        throw IoError(path + ": unknown mesh extension '" + lower_extension(path) +
                      "' (expected .obj, .off, .ply, .stl, .gltf or .glb)");
    return read_mesh(path);
}

bool is_loadable_mesh(const std::string& path) { return is_gltf_extension(path) || is_mesh_extension(path); }

}  // namespace bfree
