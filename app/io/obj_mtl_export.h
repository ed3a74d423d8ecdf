#pragma once
// Textured OBJ: `v` lines of the mesh as read in its order (with an sRGB vertex colour when a
// heatmap is baked), `vn` per `v`, one `vt` per cut-mesh vertex, the map moved into [0,1]^2 with
// its aspect kept (as glTF's TEXCOORD_0; a comment line gives the map's own units back; seams
// live in the vt indices), faces `f v/vt/vn`, and `mtllib`/`usemtl` naming a material whose
// `map_Kd` is the checker PNG.
#include <string>

#include "app/io/export_input.h"

namespace bfree {

// Writes `path` (.obj) with <stem>.mtl and <stem>.png beside it, all or none. Throws IoError
// naming the file that cannot be written, InvalidInputError for bad options.
void export_obj(const ExportInput& input, const ExportOptions& options, const std::string& path);

// The .mtl or .png beside OUT.obj, spaces in its name as '_' ("a b.obj" -> "a_b.mtl"): OBJ's
// mtllib line splits names at spaces, so "mtllib a b.mtl" would name two files.
std::string obj_side_file(const std::string& obj_path, const std::string& ext);

// The three files' contents; mtl_name and png_name are the names the OBJ and MTL refer to.
struct ObjFiles {
    std::string obj, mtl, png;
};
ObjFiles obj_files(const ExportInput& input, const ExportOptions& options, const std::string& mtl_name,
                   const std::string& png_name);

}  // namespace bfree
