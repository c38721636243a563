#include "renderer/shader_program.h"

#include <fmt/core.h>

#include <algorithm>
#include <map>
#include <stdexcept>

#include "core/errors.h"
#include "renderer/embedded_shaders.h"
#include "renderer/gl_api.h"

namespace proreff {

namespace {

std::string shaderLog(GLuint shader) {
    GLint len = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
    glGetShaderInfoLog(shader, len, nullptr, log.data());
    return log.c_str();
}

std::string programLog(GLuint program) {
    GLint len = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
    glGetProgramInfoLog(program, len, nullptr, log.data());
    return log.c_str();
}

GLuint compile(GLenum stage, const std::string& src, const std::string& label) {
    const GLuint s = glCreateShader(stage);
    const char* text = src.c_str();
    glShaderSource(s, 1, &text, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        const std::string log = shaderLog(s);
        glDeleteShader(s);
        throw std::runtime_error(fmt::format("GLSL {} shader {} does not compile:\n{}",
                                             stage == GL_VERTEX_SHADER ? "vertex" : "fragment",
                                             label, log));
    }
    return s;
}

}  // namespace

const std::string& shaderSource(const std::string& fileName) {
    static const std::map<std::string, std::string> files = [] {
        std::map<std::string, std::string> m;
        for (const auto& f : embedded::kShaders) m.emplace(f.name, f.source);
        return m;
    }();
    const auto it = files.find(fileName);
    if (it == files.end()) {
        std::string known;
        for (const auto& [name, src] : files) known += (known.empty() ? "" : ", ") + name;
        throw UsageError(fmt::format("no shader '{}' (embedded: {})", fileName, known));
    }
    return it->second;
}

ShaderProgram::ShaderProgram(const std::string& vertexFile, const std::string& fragmentFile) {
    build(shaderSource(vertexFile), shaderSource(fragmentFile), vertexFile + " + " + fragmentFile);
}

ShaderProgram ShaderProgram::fromSources(const std::string& vs, const std::string& fs,
                                         const std::string& label) {
    ShaderProgram p;
    p.build(vs, fs, label);
    return p;
}

void ShaderProgram::build(const std::string& vs, const std::string& fs, const std::string& label) {
    const GLuint v = compile(GL_VERTEX_SHADER, vs, label);
    GLuint f = 0;
    try {
        f = compile(GL_FRAGMENT_SHADER, fs, label);
    } catch (...) {
        glDeleteShader(v);
        throw;
    }
    id_ = glCreateProgram();
    glAttachShader(id_, v);
    glAttachShader(id_, f);
    glLinkProgram(id_);
    glDetachShader(id_, v);
    glDetachShader(id_, f);
    glDeleteShader(v);
    glDeleteShader(f);
    GLint ok = 0;
    glGetProgramiv(id_, GL_LINK_STATUS, &ok);
    if (!ok) {
        const std::string log = programLog(id_);
        glDeleteProgram(id_);
        id_ = 0;
        throw std::runtime_error(fmt::format("GLSL program {} does not link:\n{}", label, log));
    }
}

ShaderProgram::~ShaderProgram() {
    if (id_ && glDeleteProgram) glDeleteProgram(id_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& o) noexcept : id_(o.id_) {
    o.id_ = 0;
}

void ShaderProgram::use() const {
    glUseProgram(id_);
}

void ShaderProgram::set(const char* name, const Eigen::Matrix4f& m) const {
    glUniformMatrix4fv(glGetUniformLocation(id_, name), 1, GL_FALSE, m.data());
}
void ShaderProgram::set(const char* name, const Eigen::Vector2f& v) const {
    glUniform2f(glGetUniformLocation(id_, name), v.x(), v.y());
}
void ShaderProgram::set(const char* name, const Eigen::Vector3f& v) const {
    glUniform3f(glGetUniformLocation(id_, name), v.x(), v.y(), v.z());
}
void ShaderProgram::set(const char* name, const Eigen::Vector4f& v) const {
    glUniform4f(glGetUniformLocation(id_, name), v.x(), v.y(), v.z(), v.w());
}
void ShaderProgram::set(const char* name, float v) const {
    glUniform1f(glGetUniformLocation(id_, name), v);
}
void ShaderProgram::set(const char* name, int v) const {
    glUniform1i(glGetUniformLocation(id_, name), v);
}

}  // namespace proreff
