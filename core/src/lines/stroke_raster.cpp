// CPU strokes: each segment of a stroke covers the pixels within its half width + 0.5 px of it
// (the anti-aliased fringe), rows split among threads (row_bands.h). See stroke_raster.h.
#include "sf/lines/stroke_raster.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "row_bands.h"
#include "sf/base/check.h"

namespace sf::lines {

StrokeTexture makeStrokeTexture(const cv::Mat& level0) {
  SF_CHECK_EQ(level0.type(), CV_8UC1);
  StrokeTexture t;
  t.levels.push_back(level0.clone());
  while (t.levels.back().cols > 1 || t.levels.back().rows > 1) {
    const cv::Mat& up = t.levels.back();
    cv::Mat down;
    cv::resize(up, down, cv::Size(std::max(1, up.cols / 2), std::max(1, up.rows / 2)), 0, 0, cv::INTER_AREA);
    t.levels.push_back(down);
  }
  return t;
}

int strokeTextureLevel(int lengthTexels, int acrossTexels, float periodPx, float halfWidth) {
  const float along = static_cast<float>(lengthTexels) / periodPx;
  const float across = static_cast<float>(acrossTexels) / (2.f * std::max(halfWidth, 0.5f));
  return static_cast<int>(std::floor(std::log2(std::max(std::max(along, across), 1.f)) + 0.5f));
}

namespace {
// Bilinear, repeating along (x = s), clamped across (y = t), as the GL sampler.
float sampleBilinear(const cv::Mat& m, float s, float t) {
  const float u = s * static_cast<float>(m.cols) - 0.5f, v = t * static_cast<float>(m.rows) - 0.5f;
  const float fu = std::floor(u), fv = std::floor(v);
  const float au = u - fu, av = v - fv;
  // Repeat: a mask for the power-of-two widths of the mip levels (the same column for every x,
  // negative ones too, without the two divisions), a modulo otherwise.
  const bool pow2 = (m.cols & (m.cols - 1)) == 0;
  auto col = [&](int x) { return pow2 ? x & (m.cols - 1) : ((x % m.cols) + m.cols) % m.cols; };
  auto row = [&](int y) { return std::clamp(y, 0, m.rows - 1); };
  const int x0 = col(static_cast<int>(fu)), x1 = col(static_cast<int>(fu) + 1);
  const int y0 = row(static_cast<int>(fv)), y1 = row(static_cast<int>(fv) + 1);
  const float a = m.at<std::uint8_t>(y0, x0), b = m.at<std::uint8_t>(y0, x1);
  const float c = m.at<std::uint8_t>(y1, x0), d = m.at<std::uint8_t>(y1, x1);
  return ((a + (b - a) * au) + ((c + (d - c) * au) - (a + (b - a) * au)) * av) / 255.f;
}

struct Segment {
  StrokePoint a, b;
  float reach;  // px: the farthest a covered pixel centre lies from the segment
};
}  // namespace

void drawStrokes(cv::Mat& coverage, std::span<const StrokePoint> points, std::span<const std::uint32_t> strokeStart,
                 const StrokeLook& look) {
  SF_CHECK_EQ(coverage.type(), CV_8UC1);
  SF_CHECK(look.strong && look.weak && !look.strong->levels.empty() && !look.weak->levels.empty());
  std::vector<Segment> segs;
  for (std::size_t k = 0; k + 1 < strokeStart.size(); ++k)
    for (std::uint32_t i = strokeStart[k]; i + 1 < strokeStart[k + 1]; ++i) {
      const StrokePoint& a = points[i];
      const StrokePoint& b = points[i + 1];
      segs.push_back({a, b, std::max(std::max(a.halfWidth, b.halfWidth), 0.5f) + 0.5f});
    }
  const cv::Mat& s0 = look.strong->levels.front();
  auto rowsOf = [](const Segment& s) {
    return std::pair<int, int>(static_cast<int>(std::ceil(std::min(s.a.p.y, s.b.p.y) - s.reach - 0.5f)),
                               static_cast<int>(std::floor(std::max(s.a.p.y, s.b.p.y) + s.reach - 0.5f)));
  };
  detail::drawInRowBands(coverage.rows, std::span<const Segment>(segs), rowsOf, [&](const Segment& s, int y0, int y1) {
    const glm::vec2 d = s.b.p - s.a.p;
    const float len2 = glm::dot(d, d);
    const float len = std::sqrt(len2);
    const glm::vec2 n = len > 0.f ? glm::vec2(-d.y, d.x) / len : glm::vec2(0.f, 1.f);
    const int level = strokeTextureLevel(s0.cols, s0.rows, look.periodPx, s.a.halfWidth);
    const cv::Mat& ts = look.strong->levels[static_cast<std::size_t>(std::min<int>(level, static_cast<int>(look.strong->levels.size()) - 1))];
    const cv::Mat& tw = look.weak->levels[static_cast<std::size_t>(std::min<int>(level, static_cast<int>(look.weak->levels.size()) - 1))];
    const detail::CapsuleSpans spans(s.a.p, s.b.p, s.reach, coverage.cols);
    for (int y = y0; y <= y1; ++y) {
      auto* row = coverage.ptr<std::uint8_t>(y);
      const auto [x0, x1] = spans.at(y);
      for (int x = x0; x <= x1; ++x) {
        const glm::vec2 c(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        const float u = len2 > 0.f ? glm::dot(c - s.a.p, d) / len2 : 0.f;
        const float t = std::clamp(u, 0.f, 1.f);
        const glm::vec2 q = c - (s.a.p + d * t);
        const float dist = std::sqrt(glm::dot(q, q));
        const float hw = s.a.halfWidth + (s.b.halfWidth - s.a.halfWidth) * t;
        const float hwc = std::max(hw, 0.5f);
        const float cov = std::clamp(hwc + 0.5f - dist, 0.f, 1.f) * std::min(2.f * hw, 1.f);
        if (cov <= 0.f) continue;
        const float across = glm::dot(c - s.a.p, n);
        const float arc = s.a.arcPx + (s.b.arcPx - s.a.arcPx) * u;
        const float st = arc / look.periodPx, tt = std::clamp(across / hwc * 0.5f + 0.5f, 0.f, 1.f);
        const float mix = std::clamp(s.a.textureMix + (s.b.textureMix - s.a.textureMix) * t, 0.f, 1.f);
        // One texture where the mix is all one (the same value: x * 1 + y * 0 = x).
        const float tex = mix == 0.f   ? sampleBilinear(ts, st, tt)
                          : mix == 1.f ? sampleBilinear(tw, st, tt)
                                       : sampleBilinear(ts, st, tt) * (1.f - mix) + sampleBilinear(tw, st, tt) * mix;
        const float alpha = s.a.alpha + (s.b.alpha - s.a.alpha) * t;
        const int v = static_cast<int>(std::lround(std::clamp(cov * alpha * tex, 0.f, 1.f) * 255.f));
        row[x] = static_cast<std::uint8_t>(std::max<int>(row[x], v));
      }
    }
  });
}

}  // namespace sf::lines
