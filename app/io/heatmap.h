#pragma once
// Distortion heatmaps as ../shared/METRICS.md prescribes them: conformal distortion on a
// sequential (viridis) map over [1, qc_p95], area distortion on a diverging blue-white-red
// map symmetric around 0 (log scale), flipped triangles in one distinct colour everywhere.
// Colours and ranges are the viewer's (colormap.h), so an export looks like its pane.
#include <optional>
#include <string>

#include "app/io/colormap.h"
#include "core/mesh/mesh.h"
#include "core/metrics/distortion.h"

namespace bfree {

enum class Heatmap { None, Qc, Area };

// "none", "qc", "area"
const char* heatmap_name(Heatmap heatmap);
std::optional<Heatmap> heatmap_from_name(const std::string& name);

inline const Eigen::Vector3d kFlippedColor(kFlipRgb[0], kFlipRgb[1], kFlipRgb[2]);
inline const Eigen::Vector3d kDegenerateColor(kDegenerateRgb[0], kDegenerateRgb[1], kDegenerateRgb[2]);

struct HeatmapScale {
    Heatmap kind = Heatmap::Qc;
    double lo = 1.0, hi = 2.0;  // value range mapped onto the colormap (clamped outside)
    const char* colormap() const { return kind == Heatmap::Area ? "blue-white-red" : "viridis"; }
    const char* quantity() const { return kind == Heatmap::Area ? "log area ratio" : "qc"; }
};

// The METRICS.md range of `kind` (not None) for a map with summary `summary`.
HeatmapScale heatmap_scale(Heatmap kind, const DistortionSummary& summary);

// sRGB colour of `value` on `scale`.
Eigen::Vector3d heat_color(const HeatmapScale& scale, double value);

// #F by 3 sRGB colour per face: flipped faces kFlippedColor, degenerate faces kDegenerateColor.
RowMatrix3d face_heat_colors(const FaceDistortion& d, const HeatmapScale& scale);

// #V by 3 sRGB colour per vertex of F (num_vertices rows): the colour of the 3D-area-weighted
// mean value of the vertex's non-degenerate faces; vertices of a flipped face get kFlippedColor
// so a single flip stays visible after interpolation.
RowMatrix3d vertex_heat_colors(const RowMatrix3i& F, int num_vertices, const FaceDistortion& d,
                               const HeatmapScale& scale);

// sRGB component in [0,1] to linear (glTF vertex colours are linear).
double srgb_to_linear(double c);

}  // namespace bfree
