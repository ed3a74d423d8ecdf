#pragma once
// Colormaps of the heatmaps (METRICS.md): sequential viridis-like for conformal and angle
// distortion, diverging blue-white-red for log area (centred at 0). Colours are computed on the
// CPU per face, so the colorbar and the surface use literally the same function.
#include <glm/glm.hpp>

namespace bfree::render {

enum class Colormap { Viridis, Diverging };

// Flipped faces: magenta, in every view and every colour mode (documented in the README).
constexpr glm::vec3 kFlipColor(1.0f, 0.0f, 1.0f);
// Degenerate faces (zero UV area or non-finite UV): dark grey.
constexpr glm::vec3 kDegenerateColor(0.2f, 0.2f, 0.2f);

// t in [0,1] (clamped).
glm::vec3 viridis(float t);
// t in [0,1] (clamped): 0 blue (shrunk), 0.5 white, 1 red (enlarged).
glm::vec3 diverging(float t);
glm::vec3 colormap(Colormap map, float t);

// Distinct colours for seams (cut chains), none yellow (boundary loops) or magenta (flips);
// index wraps around.
glm::vec3 seam_color(int index);

}  // namespace bfree::render
