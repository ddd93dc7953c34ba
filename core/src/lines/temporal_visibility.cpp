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
  // The state, replayed from the window's oldest frame: a function of the window alone.
  state.assign(n, -1.f);
  for (const auto& r : recent_)
    for (std::size_t p = 0; p < n && p < r.mean.size(); ++p) {
      if (r.mean[p] < 0.f) continue;
      float& st = state[p];
      st = st < 0.f ? r.mean[p] : st + std::clamp(r.mean[p] - st, -maxStep, maxStep);
    }
  // Where the whole window has these very samples (a camera held still), each sample steps on
  // its own: parts of a path that thin or return fade as whole paths do.
  const bool sameSamples = std::all_of(recent_.begin(), recent_.end(),
                                       [&](const Recent& r) { return r.layout == recent_.back().layout; });
  if (sameSamples) {
    for (std::uint32_t i = 0; i < ns; ++i) {
      float st = recent_.front().v[i];
      for (auto it = std::next(recent_.begin()); it != recent_.end(); ++it) st += std::clamp(it->v[i] - st, -maxStep, maxStep);
      v[i] = visible[i] ? std::clamp(st, 0.f, 1.f) : 0.f;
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
