#include "app/render/colormap.h"

#include <algorithm>
#include <array>

namespace bfree::render {

glm::vec3 viridis(float t) {
    const Rgb c = bfree::viridis(t);
    return {c[0], c[1], c[2]};
}

glm::vec3 diverging(float t) {
    const Rgb c = bfree::diverging(t);
    return {c[0], c[1], c[2]};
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
