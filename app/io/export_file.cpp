#include "app/io/export_file.h"

#include <filesystem>

#include "app/io/file_set.h"
#include "app/io/gltf_export.h"
#include "app/io/obj_mtl_export.h"
#include "core/error.h"

namespace bfree {

ExportFormat export_format_of(const std::string& path) {
    const std::string ext = lower_extension_of(path);
    if (ext == ".glb") return ExportFormat::Glb;
    if (ext == ".gltf") return ExportFormat::Gltf;
    if (ext == ".obj") {
        // `mtllib a b.mtl` names two files, "a" and "b.mtl" (OBJ separates names by spaces), so
        // the material and its checker would not load elsewhere.
        const std::string name = std::filesystem::path(path).filename().string();
        if (name.find_first_of(" \t") != std::string::npos)
            throw IoError(path + ": an .obj whose name has spaces cannot name its .mtl (OBJ's mtllib splits at "
                                 "spaces); choose a name without spaces, or .glb");
        return ExportFormat::Obj;
    }
    throw IoError(path + ": unknown output extension '" + ext + "' (expected .glb, .gltf or .obj)");
}

std::vector<std::string> export_file_paths(const std::string& path) {
    switch (export_format_of(path)) {
        case ExportFormat::Glb:
            return {path};
        case ExportFormat::Gltf:
            return {path, replace_extension(path, ".bin"), replace_extension(path, ".png")};
        default:
            return {path, replace_extension(path, ".mtl"), replace_extension(path, ".png")};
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
