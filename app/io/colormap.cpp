#include "app/io/colormap.h"

#include <algorithm>
#include <cmath>

namespace bfree {
namespace {

template <size_t N>
Rgb piecewise(const std::array<Rgb, N>& stops, float t) {
    t = std::clamp(std::isfinite(t) ? t : 1.0f, 0.0f, 1.0f) * float(N - 1);
    const int i = std::min(int(t), int(N) - 2);
    const float w = t - float(i);
    Rgb c;
    for (int k = 0; k < 3; ++k) c[k] = (1 - w) * stops[i][k] + w * stops[i + 1][k];
    return c;
}

}  // namespace

Rgb viridis(float t) {
    // matplotlib's viridis sampled at 9 equal steps.
    static constexpr std::array<Rgb, 9> kStops = {{{0.267f, 0.005f, 0.329f},
                                                    {0.282f, 0.141f, 0.458f},
                                                    {0.254f, 0.265f, 0.530f},
                                                    {0.207f, 0.372f, 0.553f},
                                                    {0.164f, 0.471f, 0.558f},
                                                    {0.128f, 0.567f, 0.551f},
                                                    {0.135f, 0.659f, 0.518f},
                                                    {0.478f, 0.821f, 0.318f},
                                                    {0.993f, 0.906f, 0.144f}}};
    return piecewise(kStops, t);
}

Rgb diverging(float t) {
    static constexpr std::array<Rgb, 7> kStops = {{{0.129f, 0.400f, 0.675f},
                                                    {0.404f, 0.663f, 0.812f},
                                                    {0.820f, 0.898f, 0.941f},
                                                    {0.969f, 0.969f, 0.969f},
                                                    {0.992f, 0.859f, 0.780f},
                                                    {0.937f, 0.541f, 0.384f},
                                                    {0.698f, 0.094f, 0.169f}}};
    return piecewise(kStops, t);
}

}  // namespace bfree
