#pragma once
// A picture of the flat map, drawn on the CPU so it works without a display: faces filled (with
// the heatmap when one is asked for), edges thin, boundary thick, flipped faces magenta.
#include <string>

#include "app/io/export_input.h"
#include "app/io/image.h"

namespace bfree {

// size by size pixels of map `input.maps[0]` in its unit square (v up), heatmap per `heatmap`.
RgbImage layout_image(const ExportInput& input, int size, Heatmap heatmap);

// Writes layout_image as PNG atomically; throws IoError naming `path`.
void export_layout_png(const ExportInput& input, const ExportOptions& options, const std::string& path);

}  // namespace bfree
