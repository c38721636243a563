#pragma once
// ShaderProgram: a linked vertex + fragment program built from embedded assets/shaders/*.glsl.
#include <Eigen/Core>
#include <string>

namespace proreff {

/// The source of an embedded shader file, e.g. "scene_vert.glsl". Throws UsageError listing the
/// embedded files when there is none of that name.
const std::string& shaderSource(const std::string& fileName);

class ShaderProgram {
  public:
    /// Compiles and links; throws std::runtime_error with the GLSL log naming the stage and file.
    ShaderProgram(const std::string& vertexFile, const std::string& fragmentFile);
    /// Compiles and links sources given directly; `label` names them in errors.
    static ShaderProgram fromSources(const std::string& vertexSource,
                                     const std::string& fragmentSource, const std::string& label);
    ~ShaderProgram();
    ShaderProgram(ShaderProgram&& other) noexcept;
    ShaderProgram& operator=(ShaderProgram&&) = delete;
    ShaderProgram(const ShaderProgram&) = delete;

    void use() const;
    unsigned id() const { return id_; }
    /// Uniform setters on the program in use; an unknown (or optimised-away) name is ignored.
    void set(const char* name, const Eigen::Matrix4f& m) const;
    void set(const char* name, const Eigen::Vector2f& v) const;
    void set(const char* name, const Eigen::Vector3f& v) const;
    void set(const char* name, const Eigen::Vector4f& v) const;
    void set(const char* name, float v) const;
    void set(const char* name, int v) const;

  private:
    ShaderProgram() = default;
    void build(const std::string& vs, const std::string& fs, const std::string& label);
    unsigned id_ = 0;
};

}  // namespace proreff
