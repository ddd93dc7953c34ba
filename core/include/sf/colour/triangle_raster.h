// The colour pass's polygons rasterised on the CPU into a visibility buffer (Burns & Hunt 2013):
// per pixel, the nearest triangle and its window depth. Everything the colour pass needs (lit
// colour, emphasis E, world position, component) is then shaded once per pixel from the triangle
// (colour/shade_layers.h) instead of once per fragment of every overlapping triangle.
//
// It rasterises as GL does for gl/shaders/scene.vert with GL_LESS, no culling and
// glPolygonOffset(1, 1) on a 32-bit float depth buffer: pixel centres, a consistent fill rule
// (each pixel of a shared edge belongs to exactly one of its triangles), 8 sub-pixel bits, near
// clipping in clip space, far clipping per pixel. On a software GL (llvmpipe) this is 3-5x faster
// than the GL pass, which shades and bins every 4x4 block each tiny triangle touches; on a GPU the
// GL pass is used (the GL backend, gl/src/backend_gl.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "sf/scene/scene.h"

namespace sf::colour {

struct VisibilityBuffer {
  int width = 0, height = 0;
  // Window depth in [0, 1] as GL writes it (with the polygon offset), 1 where nothing was drawn;
  // top row first.
  std::vector<float> depth;
  // Triangle index + 1 (into Mesh::indices / 3), 0 where nothing was drawn; top row first.
  std::vector<std::uint32_t> triangle;

  std::size_t at(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x); }
};

struct TriangleRasterOptions {
  // glPolygonOffset(factor, units) as the GL colour pass draws (the line renderer's item buffer
  // compares line depths against this depth).
  float offsetFactor = 1.f;
  float offsetUnits = 1.f;
};

struct TriangleRasterStats {
  std::size_t trianglesDrawn = 0;  // reached the raster stage (touch a pixel centre)
  std::size_t clipped = 0;         // needed clipping against the near plane or the guard band
  double transformMs = 0, binMs = 0, rasterMs = 0;
};

// Rasterises all of a mesh's triangles, seen through viewProj, into a VisibilityBuffer. On a
// depth tie the earlier triangle stays (GL_LESS). Threads work on bands of rows, each drawing its
// triangles in order, so the result does not depend on the thread count. Keeps its working
// arrays between calls (one per renderer; not for concurrent use).
class TriangleRasteriser {
 public:
  void draw(const scene::Mesh& mesh, const glm::mat4& viewProj, int width, int height, VisibilityBuffer& out,
            const TriangleRasterOptions& opt = {}, TriangleRasterStats* stats = nullptr);

  struct ScreenVertex {
    float x, y, z;  // window coordinates: pixels, y down; depth in [0, 1] before the offset
  };
  struct ScreenTriangle {
    ScreenVertex v[3];
    std::uint32_t id;  // triangle index
  };

 private:
  std::vector<ScreenVertex> screen_;
  std::vector<std::uint8_t> outcode_;
  std::vector<std::vector<std::uint32_t>> bins_;        // [chunk * bands + band]: items in order
  std::vector<std::vector<ScreenTriangle>> clipped_;    // [chunk]: pieces of clipped triangles
};

}  // namespace sf::colour
