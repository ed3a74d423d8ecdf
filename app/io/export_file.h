#pragma once
// One entry point for every textured mesh format, chosen by the output's extension, for the
// CLI's `-o` and the viewer's Export panel.
#include <string>
#include <vector>

#include "app/io/export_input.h"

namespace bfree {

enum class ExportFormat { Glb, Gltf, Obj };

// By extension (case-insensitive). Throws IoError "PATH: unknown output extension '.x'
// (expected .glb, .gltf or .obj)".
ExportFormat export_format_of(const std::string& path);

// Every file export_file(…, path) writes: path itself first, then .bin/.png (glTF) or .mtl/.png
// (OBJ) beside it; .glb is one file. Throws like export_format_of.
std::vector<std::string> export_file_paths(const std::string& path);

// export_gltf or export_obj by extension; see there. Writes all of a format's files or none.
void export_file(const ExportInput& input, const ExportOptions& options, const std::string& path);

// For the user, after export_file(…, path): what the format's precision did to the map (glTF:
// gltf_precision_note), empty when nothing.
std::string export_precision_note(const ExportInput& input, const std::string& path);

}  // namespace bfree
