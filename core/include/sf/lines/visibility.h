// Item-buffer visibility and priority-buffer degree of visibility (Cole et al. 2006, §3.3), on
// read-back buffers: this is the implementation, not only a reference. Also the helpers the
// strip pass needs: runs of visible samples, filtering of v along a path.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sf/lines/id_image.h"
#include "sf/lines/screen_samples.h"

namespace sf::lines {

struct ItemBufferOptions {
  // 0: the sample's own pixel decides (the paper). 1: any pixel of its 3×3 neighbourhood — robust
  // to rasterization rules that put a 1-px line on the neighbouring row, at the price of letting
  // a line peek ~1 px past an occluder's edge.
  int neighbourhoodRadius = 0;
  // When not empty, one flag per path (index = id - firstPathId): whether anything of the path
  // was drawn into the buffer. The samples of the others are invisible without a look-up — exact,
  // as their id is nowhere in the buffer.
  std::span<const std::uint8_t> pathsDrawn;
};

// 1 where the item buffer carries the sample's own path id under it; samples outside the image
// are invisible.
std::vector<std::uint8_t> testItemBuffer(const ScreenSamples& samples, const IdImageView& item,
                                         const ItemBufferOptions& opt = {});

struct DensityOptions {
  int windowPx = 5;          // w: the w×w window centred on the sample (odd)
  float minWidthPx = 1.f;    // narrowest priority-buffer line (drawn and expected this wide)
  // Pixel centres within this of the expected swath's edge are not expected: there the width
  // varying along the window, or float noise, decides whether the rasterizer covered them.
  float edgeTolerancePx = 0.05f;
};

// Degree of visibility v ∈ [0, 1] per sample (0 where !visible): the count of the path's own id
// in the w×w window of the priority buffer, divided by the count a fully visible line of the
// sample's width would give there. That expected count is counted, not estimated: the window
// pixels that a straight line through the sample along its local direction, spanning its visible
// run and drawn as the rasterizer draws it (a capsule of that width, less edgeTolerancePx of
// radius), would cover — the paper's
// 3×5 = 15 for a 3-px horizontal line, and no false thinning at run ends, on diagonals, for lines
// wider than the window or at the image border.
std::vector<float> degreeOfVisibility(const ScreenSamples& samples,
                                      std::span<const std::uint8_t> visible,
                                      std::span<const float> widthPx, const IdImageView& priority,
                                      const DensityOptions& opt = {});

// Beyond the paper (DESIGN.md): smooths v along each visible run with a box filter of
// ±radiusSamples, so that aliasing with the pixel grid does not flicker along a line.
std::vector<float> filterAlongRuns(const ScreenSamples& samples, std::span<const float> v,
                                   std::span<const std::uint8_t> visible, int radiusSamples);

// Beyond the paper: temporal hysteresis per path. Keeps, per path id, a state in [0, 1] that
// rises/falls towards the path's mean v of this frame by at most maxStep per frame; the per-sample
// v is then scaled so that its path mean equals the state. Call once per frame.
struct PathHysteresis {
  std::vector<float> state;  // per path (index = id - firstPathId); grows as needed
  float maxStep = 0.25f;
  void apply(const ScreenSamples& samples, std::span<float> v);
};

// A run of consecutive drawable samples [first, last] (inclusive) of one path: what a strip
// covers. Runs split where visibility drops, at path ends and at kSampleBreakBefore.
struct SampleRun {
  std::uint32_t first = 0, last = 0;
  std::uint32_t pathId = 0;
};
// Runs of samples where `drawable` is set (item visibility, or v > threshold); runs of fewer
// than minSamples samples are dropped.
std::vector<SampleRun> visibleRuns(const ScreenSamples& samples,
                                   std::span<const std::uint8_t> drawable, int minSamples = 2);

}  // namespace sf::lines
