#include "app/render/screenshot.h"

#include <algorithm>
#include <vector>

#include <stb/stb_image_write.h>

#include "app/render/gl.h"

namespace bfree::render {

std::string save_back_buffer_png(const std::string& path, int x, int y, int w, int h) {
    if (w <= 0 || h <= 0) return path + ": empty screenshot area";
    std::vector<unsigned char> pixels(size_t(w) * h * 3), flipped(pixels.size());
    glFinish();
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, w, h, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
    // GL rows run bottom-up, PNG rows top-down.
    const size_t row = size_t(w) * 3;
    for (int r = 0; r < h; ++r)
        std::copy_n(pixels.data() + size_t(h - 1 - r) * row, row, flipped.data() + size_t(r) * row);
    if (!stbi_write_png(path.c_str(), w, h, 3, flipped.data(), int(row))) return path + ": cannot write PNG";
    return "";
}

}  // namespace bfree::render
