#pragma once
// PNG screenshots of the back buffer: call after drawing and before swapping.
#include <string>

namespace bfree::render {

// Reads the rectangle (x, y from the bottom-left, w by h pixels) of the back buffer and writes
// it as PNG. Returns an empty string on success, else the error message.
std::string save_back_buffer_png(const std::string& path, int x, int y, int w, int h);

}  // namespace bfree::render
