// Cole et al. 2006, §3.3: item-buffer visibility ("a sample is visible when its own ID is under
// it") and the priority buffer's degree of visibility v — own-ID count in a w×w window divided
// by what a fully visible line of that width would give.
#include "sf/lines/visibility.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include "path_blocks.h"
#include "sf/base/check.h"

namespace sf::lines {

std::vector<std::uint8_t> testItemBuffer(const ScreenSamples& s, const IdImageView& item,
                                         const ItemBufferOptions& opt) {
  std::vector<std::uint8_t> vis(s.size(), 0);
  const int r = std::max(0, opt.neighbourhoodRadius);
  SF_CHECK(opt.pathsDrawn.empty() || opt.pathsDrawn.size() == s.pathCount());
  // Where the neighbourhood holds no line at all (most hidden samples), one look-up in this
  // dilated mask of line pixels decides — exact, and cheaper than the (2r + 1)^2 look-ups.
  cv::Mat anyLine;
  if (r > 0 && item.width > 0 && item.height > 0) {
    cv::Mat lineHere(item.height, item.width, CV_8UC1);
    tbb::parallel_for(0, item.height, [&](int y) {
      auto* row = lineHere.ptr<std::uint8_t>(y);
      for (int x = 0; x < item.width; ++x) row[x] = item.at(x, y) != 0 ? 255 : 0;
    });
    cv::dilate(lineHere, anyLine, cv::Mat::ones(2 * r + 1, 2 * r + 1, CV_8U));
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, s.size(), 8192), [&](const auto& range) {
    for (std::size_t i = range.begin(); i < range.end(); ++i) {
      if (!opt.pathsDrawn.empty() && !opt.pathsDrawn[s.pathId[i] - s.firstPathId]) continue;
      const int px = static_cast<int>(std::floor(s.pixel[i].x)), py = static_cast<int>(std::floor(s.pixel[i].y));
      if (!item.inside(px, py)) continue;  // outside the image: not visible
      if (!anyLine.empty() && !anyLine.at<std::uint8_t>(py, px)) continue;
      const std::uint32_t id = s.pathId[i];
      bool hit = item.at(px, py) == id;
      for (int dy = -r; dy <= r && !hit; ++dy)
        for (int dx = -r; dx <= r && !hit; ++dx)
          hit = item.inside(px + dx, py + dy) && item.at(px + dx, py + dy) == id;
      vis[i] = hit ? 1 : 0;
    }
  });
  return vis;
}

namespace {
using detail::forEachRunOf;

// forEachRunOf (path_blocks.h) for every path, in path order.
template <class Fn>
void forEachRun(const ScreenSamples& s, std::span<const std::uint8_t> flagged, Fn&& fn) {
  for (std::size_t p = 0; p < s.pathCount(); ++p) forEachRunOf(s, p, flagged, fn);
}

// The same, blocks of paths in parallel on a large frame (path_blocks.h): fn must touch only its
// own run's samples.
template <class Fn>
void forEachRunParallel(const ScreenSamples& s, std::span<const std::uint8_t> flagged, Fn&& fn) {
  detail::forEachPathBlock(s, [&](std::size_t, std::size_t first, std::size_t last) {
    for (std::size_t p = first; p < last; ++p) forEachRunOf(s, p, flagged, fn);
  });
}

// The expected count of a whole w x w window (inside the image) in one flat loop over its
// pixels, without branches, so that the compiler vectorises it (-fno-trapping-math,
// sources.cmake): its divisions dominate the row-by-row loop. The same operations as that loop
// (glm::dot, std::clamp) on the same pixel centres — x0 + dx + 0.5 is exact for an image's
// integers — so the same count.
class WindowTest {
 public:
  explicit WindowTest(int w) : w_(w) {
    for (int y = 0; y < w; ++y)
      for (int x = 0; x < w; ++x) {
        dx_.push_back(static_cast<float>(x));
        dy_.push_back(static_cast<float>(y));
      }
  }
  bool whole(int cols, int rows) const { return cols == w_ && rows == w_; }
  int expected(float x0, float y0, glm::vec2 c0, glm::vec2 seg, float segLen2, float r2) const {
    int n = 0;
    const float* __restrict dx = dx_.data();
    const float* __restrict dy = dy_.data();
    for (std::size_t i = 0; i < dx_.size(); ++i) {
      const float cx = (x0 + dx[i]) + 0.5f, cy = (y0 + dy[i]) + 0.5f;
      float t = ((cx - c0.x) * seg.x + (cy - c0.y) * seg.y) / segLen2;
      t = t < 0.f ? 0.f : t;
      t = 1.f < t ? 1.f : t;
      const float qx = (c0.x + seg.x * t) - cx, qy = (c0.y + seg.y * t) - cy;
      n += qx * qx + qy * qy <= r2 ? 1 : 0;
    }
    return n;
  }

 private:
  int w_;
  std::vector<float> dx_, dy_;
};
}  // namespace

std::vector<float> degreeOfVisibility(const ScreenSamples& s, std::span<const std::uint8_t> visible,
                                      std::span<const float> widthPx, const IdImageView& pri,
                                      const DensityOptions& opt) {
  SF_CHECK_EQ(visible.size(), s.size());
  SF_CHECK_EQ(widthPx.size(), s.size());
  SF_CHECK(opt.windowPx >= 1 && opt.windowPx % 2 == 1);
  // Each visible sample's run, as the arc interval the priority pass drew.
  std::vector<std::uint32_t> runFirst(s.size(), 0), runLast(s.size(), 0);
  forEachRunParallel(s, visible, [&](std::uint32_t a, std::uint32_t b) {
    for (std::uint32_t i = a; i <= b; ++i) {
      runFirst[i] = a;
      runLast[i] = b;
    }
  });
  std::vector<float> v(s.size(), 0.f);
  const int half = opt.windowPx / 2;
  const WindowTest window(opt.windowPx);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, s.size(), 4096), [&](const auto& range) {
    for (std::size_t i = range.begin(); i < range.end(); ++i) {
      if (!visible[i]) continue;
      const std::uint32_t a = runFirst[i], b = runLast[i];
      if (a == b) continue;  // a lone sample draws nothing
      const float W = std::max(widthPx[i], opt.minWidthPx);
      // Local direction from the neighbours within the run.
      const std::size_t i0 = i > a ? i - 1 : i, i1 = i < b ? i + 1 : i;
      glm::vec2 d = s.pixel[i1] - s.pixel[i0];
      const float dl = glm::length(d);
      d = dl > 0.f ? d / dl : glm::vec2(1.f, 0.f);
      // Expected: the window pixels a fully visible straight line through the sample along d
      // would cover — the capsule the rasterizer draws, from the run's start to its end (arc
      // lengths), clipped to the image. Its radius is shrunk by edgeTolerancePx, so a row of
      // pixel centres lying exactly on the swath's edge (where the width varying along the
      // window or float noise decides) is not expected.
      const glm::vec2 c0 = s.pixel[i] - d * (s.arcPx[i] - s.arcPx[a]);
      const glm::vec2 seg = d * (s.arcPx[b] - s.arcPx[a]);
      const float segLen2 = glm::dot(seg, seg);
      const float r = std::max(0.5f * W - opt.edgeTolerancePx, 0.f);
      const float r2 = r * r;
      const int px = static_cast<int>(std::floor(s.pixel[i].x)), py = static_cast<int>(std::floor(s.pixel[i].y));
      const std::uint32_t id = s.pathId[i];
      const int y0 = std::max(0, py - half), y1 = std::min(pri.height - 1, py + half);
      const int x0 = std::max(0, px - half), x1 = std::min(pri.width - 1, px + half);
      int count = 0, expected = 0;
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) count += pri.at(x, y) == id ? 1 : 0;
      if (count == 0) continue;  // v = 0 whatever the expected count (at least 1)
      if (window.whole(x1 - x0 + 1, y1 - y0 + 1) && segLen2 > 0.f) {
        expected = window.expected(static_cast<float>(x0), static_cast<float>(y0), c0, seg, segLen2, r2);
      } else {  // clipped by the image's edge, or a run of zero length
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x) {
            const glm::vec2 c(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
            const float t = segLen2 > 0.f ? std::clamp(glm::dot(c - c0, seg) / segLen2, 0.f, 1.f) : 0.f;
            const glm::vec2 q = c0 + seg * t - c;
            expected += glm::dot(q, q) <= r2 ? 1 : 0;
          }
      }
      if (expected == 0) expected = 1;  // a thin line between pixel centres: one pixel
      v[i] = std::min(1.f, static_cast<float>(count) / static_cast<float>(expected));
    }
  });
  return v;
}

std::vector<float> filterAlongRuns(const ScreenSamples& s, std::span<const float> v,
                                   std::span<const std::uint8_t> visible, int radiusSamples) {
  SF_CHECK_EQ(v.size(), s.size());
  std::vector<float> out(v.begin(), v.end());
  if (radiusSamples <= 0) return out;
  const auto r = static_cast<std::int64_t>(radiusSamples);
  forEachRun(s, visible, [&](std::uint32_t a, std::uint32_t b) {
    // Prefix sums over the run: a box of ±r, shrunk at the run's ends.
    std::vector<double> pre(b - a + 2, 0.0);
    for (std::uint32_t i = a; i <= b; ++i) pre[i - a + 1] = pre[i - a] + v[i];
    const auto n = static_cast<std::int64_t>(b - a + 1);
    for (std::int64_t k = 0; k < n; ++k) {
      const std::int64_t lo = std::max<std::int64_t>(0, k - r), hi = std::min<std::int64_t>(n - 1, k + r);
      out[a + static_cast<std::size_t>(k)] =
          static_cast<float>((pre[static_cast<std::size_t>(hi + 1)] - pre[static_cast<std::size_t>(lo)]) /
                             static_cast<double>(hi - lo + 1));
    }
  });
  return out;
}

void PathHysteresis::apply(const ScreenSamples& s, std::span<float> v) {
  SF_CHECK_EQ(v.size(), s.size());
  const std::size_t n = s.pathCount();
  if (state.size() < n) state.resize(n, -1.f);  // -1: no state yet (take this frame's value)
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint32_t b = s.pathSampleStart[p], e = s.pathSampleStart[p + 1];
    if (b == e) continue;
    double sum = 0.0;
    for (std::uint32_t i = b; i < e; ++i) sum += v[i];
    const float mean = static_cast<float>(sum / static_cast<double>(e - b));
    float& st = state[p];
    st = st < 0.f ? mean : st + std::clamp(mean - st, -maxStep, maxStep);
    if (mean <= 0.f) continue;
    const float scale = st / mean;
    for (std::uint32_t i = b; i < e; ++i) v[i] = std::clamp(v[i] * scale, 0.f, 1.f);
  }
}

std::vector<SampleRun> visibleRuns(const ScreenSamples& s, std::span<const std::uint8_t> drawable,
                                   int minSamples) {
  SF_CHECK_EQ(drawable.size(), s.size());
  // Blocks of paths (in parallel on a large frame), joined in path order.
  std::vector<std::vector<SampleRun>> parts(detail::pathBlocks(s));
  detail::forEachPathBlock(s, [&](std::size_t k, std::size_t first, std::size_t last) {
    for (std::size_t p = first; p < last; ++p)
      forEachRunOf(s, p, drawable, [&](std::uint32_t a, std::uint32_t b) {
        if (static_cast<int>(b - a + 1) >= minSamples) parts[k].push_back({a, b, s.pathId[a]});
      });
  });
  std::size_t total = 0;
  for (const auto& part : parts) total += part.size();
  std::vector<SampleRun> runs;
  runs.reserve(total);
  for (const auto& part : parts) runs.insert(runs.end(), part.begin(), part.end());
  return runs;
}

}  // namespace sf::lines
