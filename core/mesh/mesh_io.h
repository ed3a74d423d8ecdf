#pragma once
// Reading triangle meshes: OBJ, OFF (OFF/COFF/NOFF/CNOFF/4OFF headers, comments, colours),
// PLY (ascii, binary little/big endian) and STL (ascii, binary; vertices welded exactly).
// Polygons are triangulated (triangulate_polygon.h) and counted. Throws IoError naming the file, the line
// (where there is one) and the problem.
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/file_origin.h"
#include "core/mesh/mesh.h"

namespace bfree {

struct MeshFile {
    Mesh mesh;
    int polygons_triangulated = 0;  // faces with more than three corners, split into triangles
    std::vector<std::string> notes; // non-fatal findings (ignored elements, ...)
    FileOrigin origin;              // each triangle's face and line in the file, for messages
    // OBJ only: texture coordinates when every face has them.
    RowMatrix2d UV;   // #UV by 2
    RowMatrix3i FUV;  // #F by 3 indices into UV (empty when the file has no complete `vt` set)
};

// Reads `path`, choosing the format by extension (case-insensitive: .obj .off .ply .stl).
MeshFile read_mesh(const std::string& path);

// Same for text already in memory; `name` is used in messages and for the extension.
MeshFile read_mesh_from_string(const std::string& name, const std::string& content);

// The extension of `path` in lower case, with its dot (".off" of "A.OFF"); empty without one.
std::string lower_extension(const std::string& path);

// `text` in lower case (ASCII letters; other bytes as they are).
std::string lowered(std::string_view text);

// Whether read_mesh knows the extension of `path`.
bool is_mesh_extension(const std::string& path);

// `text` without a leading UTF-8 byte order mark (Windows editors write one): every text format
// bfree reads skips it (mesh files, cut files, viewer scripts).
std::string_view without_bom(std::string_view text);

}  // namespace bfree
