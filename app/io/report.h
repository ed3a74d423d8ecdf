#pragma once
// JSON forms of bfree's results (the `--json` and `--report` outputs).
#include <nlohmann/json.hpp>

#include "core/mesh/validate.h"
#include "core/metrics/distortion.h"
#include "core/pipeline/pipeline.h"
#include "core/repair/repair.h"

namespace bfree {

nlohmann::json to_json(const MeshReport& report);
nlohmann::json to_json(const DistortionSummary& summary);
nlohmann::json to_json(const PipelineParams& params);
// {"name", "state", "seconds", "solve": {...}, "metrics": {...}, "diagnostics": [...]}
nlohmann::json stage_json(const Pipeline& pipeline, Stage stage);

const char* holes_name(Holes h);
const char* weights_name(Weights w);
const char* tensor_name(Tensor t);
const char* spacing_name(Spacing s);
const char* whole_chart_goal_name(WholeChartGoal g);

}  // namespace bfree
