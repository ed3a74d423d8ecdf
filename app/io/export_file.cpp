#include "app/io/export_file.h"

#include <filesystem>

#include "app/io/file_set.h"
#include "app/io/gltf_export.h"
#include "app/io/obj_mtl_export.h"
#include "core/error.h"
#include "core/mesh/mesh_io.h"

namespace bfree {

ExportFormat export_format_of(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw IoError(path + ": is a directory; give a file name (.glb, .gltf or .obj)");
    const std::string ext = lower_extension(path);
    if (ext == ".glb") return ExportFormat::Glb;
    if (ext == ".gltf") return ExportFormat::Gltf;
    if (ext == ".obj") return ExportFormat::Obj;
    throw IoError(path + ": unknown output extension '" + ext + "' (expected .glb, .gltf or .obj)");
}

std::vector<std::string> export_file_paths(const std::string& path) {
    switch (export_format_of(path)) {
        case ExportFormat::Glb:
            return {path};
        case ExportFormat::Gltf:
            return {path, replace_extension(path, ".bin"), replace_extension(path, ".png")};
        default:
            return {path, obj_side_file(path, ".mtl"), obj_side_file(path, ".png")};
    }
}

void export_file(const ExportInput& input, const ExportOptions& options, const std::string& path) {
    if (export_format_of(path) == ExportFormat::Obj)
        export_obj(input, options, path);
    else
        export_gltf(input, options, path);
}

std::string export_precision_note(const ExportInput& input, const std::string& path) {
    return export_format_of(path) == ExportFormat::Obj ? "" : gltf_precision_note(input);
}

}  // namespace bfree
