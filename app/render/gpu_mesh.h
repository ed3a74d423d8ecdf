#pragma once
// A triangle mesh on the GPU, one vertex per corner (unindexed) so faces can carry their own
// colour and the UV layout can differ from the 3D connectivity along seams.
#include <vector>

#include <glm/glm.hpp>

#include "app/render/gl.h"

namespace bfree::render {

struct CornerVertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv;
};

class GpuMesh {
  public:
    GpuMesh();
    ~GpuMesh();
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    // corners: 3 per triangle.
    void upload(const std::vector<CornerVertex>& corners);
    // colors: one RGBA per corner (alpha 1 forces the colour even in checker mode).
    void upload_colors(const std::vector<glm::vec4>& colors);
    void draw() const;
    int corner_count() const { return count_; }

  private:
    GLuint vao_ = 0, vbo_ = 0, color_vbo_ = 0;
    int count_ = 0;
};

}  // namespace bfree::render
