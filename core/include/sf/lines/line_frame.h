// One frame of line visibility and density on the CPU (Cole et al. 2006, §3.3), from samples and
// an item buffer to the degree of visibility v per sample. The GL renderer draws the item and
// priority buffers on the GPU and calls the same sample-level functions on the read-back buffers;
// this function draws the priority buffer with the CPU rasterizer instead, which makes it the
// reference for that pass and the path the tests take.
#pragma once

#include <functional>

#include <opencv2/core.hpp>

#include "sf/lines/id_image.h"
#include "sf/lines/priority.h"
#include "sf/lines/screen_samples.h"
#include "sf/lines/visibility.h"

namespace sf::lines {

// E at a sample, from the focus model (the pixel for 2D focus, the world point for 3D ones).
using EmphasisFn = std::function<float(const glm::vec2& pixel, const glm::vec3& world)>;
// Priority-buffer width in px from E (the style's density transfer function).
using WidthFn = std::function<float(float emphasis)>;

struct LineFrameOptions {
  ItemBufferOptions item;
  DensityOptions density;
  RasterOptions raster;
  int filterRadiusSamples = 0;  // > 0: filterAlongRuns() on v
};

struct LineFrame {
  std::vector<float> emphasis;         // E per sample
  std::vector<float> priorityWidthPx;  // per sample
  std::vector<std::uint8_t> visible;   // item-buffer test
  std::vector<float> v;                // degree of visibility (0 where invisible)
  std::vector<std::uint32_t> drawOrder;  // path indices, lowest priority first
};

std::vector<float> evaluateEmphasis(const ScreenSamples& samples, const EmphasisFn& emphasis);

// priority: per path of `samples` (index = id - firstPathId). priorityBufferOut, when given,
// receives the CPU priority buffer (CV_32SC1, the item buffer's size).
LineFrame evaluateLineFrame(const ScreenSamples& samples, std::span<const float> priority,
                            const IdImageView& item, const EmphasisFn& emphasis,
                            const WidthFn& priorityWidth, const LineFrameOptions& opt = {},
                            cv::Mat* priorityBufferOut = nullptr);

}  // namespace sf::lines
