#pragma once
// The checkerboard that makes a UV map visible in any viewer: squares stay square where the map
// is conformal, and change size where it distorts area.
#include "app/io/image.h"

namespace bfree {

// Light and dark squares, light at the top-left corner. Chosen so a baked heatmap (COLOR_0,
// multiplied with the texture) stays readable on both.
inline const Eigen::Vector3d kCheckerLight(0.94, 0.94, 0.94);
inline const Eigen::Vector3d kCheckerDark(0.50, 0.50, 0.50);

// size by size pixels with `checkers` squares along each side. Throws InvalidInputError unless
// 1 <= checkers <= size.
RgbImage checker_texture(int size, int checkers);

}  // namespace bfree
