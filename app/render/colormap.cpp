#include "app/render/colormap.h"

#include <algorithm>
#include <array>

namespace bfree::render {
namespace {

template <size_t N>
glm::vec3 piecewise(const std::array<glm::vec3, N>& stops, float t) {
    t = std::clamp(t, 0.0f, 1.0f) * float(N - 1);
    const int i = std::min(int(t), int(N) - 2);
    return glm::mix(stops[i], stops[i + 1], t - float(i));
}

}  // namespace

glm::vec3 viridis(float t) {
    // matplotlib's viridis sampled at 9 points.
    static constexpr std::array<glm::vec3, 9> kStops = {
        glm::vec3(0.267, 0.005, 0.329), glm::vec3(0.282, 0.141, 0.458), glm::vec3(0.254, 0.265, 0.530),
        glm::vec3(0.207, 0.372, 0.553), glm::vec3(0.164, 0.471, 0.558), glm::vec3(0.128, 0.567, 0.551),
        glm::vec3(0.135, 0.659, 0.518), glm::vec3(0.478, 0.821, 0.318), glm::vec3(0.993, 0.906, 0.144)};
    return piecewise(kStops, t);
}

glm::vec3 diverging(float t) {
    // ColorBrewer RdBu, reversed so that blue is low.
    static constexpr std::array<glm::vec3, 7> kStops = {
        glm::vec3(0.129, 0.400, 0.675), glm::vec3(0.404, 0.663, 0.812), glm::vec3(0.820, 0.898, 0.941),
        glm::vec3(0.969, 0.969, 0.969), glm::vec3(0.992, 0.859, 0.780), glm::vec3(0.937, 0.541, 0.384),
        glm::vec3(0.698, 0.094, 0.169)};
    return piecewise(kStops, t);
}

glm::vec3 colormap(Colormap map, float t) { return map == Colormap::Viridis ? viridis(t) : diverging(t); }

glm::vec3 seam_color(int index) {
    static constexpr std::array<glm::vec3, 8> kPalette = {
        glm::vec3(1.00, 0.50, 0.05), glm::vec3(0.10, 0.75, 0.95), glm::vec3(0.75, 0.45, 0.15),
        glm::vec3(0.20, 0.85, 0.30), glm::vec3(0.95, 0.35, 0.35), glm::vec3(0.60, 0.45, 0.95),
        glm::vec3(0.65, 0.75, 0.10), glm::vec3(0.55, 0.95, 0.85)};  // no pink: faults are magenta
    return kPalette[size_t(index) % kPalette.size()];
}

}  // namespace bfree::render
