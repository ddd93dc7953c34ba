// Cole et al. 2006, §3.2: the colour effects — blur B(E), desaturation D(E), fade F(E) toward the
// background, then paper — as a CPU reference of gl/shaders/composite.frag. It takes the layers
// the GPU pass reads (premultiplied sharp colour, E and coverage) and returns the final image;
// per pixel it computes what both composites do, in their words (sf/colour/composite_math.h).
// The GPU builds its blur levels at half and quarter resolution; this reference blurs at full
// resolution with the same sigmas, so the two agree exactly without blur and closely with it
// (tests/gl/composite_reference_test.cpp states the thresholds).
#pragma once

#include <opencv2/core.hpp>

#include "sf/style/style.h"

namespace sf::colour {

struct ColourLayers {
  cv::Mat premultiplied;  // CV_32FC4 RGBA in [0, 1], alpha = coverage, top row first
  cv::Mat emphasisTimesCoverage;  // CV_32F
};

// Blur level radii (px at 720 lines) and sigma: radius k * 8/3, sigma = radius / 2.
constexpr float kMaxBlurRadiusPx = 8.f;
constexpr int kBlurLevels = 3;

// Returns CV_8UC3 BGR. Paper texture is not applied (the reference compares the effects).
cv::Mat applyColourEffects(const ColourLayers& in, const style::Style& st);

}  // namespace sf::colour
