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

void TemporalVisibility::resizeWindow(int length) {
  // Oldest first, then the last `length` values, the oldest standing for any missing.
  const auto L = static_cast<std::size_t>(windowLength_), K = static_cast<std::size_t>(length);
  const std::size_t samples = L ? window_.size() / L : 0;
  std::vector<float> w(samples * K);
  for (std::size_t i = 0; i < samples; ++i)
    for (std::size_t j = 0; j < K; ++j) {
      const std::ptrdiff_t age = static_cast<std::ptrdiff_t>(K - 1 - j);  // 0: the newest
      const std::size_t a = static_cast<std::size_t>(std::min<std::ptrdiff_t>(age, static_cast<std::ptrdiff_t>(L - 1)));
      w[i * K + j] = window_[i * L + (static_cast<std::size_t>(newest_) + L - a) % L];
    }
  window_ = std::move(w);
  windowLength_ = length;
  newest_ = length - 1;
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
  if (windowLength_ > 0 && windowLength_ != window) resizeWindow(window);  // lines.temporal_rate changed
  const bool before = windowLength_ > 0;
  const bool same = before && layout == layout_ &&
                    (hasAlong ? along_.size() == ns && std::equal(along_.begin(), along_.end(), s.along.begin())
                              : along_.empty());
  const bool matchable = before && !same && hasAlong && layout_.size() == layout.size() && along_.size() == layout_.back();
  const auto K = static_cast<std::size_t>(window);
  if (same) {  // the oldest value of each ring gives way to this frame's
    newest_ = (newest_ + 1) % window;
    const auto slot = static_cast<std::size_t>(newest_);
    tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, ns, 65536), [&](const tbb::blocked_range<std::uint32_t>& range) {
      for (std::uint32_t i = range.begin(); i < range.end(); ++i) window_[static_cast<std::size_t>(i) * K + slot] = v[i];
    });
  } else if (matchable) {
    // The rings of the frame before's samples around each point, linear between them (the rings
    // share their order); a point that frame did not have starts afresh. Paths are independent.
    spare_.resize(static_cast<std::size_t>(ns) * K);
    const auto next = static_cast<std::size_t>((newest_ + 1) % window);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& range) {
      for (std::size_t p = range.begin(); p < range.end(); ++p) {
        const std::uint32_t b = layout[p], e = layout[p + 1], ob = layout_[p], oe = layout_[p + 1];
        const std::vector<PathPoint> m = matchAlongPath(s.along, b, e, along_, flags_, ob, oe);
        for (std::uint32_t i = b; i < e; ++i) {
          float* w = &spare_[static_cast<std::size_t>(i) * K];
          const PathPoint& q = m[i - b];
          if (q.found) {
            const std::uint32_t k1 = q.k + 1 < oe ? q.k + 1 : q.k;
            const float* w0 = &window_[static_cast<std::size_t>(q.k) * K];
            const float* w1 = &window_[static_cast<std::size_t>(k1) * K];
            for (std::size_t j = 0; j < K; ++j) w[j] = w0[j] + (w1[j] - w0[j]) * q.t;
          } else {
            std::fill_n(w, K, v[i]);
          }
          w[next] = v[i];
        }
      }
    });
    std::swap(window_, spare_);
    newest_ = static_cast<int>(next);
  } else {  // a run's first frame: every frame of the window this one
    window_.resize(static_cast<std::size_t>(ns) * K);
    for (std::uint32_t i = 0; i < ns; ++i) std::fill_n(&window_[static_cast<std::size_t>(i) * K], K, v[i]);
    newest_ = window - 1;
  }
  const bool perPath = before && !same && !matchable;  // no positions to match: per path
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
  const auto oldest = static_cast<std::size_t>((newest_ + 1) % window);
  // Each sample on its own: in parallel on large frames (the same result on any number of threads).
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, ns, 16384), [&](const tbb::blocked_range<std::uint32_t>& range) {
    for (std::uint32_t i = range.begin(); i < range.end(); ++i) {
      if (!visible[i]) {
        v[i] = 0.f;
        continue;
      }
      // The low-pass over the window (frames before a run's first count as its first: a run's
      // first frames then move no faster than a full window's).
      const float* w = &window_[static_cast<std::size_t>(i) * K];
      double sum = 0.0;
      float lo = 1.f, hi = 0.f;
      for (std::size_t j = oldest; j < oldest + K; ++j) {  // oldest first
        const float x = w[j < K ? j : j - K];
        sum += x;
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
      const float lowPass = std::clamp(static_cast<float>(sum / window), 0.f, 1.f);
      // The hysteresis: inside the band the sample is drawn only if it was clearly drawn in one
      // of the window's frames, or above the threshold in all of them.
      const bool drawn = lowPass > on || (lowPass > off && (hi > on || lo > drawThreshold));
      v[i] = drawn ? std::max(lowPass, drawnFloor) : std::min(lowPass, drawThreshold);
    }
  });
}

}  // namespace sf::lines
