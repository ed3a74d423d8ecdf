#pragma once
// glTF 2.0 export of a UV map: positions, normals, indices, TEXCOORD_0 = the map in [0,1]^2
// (aspect ratio kept; scale and offset in extras), vertices duplicated along seams only, a
// material whose base colour texture is a checkerboard PNG, optionally one TEXCOORD_n per stage
// and a distortion heatmap as COLOR_0, and _BFREE_VERTEX (below); metadata (options, per-stage
// metrics) in asset.extras. Checked with the Khronos validator in tests/gltf_test.cpp.
#include <string>

#include "app/io/export_input.h"

namespace bfree {

// The application-specific attribute (FLOAT SCALAR) holding each glTF vertex's vertex of the uncut
// mesh, written below 2^24 vertices, so read_gltf_mesh welds exactly the seam copies.
inline constexpr const char* kSourceVertexAttribute = "_BFREE_VERTEX";

// By extension of `path`: .glb writes one file with everything embedded; .gltf writes `path`
// plus <stem>.bin and <stem>.png beside it, all or none. Throws IoError naming the file that
// cannot be written or an unknown extension, InvalidInputError for bad options.
void export_gltf(const ExportInput& input, const ExportOptions& options, const std::string& path);

// The .glb file as bytes.
std::string glb_bytes(const ExportInput& input, const ExportOptions& options);

// What glTF's 32-bit float texture coordinates cost maps[0]: empty when the stored coordinates
// have no more flipped, degenerate or crossing faces than the map, else a sentence saying how
// many (a map squeezed to 1e-10 of a face's area rounds to zero: bull's repaired map gains 5
// degenerate faces). OBJ writes the full precision.
std::string gltf_precision_note(const ExportInput& input);

}  // namespace bfree
