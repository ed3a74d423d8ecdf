#pragma once
// Heatmap values, ranges and colours per METRICS.md: QC in [1, qc_p95], log area symmetric
// around 0, angle error in degrees in [0, p95]; flipped faces always in render::kFlipColor.
#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/io/heatmap.h"
#include "app/render/colormap.h"
#include "app/viewer/document.h"
#include "app/viewer/view_state.h"

namespace bfree::viewer {

constexpr int kNumColorModes = 4;

struct HeatmapRanges {
    // [mode][stage] automatic range of each stage (Checker entries unused).
    std::array<std::array<ValueRange, kNumStages>, kNumColorModes> automatic;
    std::array<ValueRange, kNumStages> qc_log;  // [1, qc_max], log: ViewState::qc_log
};

HeatmapRanges compute_ranges(const Document& doc);
// One value per face: QC, log area, or the mean corner angle error in degrees.
std::vector<float> face_values(const FaceDistortion& d, ColorMode mode);
// The range a pane showing `stage` uses: manual, locked across the visible panes, or its own;
// QC's log one where view.qc_log.
ValueRange shown_range(const ViewState& view, const HeatmapRanges& ranges, Stage stage);
// The stage's own automatic range in the scale shown (its p95, or QC's max on the log scale).
ValueRange own_range(const ViewState& view, const HeatmapRanges& ranges, Stage stage);
render::Colormap colormap_of(ColorMode mode);
// Position of v in the colorbar, in [0,1] (by log v where range.log).
float colorbar_position(float v, const ValueRange& range);
// What the colorbar says: "QC = s1/s2", "log area ratio UV/3D", "angle error (deg)"; ", log
// scale" added where the range is.
std::string quantity_label(ColorMode mode, const ValueRange& range = {});
// The powers of ten strictly inside a log range, for its ticks.
std::vector<float> decade_ticks(const ValueRange& range);
// RGBA per face for the GPU (alpha 1: forced colour, also drawn in checker mode).
std::vector<glm::vec4> face_rgba(const Document& doc, Stage stage, ColorMode mode, const ValueRange& range);

}  // namespace bfree::viewer

namespace bfree::viewer {

// The paper's Fig. 6: per-face area ratio and angle ratio along the face sequence, averaged in
// `buckets` consecutive runs of faces so a 1M-face mesh still plots as a readable curve.
struct FaceSequenceCurves {
    std::array<std::vector<float>, kNumStages> area_ratio, angle_ratio;  // empty: stage not done
};
FaceSequenceCurves face_sequence_curves(const Document& doc, int buckets);

}  // namespace bfree::viewer
