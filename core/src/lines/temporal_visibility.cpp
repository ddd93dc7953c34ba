// Beyond the paper: the degree of visibility made coherent in time, with a bounded rate over a
// fixed window of frames (sf/lines/temporal_visibility.h).
#include "sf/lines/temporal_visibility.h"

#include <algorithm>
#include <cmath>

#include "sf/base/check.h"

namespace sf::lines {

int TemporalVisibility::lagBoundFrames(float maxStep) {
  return std::max(1, static_cast<int>(std::ceil(1.f / std::max(maxStep, 1e-3f) - 1e-4f)));
}

void TemporalVisibility::apply(const ScreenSamples& s, std::size_t staticPaths, std::span<float> v) {
  SF_CHECK_EQ(v.size(), s.size());
  const std::size_t n = std::min(staticPaths, s.pathCount());
  std::vector<float> mean(n, -1.f);  // -1: the path has no samples in this frame
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint32_t b = s.pathSampleStart[p], e = s.pathSampleStart[p + 1];
    if (b == e) continue;
    double sum = 0.0;
    for (std::uint32_t i = b; i < e; ++i) sum += v[i];
    mean[p] = static_cast<float>(sum / static_cast<double>(e - b));
  }
  recent_.push_back(mean);
  while (static_cast<int>(recent_.size()) > windowFrames(maxStep)) recent_.pop_front();
  // The state, replayed from the window's oldest frame: a function of the window alone.
  state.assign(n, -1.f);
  for (const auto& m : recent_)
    for (std::size_t p = 0; p < n && p < m.size(); ++p) {
      if (m[p] < 0.f) continue;
      float& st = state[p];
      st = st < 0.f ? m[p] : st + std::clamp(m[p] - st, -maxStep, maxStep);
    }
  for (std::size_t p = 0; p < n; ++p) {
    if (mean[p] <= 0.f) continue;
    const float scale = state[p] / mean[p];
    for (std::uint32_t i = s.pathSampleStart[p]; i < s.pathSampleStart[p + 1]; ++i) v[i] = std::clamp(v[i] * scale, 0.f, 1.f);
  }
}

}  // namespace sf::lines
