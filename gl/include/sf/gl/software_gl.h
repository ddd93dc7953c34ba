// Whether the GL is a software rasteriser (Mesa llvmpipe, softpipe, SWR): there every primitive
// goes through a general pipeline and every 4x4 block a triangle or line touches is shaded, and
// core's own rasterisers are the faster — sf/backends/open_backend.h then picks the CPU backend.
#pragma once

#include <string_view>

namespace sf::gl {

// GL_RENDERER names a software rasteriser (llvmpipe, softpipe, SWR).
bool isSoftwareRenderer(std::string_view glRenderer);
// The current context's GL_RENDERER is one.
bool currentContextIsSoftware();

}  // namespace sf::gl
