// Beyond the paper: the degree of visibility made coherent in time — a low-pass over a fixed
// window of frames and a hysteresis around the drawing threshold (sf/lines/temporal_visibility.h).
#include "sf/lines/temporal_visibility.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "sf/base/check.h"
#include "sf/lines/path_matching.h"

namespace sf::lines {

int TemporalVisibility::lagBoundFrames(float maxStep) {
  return std::max(1, static_cast<int>(std::ceil(1.f / std::max(maxStep, 1e-3f) - 1e-4f)));
}

void TemporalVisibility::apply(const ScreenSamples& s, std::size_t staticPaths, std::span<const std::uint8_t> visible,
                               std::span<float> v) {
  SF_CHECK_EQ(v.size(), s.size());
  SF_CHECK_EQ(visible.size(), s.size());
  const std::size_t n = std::min(staticPaths, s.pathCount());
  std::vector<float> mean(n, -1.f);  // -1: the path has no samples in this frame
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint32_t b = s.pathSampleStart[p], e = s.pathSampleStart[p + 1];
    if (b == e) continue;
    double sum = 0.0;
    for (std::uint32_t i = b; i < e; ++i) sum += v[i];
    mean[p] = static_cast<float>(sum / static_cast<double>(e - b));
  }
  const std::uint32_t ns = s.pathSampleStart[n];  // the static samples
  const int window = windowFrames(maxStep);
  means_.push_back(mean);
  while (static_cast<int>(means_.size()) > window) means_.pop_front();
  // Each path's state: the mean of its means over the window, the frames before the oldest that
  // has it counting as that one.
  state.assign(n, -1.f);
  for (std::size_t p = 0; p < n; ++p) {
    double sum = 0.0, oldest = -1.0;
    int k = 0;
    for (const auto& m : means_)
      if (p < m.size() && m[p] >= 0.f) {
        if (oldest < 0.0) oldest = m[p];
        sum += m[p];
        ++k;
      }
    if (k > 0) state[p] = static_cast<float>((sum + (window - k) * oldest) / window);
  }

  // Each sample's window: the frame before's values at the same point of the path, then this
  // frame's raw v. The frame before's samples are these very ones where the camera held still.
  std::vector<std::uint32_t> layout(s.pathSampleStart.begin(), s.pathSampleStart.begin() + static_cast<std::ptrdiff_t>(n + 1));
  const bool hasAlong = s.along.size() >= ns;
  const bool before = windowLength_ > 0;
  const bool same = before && layout == layout_ &&
                    (hasAlong ? along_.size() == ns && std::equal(along_.begin(), along_.end(), s.along.begin())
                              : along_.empty());
  const bool matchable = before && !same && hasAlong && layout_.size() == layout.size() && along_.size() == layout_.back();
  const auto L = static_cast<std::size_t>(windowLength_), K = static_cast<std::size_t>(window);
  std::vector<float> next(static_cast<std::size_t>(ns) * K);
  // Sample i's window from `carried` (L values, oldest first): its last K - 1, the oldest standing
  // for any missing, then v[i]; none: every frame of it v[i] (a run's first frame).
  auto put = [&](std::uint32_t i, const float* carried) {
    float* w = &next[static_cast<std::size_t>(i) * K];
    for (std::size_t j = 0; j + 1 < K; ++j) {
      const std::ptrdiff_t from = static_cast<std::ptrdiff_t>(L) - static_cast<std::ptrdiff_t>(K - 1) + static_cast<std::ptrdiff_t>(j);
      w[j] = carried ? carried[std::max<std::ptrdiff_t>(from, 0)] : v[i];
    }
    w[K - 1] = v[i];
  };
  if (same) {
    for (std::uint32_t i = 0; i < ns; ++i) put(i, &window_[static_cast<std::size_t>(i) * L]);
  } else if (matchable) {
    // Paths are independent: each writes its own samples' windows.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& range) {
      std::vector<float> carried(L);
      for (std::size_t p = range.begin(); p < range.end(); ++p) {
        const std::uint32_t b = layout[p], e = layout[p + 1], ob = layout_[p], oe = layout_[p + 1];
        const std::vector<PathPoint> m = matchAlongPath(s.along, b, e, along_, flags_, ob, oe);
        for (std::uint32_t i = b; i < e; ++i) {
          const PathPoint& q = m[i - b];
          if (!q.found) {
            put(i, nullptr);
            continue;
          }
          const std::uint32_t k1 = q.k + 1 < oe ? q.k + 1 : q.k;
          const float* w0 = &window_[static_cast<std::size_t>(q.k) * L];
          const float* w1 = &window_[static_cast<std::size_t>(k1) * L];
          for (std::size_t j = 0; j < L; ++j) carried[j] = w0[j] + (w1[j] - w0[j]) * q.t;
          put(i, carried.data());
        }
      }
    });
  } else {
    for (std::uint32_t i = 0; i < ns; ++i) put(i, nullptr);
  }
  const bool perPath = before && !same && !matchable;  // no positions to match: per path
  window_ = std::move(next);
  windowLength_ = window;
  layout_ = std::move(layout);
  along_.assign(s.along.begin(), s.along.begin() + (hasAlong ? ns : 0));
  flags_.assign(s.flags.begin(), s.flags.begin() + (s.flags.size() >= ns ? ns : 0));

  if (perPath) {
    for (std::size_t p = 0; p < n; ++p) {
      if (mean[p] < 0.f || state[p] <= 0.f) continue;
      if (mean[p] == 0.f) {  // thinned away or hidden this frame: fades over what is visible
        for (std::uint32_t i = s.pathSampleStart[p]; i < s.pathSampleStart[p + 1]; ++i) v[i] = visible[i] ? state[p] : 0.f;
        continue;
      }
      const float scale = state[p] / mean[p];
      for (std::uint32_t i = s.pathSampleStart[p]; i < s.pathSampleStart[p + 1]; ++i) v[i] = std::clamp(v[i] * scale, 0.f, 1.f);
    }
    return;
  }
  const float on = drawThreshold + toggleBand, off = drawThreshold - toggleBand;
  const float drawnFloor = std::nextafter(drawThreshold, 1.f);
  for (std::uint32_t i = 0; i < ns; ++i) {
    if (!visible[i]) {
      v[i] = 0.f;
      continue;
    }
    // The low-pass over the window (frames before a run's first count as its first: a run's
    // first frames then move no faster than a full window's).
    const float* w = &window_[static_cast<std::size_t>(i) * K];
    double sum = 0.0;
    float lo = 1.f, hi = 0.f;
    for (std::size_t j = 0; j < K; ++j) {
      sum += w[j];
      lo = std::min(lo, w[j]);
      hi = std::max(hi, w[j]);
    }
    const float lowPass = std::clamp(static_cast<float>(sum / window), 0.f, 1.f);
    // The hysteresis: inside the band the sample is drawn only if it was clearly drawn in one
    // of the window's frames, or above the threshold in all of them.
    const bool drawn = lowPass > on || (lowPass > off && (hi > on || lo > drawThreshold));
    v[i] = drawn ? std::max(lowPass, drawnFloor) : std::min(lowPass, drawThreshold);
  }
}

}  // namespace sf::lines
