#pragma once
// Per-face distortion of every exported map as CSV, for plotting elsewhere: one row per face and
// stage, columns
//   face,stage,qc,log_area,angle_err_deg_0,angle_err_deg_1,angle_err_deg_2,flipped,degenerate
// (METRICS.md definitions; angle_err_deg_k at the face's k-th corner), maps[0] (the exported
// stage) first. Values that are not finite, and a degenerate face's qc and log_area, are left empty.
#include <ostream>
#include <string>

#include "app/io/export_input.h"

namespace bfree {

void write_face_csv(std::ostream& out, const ExportInput& input);

// Atomically; throws IoError naming `path`.
void export_face_csv(const ExportInput& input, const std::string& path);

}  // namespace bfree
