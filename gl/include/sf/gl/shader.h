// GLSL programs built from the embedded shader files. `#include "x.glsl"` lines are expanded;
// compile errors name the shader file and line.
#pragma once

#include <string>

#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include "sf/base/result.h"

namespace sf::gl {

class Program {
 public:
  Program() = default;
  Program(Program&& o) noexcept : id_(o.id_) { o.id_ = 0; }
  Program& operator=(Program&& o) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  ~Program();

  // Builds from embedded files, e.g. build("scene.vert", "scene_colour.frag", "#define X 1\n").
  static Result<Program> build(const std::string& vertFile, const std::string& fragFile,
                               const std::string& defines = "");

  GLuint id() const { return id_; }
  void use() const { glUseProgram(id_); }
  GLint loc(const char* name) const { return glGetUniformLocation(id_, name); }
  void set(const char* n, int v) const { glProgramUniform1i(id_, loc(n), v); }
  void set(const char* n, unsigned v) const { glProgramUniform1ui(id_, loc(n), v); }
  void set(const char* n, float v) const { glProgramUniform1f(id_, loc(n), v); }
  void set(const char* n, const glm::vec2& v) const { glProgramUniform2f(id_, loc(n), v.x, v.y); }
  void set(const char* n, const glm::vec3& v) const { glProgramUniform3f(id_, loc(n), v.x, v.y, v.z); }
  void set(const char* n, const glm::vec4& v) const { glProgramUniform4f(id_, loc(n), v.x, v.y, v.z, v.w); }
  void set(const char* n, const glm::mat4& m) const;

 private:
  GLuint id_ = 0;
};

// The source of an embedded shader file with includes expanded (for tests and tools).
Result<std::string> shaderSource(const std::string& file);

}  // namespace sf::gl
