#include "app/render/shader.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>

namespace bfree::render {
namespace {

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open shader");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Throws with the info log when `status` of the shader or program `id` is not set.
using GetIv = void (*)(GLuint, GLenum, GLint*);
using GetLog = void (*)(GLuint, GLsizei, GLsizei*, GLchar*);
void require_status(GLuint id, GLenum status, GetIv get_iv, GetLog get_log, const std::string& what) {
    GLint ok = 0;
    get_iv(id, status, &ok);
    if (ok) return;
    char log[2048] = {};
    get_log(id, sizeof log, nullptr, log);
    throw std::runtime_error(what + ": " + log);
}

GLuint compile(GLenum type, const std::string& path) {
    const std::string src = read_text(path);
    const char* text = src.c_str();
    const GLuint id = glCreateShader(type);
    glShaderSource(id, 1, &text, nullptr);
    glCompileShader(id);
    try {
        require_status(id, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, path);
    } catch (...) {
        glDeleteShader(id);
        throw;
    }
    return id;
}

}  // namespace

ShaderProgram::~ShaderProgram() {
    if (id_) glDeleteProgram(id_);
}

void ShaderProgram::load(const std::string& name) {
    const std::string base = std::string(BFREE_SHADER_DIR) + "/" + name;
    const GLuint vs = compile(GL_VERTEX_SHADER, base + ".vert");
    GLuint fs = 0;
    try {
        fs = compile(GL_FRAGMENT_SHADER, base + ".frag");
    } catch (...) {
        glDeleteShader(vs);  // the window stays up with its error; nothing of it is kept
        throw;
    }
    if (id_) glDeleteProgram(id_);  // loaded again
    id_ = glCreateProgram();
    glAttachShader(id_, vs);
    glAttachShader(id_, fs);
    glLinkProgram(id_);
    glDeleteShader(vs);
    glDeleteShader(fs);
    require_status(id_, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, name + ": link failed");
}

void ShaderProgram::set(const char* name, const glm::mat4& m) const {
    glUniformMatrix4fv(uniform(name), 1, GL_FALSE, glm::value_ptr(m));
}

}  // namespace bfree::render
