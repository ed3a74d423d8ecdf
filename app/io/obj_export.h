#pragma once
// OBJ with texture coordinates: `v` lines of the original mesh in its order, one `vt` per UV
// vertex, faces `f v/vt` (seams live in the vt indices).
#include <ostream>
#include <string>

#include "core/mesh/mesh.h"

namespace bfree {

// V #V by 3 (original), F #F by 3 into V, UV #U by 2, FUV #F by 3 into UV.
void write_uv_obj(std::ostream& out, const RowMatrix3d& V, const RowMatrix3i& F, const RowMatrix2d& UV,
                  const RowMatrix3i& FUV, const std::string& header);

// Same, written atomically to `path`; throws IoError.
void save_uv_obj(const std::string& path, const RowMatrix3d& V, const RowMatrix3i& F, const RowMatrix2d& UV,
                 const RowMatrix3i& FUV, const std::string& header);

}  // namespace bfree
