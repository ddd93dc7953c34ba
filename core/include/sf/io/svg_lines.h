// SVG export of the visible, stylized line paths (issue 3: "users of Freestyle keep asking for
// clean vector output"): each stroke becomes polylines whose width and opacity follow the
// stroke — consecutive segments of equal (quantized) width and opacity share one <polyline>.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "sf/base/result.h"

namespace sf::io {

// One stroke: points in pixels (x right, y down, origin top-left) with a width (px) and an
// opacity in [0, 1] per point; a segment takes the mean of its two ends.
struct SvgStroke {
  std::vector<glm::vec2> points;
  std::vector<float> widthPx;
  std::vector<float> opacity;
};

struct SvgLinesOptions {
  int width = 1280, height = 720;          // the image the strokes were drawn for (viewBox)
  glm::vec3 colour{0.f};                   // stroke colour, linear 0..1 per channel as in the style
  std::optional<glm::vec3> background;     // a filled rectangle behind the strokes, when set
  float widthStepPx = 0.1f;                // quantization that decides where a polyline splits
  float opacityStep = 0.02f;
  float minOpacity = 0.01f;                // segments fainter than this are left out
};

std::string linesToSvg(std::span<const SvgStroke> strokes, const SvgLinesOptions& opt);
// Written atomically (a failure leaves any previous file in place).
Status writeLinesSvg(const std::filesystem::path& path, std::span<const SvgStroke> strokes,
                     const SvgLinesOptions& opt);

}  // namespace sf::io
