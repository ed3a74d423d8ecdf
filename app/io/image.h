#pragma once
// A plain 8-bit RGB raster and its PNG encoding (stb_image_write); what the checker texture and
// the UV layout picture are drawn into.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace bfree {

struct RgbImage {
    int width = 0, height = 0;
    std::vector<unsigned char> pixels;  // width * height * 3, rows top to bottom

    RgbImage() = default;
    RgbImage(int w, int h, const Eigen::Vector3d& fill);
    // Colour components in [0,1] (sRGB); coordinates outside the image are ignored.
    void set(int x, int y, const Eigen::Vector3d& rgb);
    // Mixes `rgb` over the pixel with weight alpha in [0,1].
    void blend(int x, int y, const Eigen::Vector3d& rgb, double alpha);
    Eigen::Vector3d get(int x, int y) const;
};

// PNG bytes of `image`. Throws IoError when stb cannot encode it (empty image).
std::string encode_png(const RgbImage& image);

}  // namespace bfree
