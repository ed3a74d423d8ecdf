#pragma once
// Ray picking on a triangle mesh: a bounding volume hierarchy (median split, 4 faces per leaf)
// and Moller-Trumbore ray-triangle tests, so a click on a 1M-face mesh answers in microseconds.
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "app/viewer/display_frame.h"
#include "core/mesh/mesh.h"

namespace bfree::viewer {

struct PickHit {
    int face = -1;
    int vertex = -1;  // the corner of `face` closest to the hit point
    float t = 0;      // distance along the ray
};

class Picker {
  public:
    // In `frame`'s coordinates, as the mesh is drawn.
    explicit Picker(const Mesh& mesh, const DisplayFrame& frame = {});
    // Nearest hit along the ray (direction need not be unit), if any.
    std::optional<PickHit> pick(const glm::vec3& origin, const glm::vec3& direction) const;

  private:
    struct Node {
        glm::vec3 lo, hi;
        int first = 0, count = 0;  // leaf: faces order_[first, first+count); inner: count = 0
        int left = -1, right = -1;
    };
    int build(int first, int count);
    bool hit_triangle(int f, const glm::vec3& o, const glm::vec3& d, float& t) const;

    std::vector<glm::vec3> V_;
    std::vector<glm::ivec3> F_;
    std::vector<glm::vec3> centroid_;
    std::vector<int> order_;
    std::vector<Node> nodes_;
};

}  // namespace bfree::viewer
