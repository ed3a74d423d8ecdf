#include "app/render/gpu_mesh.h"

#include <cstddef>

namespace bfree::render {

GpuMesh::GpuMesh() {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glGenBuffers(1, &color_vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    const GLsizei stride = sizeof(CornerVertex);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, (void*)offsetof(CornerVertex, position));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, (void*)offsetof(CornerVertex, normal));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, (void*)offsetof(CornerVertex, uv));
    glBindBuffer(GL_ARRAY_BUFFER, color_vbo_);
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
    glBindVertexArray(0);
}

GpuMesh::~GpuMesh() {
    glDeleteBuffers(1, &vbo_);
    glDeleteBuffers(1, &color_vbo_);
    glDeleteVertexArrays(1, &vao_);
}

void GpuMesh::upload(const std::vector<CornerVertex>& corners) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, corners.size() * sizeof(CornerVertex), corners.data(), GL_STATIC_DRAW);
    count_ = static_cast<int>(corners.size());
    // Until colours arrive every corner is "checker" (alpha 0).
    upload_colors(std::vector<glm::vec4>(corners.size(), glm::vec4(0.8f, 0.8f, 0.8f, 0.0f)));
}

void GpuMesh::upload_colors(const std::vector<glm::vec4>& colors) {
    glBindBuffer(GL_ARRAY_BUFFER, color_vbo_);
    glBufferData(GL_ARRAY_BUFFER, colors.size() * sizeof(glm::vec4), colors.data(), GL_DYNAMIC_DRAW);
}

void GpuMesh::draw() const {
    if (count_ == 0) return;
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, count_);
    glBindVertexArray(0);
}

}  // namespace bfree::render
