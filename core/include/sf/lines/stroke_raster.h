// Anti-aliased, textured strokes on the CPU (Cole et al. 2006, §3.2: width, opacity and texture
// along each visible run). The reference for the GL stroke pass (gl/shaders/line_stroke.*), which
// it matches per pixel up to the joins (round here, mitred there), and its replacement on a
// software GL, where it is the faster of the two.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>
#include <opencv2/core.hpp>

namespace sf::lines {

// A point of a stroke's centre line with the effects' values there.
struct StrokePoint {
  glm::vec2 p;       // px, top-left origin
  float halfWidth;   // px
  float alpha;       // opacity x degree of visibility, [0, 1]
  float textureMix;  // 0 the strong texture .. 1 the weak one
  float arcPx;       // screen arc length: the texture's coordinate along the stroke
};

// A line texture (CV_8UC1, `length` x `across` texels, tiling along) and its mip chain, each level
// the 2x2 box of the one above (as glGenerateMipmap).
struct StrokeTexture {
  std::vector<cv::Mat> levels;
};
StrokeTexture makeStrokeTexture(const cv::Mat& level0);

// The whole mip level a stroke of this half width reads (the GL pass picks the same one per
// vertex): log2 of the texels per pixel along (tile length / period) or across (texture width /
// stroke width), whichever is more, rounded.
int strokeTextureLevel(int lengthTexels, int acrossTexels, float periodPx, float halfWidth);

struct StrokeLook {
  const StrokeTexture* strong = nullptr;
  const StrokeTexture* weak = nullptr;
  float periodPx = 128.f;  // screen length of one texture tile
};

// Draws each stroke (points[strokeStart[k] .. strokeStart[k + 1])) into `coverage` (CV_8UC1, top
// row first), combining with MAX as the GL pass blends: per pixel, coverage of the nearest point
// of a segment — clamp(max(hw, 0.5) + 0.5 - distance) x min(2 hw, 1), hw linear along the
// segment — times alpha times the textures mixed, sampled bilinearly at (arc / period, across).
void drawStrokes(cv::Mat& coverage, std::span<const StrokePoint> points, std::span<const std::uint32_t> strokeStart,
                 const StrokeLook& look);

}  // namespace sf::lines
