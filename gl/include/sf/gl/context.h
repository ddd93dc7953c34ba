// An OpenGL 4.5 core context. Headless (EGL surfaceless: Mesa llvmpipe, or a real GPU through
// EGL_EXT_platform_device) for the CLI and tests; the studio supplies a GLFW one. The renderer
// never calls a windowing API.
#pragma once

#include <memory>
#include <string>

#include "sf/base/result.h"

namespace sf::gl {

class Context {
 public:
  virtual ~Context() = default;
  virtual void makeCurrent() = 0;
  virtual std::string description() const = 0;  // renderer, version
};

// Creates a headless GL 4.5 core context and makes it current. The error says what failed
// (no EGL display, no 4.5 core support) and what to install.
Result<std::unique_ptr<Context>> createHeadlessContext();

}  // namespace sf::gl
