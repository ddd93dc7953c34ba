// Where a pass rasterises: on GL, or on the CPU with the pass's core twin. On a software GL
// (Mesa llvmpipe: every primitive goes through its general pipeline and every 4x4 block a
// triangle or line touches is shaded) the CPU is the faster; on a GPU, GL is.
#pragma once

#include <string_view>

namespace sf::gl {

enum class Raster { Auto, Gl, Cpu };  // Auto: Cpu on a software GL, Gl otherwise

// GL_RENDERER names a software rasteriser (llvmpipe, softpipe, SWR).
bool isSoftwareRenderer(std::string_view glRenderer);
// The current context's GL_RENDERER is one.
bool currentContextIsSoftware();

}  // namespace sf::gl
