#include "sf/gl/software_gl.h"

#include <epoxy/gl.h>

namespace sf::gl {

bool isSoftwareRenderer(std::string_view glRenderer) {
  for (const char* name : {"llvmpipe", "softpipe", "SWR", "Software Rasterizer"})
    if (glRenderer.find(name) != std::string_view::npos) return true;
  return false;
}

bool currentContextIsSoftware() {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return isSoftwareRenderer(renderer ? renderer : "");
}

}  // namespace sf::gl
