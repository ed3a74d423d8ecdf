#include "app/io/image.h"

#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace bfree {

namespace {

unsigned char to_byte(double c) { return static_cast<unsigned char>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0)); }

void append_bytes(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
}

}  // namespace

RgbImage::RgbImage(int w, int h, const Eigen::Vector3d& fill) : width(w), height(h), pixels(size_t(w) * h * 3) {
    for (size_t i = 0; i < pixels.size(); i += 3)
        for (int c = 0; c < 3; ++c) pixels[i + c] = to_byte(fill[c]);
}

void RgbImage::set(int x, int y, const Eigen::Vector3d& rgb) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    unsigned char* p = &pixels[(size_t(y) * width + x) * 3];
    for (int c = 0; c < 3; ++c) p[c] = to_byte(rgb[c]);
}

void RgbImage::blend(int x, int y, const Eigen::Vector3d& rgb, double alpha) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    set(x, y, (1.0 - alpha) * get(x, y) + alpha * rgb);
}

Eigen::Vector3d RgbImage::get(int x, int y) const {
    const unsigned char* p = &pixels[(size_t(y) * width + x) * 3];
    return Eigen::Vector3d(p[0], p[1], p[2]) / 255.0;
}

std::string encode_png(const RgbImage& image) {
    std::string bytes;
    if (image.width <= 0 || image.height <= 0 ||
        !stbi_write_png_to_func(append_bytes, &bytes, image.width, image.height, 3, image.pixels.data(),
                                image.width * 3))
        throw IoError("encode_png: cannot encode a " + std::to_string(image.width) + "x" +
                      std::to_string(image.height) + " image");
    return bytes;
}

}  // namespace bfree
