#include "app/render/gpu_mesh.h"

#include <cstddef>

namespace bfree::render {

GpuMesh::GpuMesh() {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glGenBuffers(1, &ebo_);
    glGenBuffers(1, &color_buffer_);
    glGenTextures(1, &color_texture_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    const GLsizei stride = sizeof(MeshVertex);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, (void*)offsetof(MeshVertex, position));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, (void*)offsetof(MeshVertex, normal));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, (void*)offsetof(MeshVertex, uv));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
    glBindVertexArray(0);
}

GpuMesh::~GpuMesh() {
    glDeleteTextures(1, &color_texture_);
    glDeleteBuffers(1, &color_buffer_);
    glDeleteBuffers(1, &ebo_);
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
}

void GpuMesh::upload(const std::vector<MeshVertex>& vertices, const std::vector<unsigned>& triangles) {
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(MeshVertex), vertices.data(), GL_STATIC_DRAW);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, triangles.size() * sizeof(unsigned), triangles.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    index_count_ = static_cast<int>(triangles.size());
    // Until colours arrive every face is "checker" (alpha 0).
    upload_colors(std::vector<glm::vec4>(triangles.size() / 3, glm::vec4(0.8f, 0.8f, 0.8f, 0.0f)));
}

void GpuMesh::upload_colors(const std::vector<glm::vec4>& colors) {
    glBindBuffer(GL_TEXTURE_BUFFER, color_buffer_);
    glBufferData(GL_TEXTURE_BUFFER, colors.size() * sizeof(glm::vec4), colors.data(), GL_DYNAMIC_DRAW);
    glBindTexture(GL_TEXTURE_BUFFER, color_texture_);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, color_buffer_);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void GpuMesh::draw(int unit) const {
    if (index_count_ == 0) return;
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_BUFFER, color_texture_);
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glActiveTexture(GL_TEXTURE0);
}

}  // namespace bfree::render
