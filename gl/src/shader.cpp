#include "sf/gl/shader.h"

#include <map>
#include <regex>
#include <sstream>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

namespace sf::gl {

const std::map<std::string, std::string>& embeddedShaders();  // shaders_embedded.cpp

namespace {

// Expands includes, emitting #line directives with a file number so errors can be mapped back.
Status expand(const std::string& file, std::string& out, std::vector<std::string>& files, int depth) {
  if (depth > 8) return Error{"shader " + file + ": includes nest too deep"};
  const auto& all = embeddedShaders();
  auto it = all.find(file);
  if (it == all.end()) return Error{"shader " + file + ": not embedded (add it to gl/sources.cmake)"};
  int fileNo = static_cast<int>(files.size());
  files.push_back(file);
  std::istringstream in(it->second);
  std::string line;
  int n = 0;
  static const std::regex inc(R"(^\s*#include\s+"([^"]+)\")");
  while (std::getline(in, line)) {
    ++n;
    std::smatch m;
    if (std::regex_search(line, m, inc)) {
      SF_TRY(expand(m[1].str(), out, files, depth + 1));
      out += "#line " + std::to_string(n + 1) + " " + std::to_string(fileNo) + "\n";
    } else {
      out += line + "\n";
    }
  }
  return okStatus();
}

Result<std::string> assemble(const std::string& file, const std::string& defines,
                             std::vector<std::string>& files) {
  std::string body;
  SF_TRY(expand(file, body, files, 0));
  // The first line of every stage file is its #version; defines go right after it.
  auto nl = body.find('\n');
  return body.substr(0, nl + 1) + defines + "#line 2 0\n" + body.substr(nl + 1);
}

// Rewrites "0:12(3): error" (Mesa) / "0(12) : error" (NVIDIA) with the file name.
std::string mapLog(const std::string& log, const std::vector<std::string>& files) {
  std::string out;
  std::istringstream in(log);
  std::string line;
  static const std::regex mesa(R"(^(\d+):(\d+)\((\d+)\))"), nv(R"(^(\d+)\((\d+)\))");
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, mesa) || std::regex_search(line, m, nv)) {
      std::size_t f = std::stoul(m[1].str());
      std::string name = f < files.size() ? files[f] : "?";
      line = name + ":" + m[2].str() + line.substr(static_cast<std::size_t>(m.length(0)));
    }
    if (!out.empty()) out += " | ";
    out += line;
  }
  return out;
}

Result<GLuint> compile(GLenum stage, const std::string& file, const std::string& defines) {
  std::vector<std::string> files;
  SF_ASSIGN(std::string src, assemble(file, defines, files));
  GLuint sh = glCreateShader(stage);
  const char* p = src.c_str();
  glShaderSource(sh, 1, &p, nullptr);
  glCompileShader(sh);
  GLint ok = 0;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(sh, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<std::size_t>(std::max(len, 1)), '\0');
    glGetShaderInfoLog(sh, len, nullptr, log.data());
    glDeleteShader(sh);
    return Error{"shader compile failed: " + mapLog(log, files)};
  }
  return sh;
}

}  // namespace

Program& Program::operator=(Program&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteProgram(id_);
    id_ = o.id_;
    o.id_ = 0;
  }
  return *this;
}

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

void Program::set(const char* n, const glm::mat4& m) const {
  glProgramUniformMatrix4fv(id_, loc(n), 1, GL_FALSE, glm::value_ptr(m));
}

Result<Program> Program::build(const std::string& vertFile, const std::string& fragFile,
                               const std::string& defines) {
  SF_ASSIGN(GLuint vs, compile(GL_VERTEX_SHADER, vertFile, defines));
  auto fsr = compile(GL_FRAGMENT_SHADER, fragFile, defines);
  if (!fsr.ok()) {
    glDeleteShader(vs);
    return fsr.error();
  }
  GLuint fs = fsr.value();
  Program p;
  p.id_ = glCreateProgram();
  glAttachShader(p.id_, vs);
  glAttachShader(p.id_, fs);
  glLinkProgram(p.id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p.id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(p.id_, sizeof log, nullptr, log);
    return Error{"shader link failed (" + vertFile + " + " + fragFile + "): " + log};
  }
  return p;
}

Result<std::string> shaderSource(const std::string& file) {
  std::vector<std::string> files;
  return assemble(file, "", files);
}

}  // namespace sf::gl
