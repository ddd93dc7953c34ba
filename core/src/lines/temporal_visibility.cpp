// Beyond the paper: the degree of visibility made coherent in time — a low-pass over a fixed
// window of frames and a hysteresis around the drawing threshold (sf/lines/temporal_visibility.h).
#include "sf/lines/temporal_visibility.h"

#include <algorithm>
#include <cmath>

#include "sf/base/check.h"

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
  Recent cur;
  cur.mean = mean;
  cur.layout.assign(s.pathSampleStart.begin(), s.pathSampleStart.begin() + static_cast<std::ptrdiff_t>(n + 1));
  cur.v.assign(v.begin(), v.begin() + ns);
  recent_.push_back(std::move(cur));
  while (static_cast<int>(recent_.size()) > windowFrames(maxStep)) recent_.pop_front();
  const int window = windowFrames(maxStep);
  // Each path's state: the mean of its means over the window, the frames before the oldest that
  // has it counting as that one.
  state.assign(n, -1.f);
  for (std::size_t p = 0; p < n; ++p) {
    double sum = 0.0, oldest = -1.0;
    int k = 0;
    for (const auto& r : recent_)
      if (p < r.mean.size() && r.mean[p] >= 0.f) {
        if (oldest < 0.0) oldest = r.mean[p];
        sum += r.mean[p];
        ++k;
      }
    if (k > 0) state[p] = static_cast<float>((sum + (window - k) * oldest) / window);
  }
  // Where the whole window has these very samples (a camera held still), each sample is filtered
  // on its own: parts of a path that thin or return fade as whole paths do.
  const bool sameSamples = std::all_of(recent_.begin(), recent_.end(),
                                       [&](const Recent& r) { return r.layout == recent_.back().layout; });
  if (sameSamples) {
    const float on = drawThreshold + toggleBand, off = drawThreshold - toggleBand;
    const float drawnFloor = std::nextafter(drawThreshold, 1.f);
    for (std::uint32_t i = 0; i < ns; ++i) {
      if (!visible[i]) {
        v[i] = 0.f;
        continue;
      }
      // The low-pass: frames before the window's oldest count as the oldest (a run's first
      // frames then move no faster than a full window's).
      double sum = static_cast<double>(window - static_cast<int>(recent_.size())) * recent_.front().v[i];
      float lo = 1.f, hi = 0.f;
      for (const auto& r : recent_) {
        sum += r.v[i];
        lo = std::min(lo, r.v[i]);
        hi = std::max(hi, r.v[i]);
      }
      const float lowPass = std::clamp(static_cast<float>(sum / window), 0.f, 1.f);
      // The hysteresis: inside the band the sample is drawn only if it was clearly drawn in one
      // of the window's frames, or above the threshold in all of them.
      const bool drawn = lowPass > on || (lowPass > off && (hi > on || lo > drawThreshold));
      v[i] = drawn ? std::max(lowPass, drawnFloor) : std::min(lowPass, drawThreshold);
    }
    return;
  }
  for (std::size_t p = 0; p < n; ++p) {
    if (mean[p] < 0.f || state[p] <= 0.f) continue;
    if (mean[p] == 0.f) {  // thinned away or hidden this frame: fades over what is visible
      for (std::uint32_t i = s.pathSampleStart[p]; i < s.pathSampleStart[p + 1]; ++i) v[i] = visible[i] ? state[p] : 0.f;
      continue;
    }
    const float scale = state[p] / mean[p];
    for (std::uint32_t i = s.pathSampleStart[p]; i < s.pathSampleStart[p + 1]; ++i) v[i] = std::clamp(v[i] * scale, 0.f, 1.f);
  }
}

}  // namespace sf::lines
