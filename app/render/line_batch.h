#pragma once
// Coloured line segments or points (seams, boundary loops, picked vertices, path preview).
#include <vector>

#include <glm/glm.hpp>

#include "app/render/gl.h"

namespace bfree::render {

struct ColoredVertex {
    glm::vec3 position;
    glm::vec3 color;
};

class LineBatch {
  public:
    LineBatch();
    ~LineBatch();
    LineBatch(const LineBatch&) = delete;
    LineBatch& operator=(const LineBatch&) = delete;

    void upload(const std::vector<ColoredVertex>& vertices);
    // mode: GL_LINES (pairs) or GL_POINTS.
    void draw(GLenum mode) const;
    bool empty() const { return count_ == 0; }

  private:
    GLuint vao_ = 0, vbo_ = 0;
    int count_ = 0;
};

}  // namespace bfree::render
