// Cole et al. 2006, §3.3: the item and priority buffers as ID images, drawn on the CPU. Each
// segment between two samples is a capsule (radius = width / 2, varying linearly along it), so
// joins have no gaps; a pixel belongs to it when its centre lies inside.
#include <algorithm>
#include <cmath>

#include "sf/base/check.h"
#include "sf/lines/id_image.h"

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
}  // namespace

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
