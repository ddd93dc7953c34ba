// ID images (Cole et al. 2006, §3.3: item buffer and priority buffer) on the CPU: a read-only
// view over a read-back buffer, and a rasterizer that draws paths as thick lines with their IDs —
// for tests (synthetic item and priority buffers) and as the reference for the GL passes.
#pragma once

#include <cstdint>
#include <span>

#include <opencv2/core.hpp>

#include "sf/lines/screen_samples.h"

namespace sf::lines {

// Row-major 32-bit IDs, top row first (flip a glReadPixels result, or read it as is and set
// bottomUp). 0 = polygon or empty; paths carry their id (index + 1).
struct IdImageView {
  const std::uint32_t* data = nullptr;
  int width = 0, height = 0;
  std::size_t strideElems = 0;  // elements per row
  bool bottomUp = false;        // row 0 is the bottom row (OpenGL read-back order)

  std::uint32_t at(int x, int y) const {
    const int row = bottomUp ? height - 1 - y : y;
    return data[static_cast<std::size_t>(row) * strideElems + static_cast<std::size_t>(x)];
  }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
};

IdImageView viewOf(const cv::Mat& ids);  // CV_32SC1 (or CV_32FC1 reinterpreted is refused)
IdImageView viewOf(std::span<const std::uint32_t> ids, int width, int height, bool bottomUp);

struct RasterOptions {
  // Depth-test against `depth` (CV_32FC1 view depths, +inf = empty) when it is given: a line
  // pixel is written where its depth <= depth + depthOffset × depth, and then writes its depth.
  // The offset keeps lines lying on their own faces (DESIGN.md step 2).
  float depthOffset = 2e-3f;
  // Narrower lines are drawn this wide. √2: every pixel a line passes through has its centre
  // inside, so a 1-px item-buffer line always covers its own samples' pixels, on diagonals too.
  float minWidthPx = 1.415f;
};

// Draws each path of `drawOrder` (path indices, lowest priority first: later paths overwrite) as
// a chain of capsules between consecutive samples (radius = width/2, linearly varying along a
// segment with the per-sample widths `widthPx`; pixel centres at +0.5). With `sampleMask`, only
// segments whose two samples are set are drawn (the priority buffer draws visible parts only).
// Segments across a kSampleBreakBefore gap are never drawn. `ids` must be CV_32SC1.
void drawPathsIntoIdImage(cv::Mat& ids, const ScreenSamples& samples,
                          std::span<const float> widthPx, std::span<const std::uint32_t> drawOrder,
                          std::span<const std::uint8_t> sampleMask = {},
                          cv::Mat* depth = nullptr, const RasterOptions& opt = {});

// One capsule of an ID image: the pixels whose centre (x + 0.5, y + 0.5) lies within the radius,
// varying linearly from ra at a to rb at b, of the segment ab (px, top-left origin).
struct IdCapsule {
  glm::vec2 a, b;
  float ra, rb;
  std::uint32_t id;
};

// Draws `capsules` in order (later ones overwrite) into `ids` (CV_32SC1, top row first). The rows
// are split among threads, each drawing every capsule that reaches its rows in order, so the
// result is the same as drawing them one after another: the priority buffer of
// the CPU backend's priority buffer, pixel for pixel the GL backend's capsule test.
void drawCapsules(cv::Mat& ids, std::span<const IdCapsule> capsules);

// A 1-px line with a view depth at each end (linear along it).
struct DepthLine {
  glm::vec2 a, b;  // px, top-left origin
  float za, zb;
  std::uint32_t id;
};
// Draws `lines` in order as OpenGL draws 1-px lines (one pixel per step along the major axis: the
// pixels whose major-axis centre lies in [a, b), in the row or column the line crosses there — the
// diamond-exit rule up to ties), depth-tested: a pixel is written where the line's depth there is
// <= `depth` (CV_32FC1 view depths, top row first, +inf = empty), which then takes it. The item
// buffer's lines over the polygons' depth (the CPU backend's); callers apply any
// depth bias. Rows are split among threads as in drawCapsules.
void drawDepthTestedLines(cv::Mat& ids, cv::Mat& depth, std::span<const DepthLine> lines);

}  // namespace sf::lines
