// Cole et al. 2006, §3.3: the item and priority buffers as ID images, drawn on the CPU. Each
// segment between two samples is a capsule (radius = width / 2, varying linearly along it), so
// joins have no gaps; a pixel belongs to it when its centre lies inside.
#include <algorithm>
#include <cmath>


#include "../base/simd_clones.h"
#include "sf/base/check.h"
#include "sf/lines/id_image.h"
#include "row_bands.h"

namespace sf::lines {

IdImageView viewOf(const cv::Mat& ids) {
  SF_CHECK_EQ(ids.type(), CV_32SC1);
  return {reinterpret_cast<const std::uint32_t*>(ids.data), ids.cols, ids.rows,
          ids.step1(), false};
}

IdImageView viewOf(std::span<const std::uint32_t> ids, int width, int height, bool bottomUp) {
  SF_CHECK_EQ(ids.size(), static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  return {ids.data(), width, height, static_cast<std::size_t>(width), bottomUp};
}

namespace {
void drawCapsule(cv::Mat& ids, cv::Mat* depth, glm::vec2 a, glm::vec2 b, float ra, float rb, float za,
                 float zb, std::int32_t id, float depthOffset) {
  const float r = std::max(ra, rb);
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min(a.x, b.x) - r)));
  const int x1 = std::min(ids.cols - 1, static_cast<int>(std::ceil(std::max(a.x, b.x) + r)));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min(a.y, b.y) - r)));
  const int y1 = std::min(ids.rows - 1, static_cast<int>(std::ceil(std::max(a.y, b.y) + r)));
  const glm::vec2 d = b - a;
  const float dd = glm::dot(d, d);
  for (int y = y0; y <= y1; ++y) {
    auto* row = ids.ptr<std::int32_t>(y);
    float* zrow = depth ? depth->ptr<float>(y) : nullptr;
    for (int x = x0; x <= x1; ++x) {
      const glm::vec2 c(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      const float t = dd > 0.f ? std::clamp(glm::dot(c - a, d) / dd, 0.f, 1.f) : 0.f;
      const glm::vec2 q = a + d * t - c;
      const float rr = ra + (rb - ra) * t;
      if (glm::dot(q, q) > rr * rr) continue;
      if (zrow) {
        const float z = za + (zb - za) * t;
        if (z > zrow[x] * (1.f + depthOffset)) continue;
        zrow[x] = std::min(zrow[x], z);
      }
      row[x] = id;
    }
  }
}

// Rows y0..y1 of capsule c: drawCapsule's test without branches (selects for the clamp and the
// store), so that the compiler vectorises the row (-fno-trapping-math, sources.cmake) — eight
// pixels a step with AVX2: the operations of glm::dot and std::clamp in their order, the same
// pixels.
SF_SIMD_CLONES void drawCapsuleRows(cv::Mat& ids, const IdCapsule& c, int y0, int y1) {
  const float r = std::max(c.ra, c.rb);
  const glm::vec2 d = c.b - c.a;
  const float dd = glm::dot(d, d);
  const float inv = dd > 0.f ? 1.f / dd : 0.f;
  const auto id = static_cast<std::int32_t>(c.id);
  const detail::CapsuleSpans spans(c.a, c.b, r, ids.cols);
  const float dr = c.rb - c.ra;
  for (int y = y0; y <= y1; ++y) {
    std::int32_t* __restrict row = ids.ptr<std::int32_t>(y);
    const float cy = static_cast<float>(y) + 0.5f, ey = cy - c.a.y;
    const auto [x0, x1] = spans.at(y);
    for (int x = x0; x <= x1; ++x) {
      const float px = static_cast<float>(x) + 0.5f;
      float t = ((px - c.a.x) * d.x + ey * d.y) * inv;
      t = t < 0.f ? 0.f : t;
      t = 1.f < t ? 1.f : t;
      const float qx = (c.a.x + d.x * t) - px, qy = (c.a.y + d.y * t) - cy;
      const float rr = c.ra + dr * t;
      const std::int32_t in = -static_cast<std::int32_t>(qx * qx + qy * qy <= rr * rr);
      row[x] = (row[x] & ~in) | (id & in);
    }
  }
}
}  // namespace

void drawCapsules(cv::Mat& ids, std::span<const IdCapsule> capsules) {
  SF_CHECK_EQ(ids.type(), CV_32SC1);
  // Pixel rows (columns) whose centre y + 0.5 lies within [min - r, max + r].
  auto rowsOf = [](const IdCapsule& c) {
    const float r = std::max(c.ra, c.rb);
    return std::pair<int, int>(static_cast<int>(std::ceil(std::min(c.a.y, c.b.y) - r - 0.5f)),
                               static_cast<int>(std::floor(std::max(c.a.y, c.b.y) + r - 0.5f)));
  };
  detail::drawInRowBands(ids.rows, capsules, rowsOf,
                         [&](const IdCapsule& c, int y0, int y1) { drawCapsuleRows(ids, c, y0, y1); });
}

void drawDepthTestedLines(cv::Mat& ids, cv::Mat& depth, std::span<const DepthLine> lines) {
  SF_CHECK_EQ(ids.type(), CV_32SC1);
  SF_CHECK_EQ(depth.type(), CV_32FC1);
  SF_CHECK(depth.size() == ids.size());
  auto rowsOf = [](const DepthLine& l) {
    return std::pair<int, int>(static_cast<int>(std::floor(std::min(l.a.y, l.b.y))),
                               static_cast<int>(std::floor(std::max(l.a.y, l.b.y))));
  };
  auto plot = [&](const DepthLine& l, int x, int y, float t) {
    if (x < 0 || x >= ids.cols) return;
    const float z = l.za + (l.zb - l.za) * t;
    float& zb = depth.at<float>(y, x);
    if (z > zb) return;
    zb = z;
    ids.at<std::int32_t>(y, x) = static_cast<std::int32_t>(l.id);
  };
  detail::drawInRowBands(ids.rows, lines, rowsOf, [&](const DepthLine& l, int y0, int y1) {
    const glm::vec2 d = l.b - l.a;
    if (std::abs(d.x) >= std::abs(d.y)) {  // x-major: one pixel per column
      if (d.x == 0.f) return;              // zero length: nothing, as in GL
      const float lo = std::min(l.a.x, l.b.x), hi = std::max(l.a.x, l.b.x);
      const int x0 = std::max(0, static_cast<int>(std::ceil(lo - 0.5f)));
      const int x1 = std::min(ids.cols, static_cast<int>(std::ceil(hi - 0.5f)));  // exclusive
      for (int x = x0; x < x1; ++x) {
        const float t = (static_cast<float>(x) + 0.5f - l.a.x) / d.x;
        const int y = static_cast<int>(std::floor(l.a.y + d.y * t));
        if (y >= y0 && y <= y1) plot(l, x, y, t);
      }
    } else {  // y-major: one pixel per row
      const float lo = std::min(l.a.y, l.b.y), hi = std::max(l.a.y, l.b.y);
      const int ya = std::max(y0, static_cast<int>(std::ceil(lo - 0.5f)));
      const int yb = std::min(y1 + 1, static_cast<int>(std::ceil(hi - 0.5f)));  // exclusive
      for (int y = ya; y < yb; ++y) {
        const float t = (static_cast<float>(y) + 0.5f - l.a.y) / d.y;
        plot(l, static_cast<int>(std::floor(l.a.x + d.x * t)), y, t);
      }
    }
  });
}

void drawPathsIntoIdImage(cv::Mat& ids, const ScreenSamples& s, std::span<const float> widthPx,
                          std::span<const std::uint32_t> drawOrder,
                          std::span<const std::uint8_t> sampleMask, cv::Mat* depth,
                          const RasterOptions& opt) {
  SF_CHECK_EQ(ids.type(), CV_32SC1);
  SF_CHECK_EQ(widthPx.size(), s.size());
  SF_CHECK(sampleMask.empty() || sampleMask.size() == s.size());
  if (depth) {
    SF_CHECK_EQ(depth->type(), CV_32FC1);
    SF_CHECK(depth->size() == ids.size());
  }
  for (std::uint32_t p : drawOrder) {
    SF_CHECK_LT(p, s.pathCount());
    const auto id = static_cast<std::int32_t>(s.firstPathId + p);
    for (std::uint32_t i = s.pathSampleStart[p]; i + 1 < s.pathSampleStart[p + 1]; ++i) {
      const std::uint32_t j = i + 1;
      if (s.flags[j] & kSampleBreakBefore) continue;
      if (!sampleMask.empty() && !(sampleMask[i] && sampleMask[j])) continue;
      drawCapsule(ids, depth, s.pixel[i], s.pixel[j], 0.5f * std::max(widthPx[i], opt.minWidthPx),
                  0.5f * std::max(widthPx[j], opt.minWidthPx), s.depth[i], s.depth[j], id,
                  opt.depthOffset);
    }
  }
}

}  // namespace sf::lines
