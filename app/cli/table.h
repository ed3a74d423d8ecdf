#pragma once
// Plain-text tables for stdout.
#include <string>
#include <vector>

#include "core/mesh/validate.h"
#include "core/pipeline/pipeline.h"

namespace bfree::cli {

// Right-aligned columns under a header row.
std::string format_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

// stage, seconds, flipped, qc_mean, area_log_abs_mean, angle_err_mean_deg, boundary_self_intersections
std::string stage_table(const Pipeline& pipeline);

// The human-readable form of `bfree info`.
std::string info_text(const std::string& name, const MeshReport& report);

}  // namespace bfree::cli
