#pragma once
// The heatmaps' colours (METRICS.md), one table for everything that draws them: the viewer's
// panes and colorbars (app/render wraps these for GL) and the exports (baked glTF vertex
// colours, OBJ textures, layout PNGs), so an exported map looks like the pane it came from.
#include <array>

namespace bfree {

using Rgb = std::array<float, 3>;  // sRGB, each in [0,1]

// Sequential, for QC and angle error: matplotlib's viridis. t in [0,1], clamped; NaN as 1.
Rgb viridis(float t);
// Diverging, for log area: ColorBrewer's RdBu reversed, 0 blue (shrunk), 0.5 near white,
// 1 red (enlarged). t as above.
Rgb diverging(float t);

// Flipped faces: magenta, in no colormap, in every view, colour mode and export.
constexpr Rgb kFlipRgb{1.0f, 0.0f, 1.0f};
// Degenerate faces (zero UV area or non-finite UV): dark grey.
constexpr Rgb kDegenerateRgb{0.2f, 0.2f, 0.2f};

}  // namespace bfree
