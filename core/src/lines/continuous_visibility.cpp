// Continuous line visibility — beyond the paper (Cole et al. 2006 §3.3 tests lines against an
// item buffer of line IDs), after Cole & Finkelstein 2010 ("Two fast methods for high-quality line
// visibility", §3: each line sample depth-tested against the polygons' depth buffer): the surface
// depth test of every sample, and the 1D filter of the visibility bits along each path.
#include "sf/lines/continuous_visibility.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

#include "path_blocks.h"
#include "sf/base/check.h"

namespace sf::lines {

namespace {
// Arc lengths of samples placed at multiples of the spacing carry float error: a gap of exactly
// maxGapPx (or a run of exactly minRunPx) counts as one.
constexpr float kArcTolerancePx = 1e-3f;
}  // namespace

std::vector<std::uint8_t> testSurfaceDepth(const ScreenSamples& s, const cv::Mat& depth, float zn, float zf,
                                           const SurfaceTestOptions& opt) {
  SF_CHECK_EQ(depth.type(), CV_32FC1);
  const int W = depth.cols, H = depth.rows;
  std::vector<std::uint8_t> out(s.size(), 0);
  // View depth of a window depth (GL's [0, 1] of a perspective projection); +inf for none.
  auto viewDepth = [&](float d) {
    return d >= 1.f ? std::numeric_limits<float>::infinity()
                    : 2.f * zn * zf / (zf + zn - (2.f * d - 1.f) * (zf - zn));
  };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, s.size(), 8192), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const glm::vec2 p = s.pixel[i];
      if (!(p.x >= 0.f && p.y >= 0.f && p.x < static_cast<float>(W) && p.y < static_cast<float>(H))) continue;
      // The 2 x 2 pixels whose centres surround the sample (clamped at the image's border).
      const int x0 = static_cast<int>(std::floor(p.x - 0.5f)), y0 = static_cast<int>(std::floor(p.y - 0.5f));
      float dmax = 0.f;
      for (int y = std::max(0, y0); y <= std::min(H - 1, y0 + 1); ++y) {
        const float* row = depth.ptr<float>(y);
        for (int x = std::max(0, x0); x <= std::min(W - 1, x0 + 1); ++x) dmax = std::max(dmax, row[x]);
      }
      const float surface = viewDepth(dmax), z = s.depth[i];
      out[i] = z * (1.f - opt.depthBias) <= surface ? 2 : z * (1.f - opt.closableDepth) <= surface ? 1 : 0;
    }
  });
  return out;
}

RunFilterCounts closeGapsAndDropSlivers(const ScreenSamples& s, std::span<std::uint8_t> flags,
                                        std::span<const std::uint8_t> closable, const RunFilterOptions& opt) {
  SF_CHECK_EQ(flags.size(), s.size());
  SF_CHECK(closable.empty() || closable.size() == s.size());
  // Paths are independent: blocks of them (in parallel on a large frame), the counts summed.
  std::atomic<std::size_t> gapsClosed{0}, runsDropped{0};
  detail::forEachPathBlock(s, [&](std::size_t, std::size_t pathFirst, std::size_t pathEnd) {
    std::size_t closed = 0, dropped = 0;
    for (std::size_t p = pathFirst; p < pathEnd; ++p) {
      const std::uint32_t b = s.pathSampleStart[p], e = s.pathSampleStart[p + 1];
      // 1. Gaps: from each set sample, the next set sample of the same stretch.
      std::uint32_t last = e;  // the last set sample seen in this stretch (e: none)
      for (std::uint32_t i = b; i < e; ++i) {
        if (s.flags[i] & kSampleBreakBefore) last = e;
        if (!flags[i]) continue;
        if (last != e && i > last + 1 && s.arcPx[i] - s.arcPx[last] <= opt.maxGapPx + kArcTolerancePx) {
          bool ok = true;
          for (std::uint32_t k = last + 1; k < i && ok; ++k) ok = closable.empty() || closable[k];
          if (ok) {
            std::fill(flags.begin() + last + 1, flags.begin() + i, std::uint8_t{1});
            ++closed;
          }
        }
        last = i;
      }
      // 2. Slivers: the path's runs of set samples (split at breaks) shorter than minRunPx,
      // unless the run is the whole path.
      detail::forEachRunOf(s, p, flags, [&](std::uint32_t first, std::uint32_t lastSet) {
        const bool wholePath = first == b && lastSet + 1 == e;
        if (s.arcPx[lastSet] - s.arcPx[first] < opt.minRunPx - kArcTolerancePx && !wholePath) {
          std::fill(flags.begin() + first, flags.begin() + lastSet + 1, std::uint8_t{0});
          ++dropped;
        }
      });
    }
    gapsClosed += closed;
    runsDropped += dropped;
  });
  RunFilterCounts n;
  n.gapsClosed = gapsClosed.load();
  n.runsDropped = runsDropped.load();
  return n;
}

}  // namespace sf::lines
