#pragma once
// Colormaps of the heatmaps (METRICS.md; the tables are app/io/colormap.h, shared with the
// exports): sequential viridis for conformal and angle distortion, diverging blue-white-red for
// log area (centred at 0). Colours are computed on the CPU per face, so the colorbar and the
// surface use literally the same function.
#include <glm/glm.hpp>

#include "app/io/colormap.h"

namespace bfree::render {

enum class Colormap { Viridis, Diverging };

constexpr glm::vec3 kFlipColor(kFlipRgb[0], kFlipRgb[1], kFlipRgb[2]);
constexpr glm::vec3 kDegenerateColor(kDegenerateRgb[0], kDegenerateRgb[1], kDegenerateRgb[2]);

// t in [0,1] (clamped).
glm::vec3 viridis(float t);
// t in [0,1] (clamped): 0 blue (shrunk), 0.5 white, 1 red (enlarged).
glm::vec3 diverging(float t);
glm::vec3 colormap(Colormap map, float t);

// Distinct colours for seams (cut chains), none yellow (boundary loops) or magenta (flips);
// index wraps around.
glm::vec3 seam_color(int index);

}  // namespace bfree::render
