#pragma once
// A triangle mesh on the GPU: indexed vertices of the cut mesh (so the UV layout differs from the
// 3D connectivity only along seams) and one RGBA colour per face in a buffer texture, read with
// gl_PrimitiveID. Indexed drawing shades each vertex once instead of once per corner, which is
// most of a frame on llvmpipe.
#include <vector>

#include <glm/glm.hpp>

#include "app/render/gl.h"

namespace bfree::render {

struct MeshVertex {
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

    // triangles: 3 vertex indices per face.
    void upload(const std::vector<MeshVertex>& vertices, const std::vector<unsigned>& triangles);
    // colors: one RGBA per face (alpha 1 forces the colour even in checker mode).
    void upload_colors(const std::vector<glm::vec4>& colors);
    // Binds the face colours to texture unit `unit` and draws.
    void draw(int unit) const;

  private:
    GLuint vao_ = 0, vbo_ = 0, ebo_ = 0, color_buffer_ = 0, color_texture_ = 0;
    int index_count_ = 0;
};

}  // namespace bfree::render
