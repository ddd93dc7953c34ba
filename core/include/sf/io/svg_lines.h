// SVG export of the visible, stylized line paths (issue 3: "users of Freestyle keep asking for
// clean vector output"; issue 11: "SVG a designer can use"). Beyond the paper: a formatter of
// the strokes the line passes made (frame/line_passes.cpp), one <path> per stroked run, grouped
// by the kind of line, drawn as the raster draws them (stroke_raster.h: round caps and joins).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "sf/base/result.h"

namespace sf::io {

// The <g> a stroke is written in: the style's line switches (lines.silhouettes, .boundaries,
// .borders, .creases, .authored), in this order.
enum class SvgGroup : std::uint8_t { Silhouette, Boundary, Border, Crease, Authored };
inline constexpr int kSvgGroupCount = 5;
const char* svgGroupName(SvgGroup g);  // "silhouette", "boundary", "border", "crease", "authored"

// One stroked run: points in pixels (x right, y down, origin top-left) with, per point, a width
// (px), the raster's alpha (opacity x degree of visibility, [0, 1]) and the mean ink coverage of
// its line texture there ([0, 1]; 1 for a solid line). A segment takes the mean of its two ends.
struct SvgStroke {
  SvgGroup group = SvgGroup::Crease;
  std::vector<glm::vec2> points;
  std::vector<float> widthPx;
  std::vector<float> opacity;
  std::vector<float> ink;  // empty: 1 everywhere
};

struct SvgLinesOptions {
  int width = 1280, height = 720;       // the image the strokes were drawn for (viewBox)
  glm::vec3 colour{0.f};                // stroke colour, linear 0..1 per channel as in the style
  std::optional<glm::vec3> background;  // a filled rectangle behind the strokes, when set
  std::string title;                    // the document's <title> (escaped), when set
  // A run is one path while its width and opacity (alpha x ink) stay within these of the path's
  // first point; past them it continues in a new path that starts where the last one ended.
  // (Compared as medians of 5 points, so that a sample's flicker is no step.) No piece is shorter
  // than minPiecePx but a run that is.
  float widthStepPx = 0.25f;
  float opacityStep = 0.04f;
  float minPiecePx = 6.f;
};

// What was written: `runs` strokes of two points or more, as `paths` <path> elements (a run
// split where its width or opacity changes is `runs - 1 + pieces` of them).
struct SvgCounts {
  std::size_t runs = 0, paths = 0;
};

// Each group is <g id="NAME">, left out when empty; a run of one path is that <path>, a run split
// into pieces a <g> of them (one object per run in an editor's layer panel). Coordinates to 0.01 px.
std::string linesToSvg(std::span<const SvgStroke> strokes, const SvgLinesOptions& opt, SvgCounts* counts = nullptr);
// Written atomically (a failure leaves any previous file in place).
Status writeLinesSvg(const std::filesystem::path& path, std::span<const SvgStroke> strokes,
                     const SvgLinesOptions& opt, SvgCounts* counts = nullptr);

}  // namespace sf::io
