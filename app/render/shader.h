#pragma once
// A linked GLSL program built from shaders/<name>.vert and shaders/<name>.frag.
#include <string>

#include <glm/glm.hpp>

#include "app/render/gl.h"

namespace bfree::render {

class ShaderProgram {
  public:
    ShaderProgram() = default;
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    // Compiles and links; throws std::runtime_error with the GL info log on failure.
    void load(const std::string& name);
    void use() const { glUseProgram(id_); }
    GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }
    void set(const char* name, float v) const { glUniform1f(uniform(name), v); }
    void set(const char* name, int v) const { glUniform1i(uniform(name), v); }
    void set(const char* name, const glm::vec2& v) const { glUniform2f(uniform(name), v.x, v.y); }
    void set(const char* name, const glm::vec3& v) const { glUniform3f(uniform(name), v.x, v.y, v.z); }
    void set(const char* name, const glm::vec4& v) const { glUniform4f(uniform(name), v.x, v.y, v.z, v.w); }
    void set(const char* name, const glm::mat4& m) const;

  private:
    GLuint id_ = 0;
};

}  // namespace bfree::render
