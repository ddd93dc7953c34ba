// The OpenGL 4.5 twin of the CPU backend (sf/frame/backend.h): the frame's raster passes as
// framebuffers, programs, draws and read-backs — GL only; the algorithm is core's
// (sf/frame/renderer.h).
#pragma once

#include <memory>

#include "sf/base/result.h"
#include "sf/frame/backend.h"
#include "sf/gl/context.h"

namespace sf::gl {

// Draws with the current GL 4.5 context: `context`, which the backend then owns, or one the caller
// keeps current for the backend's life (the studio's window). Compiles the shaders, so that a
// broken driver fails here rather than in a frame.
Result<std::unique_ptr<frame::Backend>> makeBackendGL(std::unique_ptr<Context> context = nullptr);

}  // namespace sf::gl
