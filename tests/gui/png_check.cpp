// Pixel checks on bfree-view screenshots, for the GUI tests (tests/gui/gui_test.sh).
//   png_check contrast FILE X Y W H MIN      light/dark transitions along rows (checker visible)
//   png_check color FILE X Y W H R G B TOL MIN   pixels within TOL (max channel distance) of RGB
//   png_check magenta FILE X Y W H MIN       shaded magenta pixels (flip colour under lighting)
//   png_check differ FILE X Y W H X2 Y2 MIN_PERCENT   two equal-size regions differ
// Prints the measured number and exits 0 when it reaches MIN, 1 otherwise, 2 on bad input.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <stb/stb_image.h>

namespace {

struct Image {
    int w = 0, h = 0;
    unsigned char* data = nullptr;
    const unsigned char* at(int x, int y) const { return data + (size_t(y) * w + x) * 3; }
};

struct Region {
    int x, y, w, h;
};

int arg(char** argv, int i) { return std::atoi(argv[i]); }

Region clip(const Image& img, Region r) {
    r.w = std::min(r.w, img.w - r.x);
    r.h = std::min(r.h, img.h - r.y);
    return r;
}

float luminance(const unsigned char* p) { return 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2]; }

long contrast(const Image& img, Region r) {
    long transitions = 0;
    for (int y = r.y; y < r.y + r.h; y += 2) {
        int last = 0;  // -1 dark, +1 light
        for (int x = r.x; x < r.x + r.w; ++x) {
            const float l = luminance(img.at(x, y));
            const int now = l > 170 ? 1 : l < 110 ? -1 : 0;
            if (now != 0 && last != 0 && now != last) ++transitions;
            if (now != 0) last = now;
        }
    }
    return transitions;
}

long color(const Image& img, Region r, int R, int G, int B, int tol) {
    long n = 0;
    for (int y = r.y; y < r.y + r.h; ++y)
        for (int x = r.x; x < r.x + r.w; ++x) {
            const unsigned char* p = img.at(x, y);
            if (std::abs(p[0] - R) <= tol && std::abs(p[1] - G) <= tol && std::abs(p[2] - B) <= tol) ++n;
        }
    return n;
}

long magenta(const Image& img, Region r) {
    long n = 0;
    for (int y = r.y; y < r.y + r.h; ++y)
        for (int x = r.x; x < r.x + r.w; ++x) {
            const unsigned char* p = img.at(x, y);
            if (p[0] > 70 && p[1] * 4 < p[0] && std::abs(p[0] - p[2]) * 6 < p[0]) ++n;
        }
    return n;
}

long differ_percent(const Image& img, Region a, int x2, int y2) {
    long n = 0;
    for (int y = 0; y < a.h; ++y)
        for (int x = 0; x < a.w; ++x) {
            const unsigned char* p = img.at(a.x + x, a.y + y);
            const unsigned char* q = img.at(x2 + x, y2 + y);
            if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 30) ++n;
        }
    return a.w * a.h > 0 ? n * 100 / (long(a.w) * a.h) : 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 8) {
        std::fprintf(stderr, "usage: png_check contrast|color|magenta|differ FILE X Y W H ...\n");
        return 2;
    }
    const std::string mode = argv[1];
    Image img;
    int channels = 0;
    img.data = stbi_load(argv[2], &img.w, &img.h, &channels, 3);
    if (!img.data) {
        std::fprintf(stderr, "png_check: cannot read %s\n", argv[2]);
        return 2;
    }
    const Region r = clip(img, {arg(argv, 3), arg(argv, 4), arg(argv, 5), arg(argv, 6)});
    long value = 0, min = 0;
    if (mode == "contrast") {
        value = contrast(img, r);
        min = arg(argv, 7);
    } else if (mode == "color" && argc >= 12) {
        value = color(img, r, arg(argv, 7), arg(argv, 8), arg(argv, 9), arg(argv, 10));
        min = arg(argv, 11);
    } else if (mode == "magenta") {
        value = magenta(img, r);
        min = arg(argv, 7);
    } else if (mode == "differ" && argc >= 10) {
        value = differ_percent(img, r, arg(argv, 7), arg(argv, 8));
        min = arg(argv, 9);
    } else {
        std::fprintf(stderr, "png_check: bad arguments for %s\n", mode.c_str());
        return 2;
    }
    std::printf("%s %s: %ld (need %ld)\n", mode.c_str(), argv[2], value, min);
    stbi_image_free(img.data);
    return value >= min ? 0 : 1;
}
