// Cole et al. 2006, §3.3: line priority — "the length of the original line in the 3D model,
// before visibility testing", or (as the paper suggests) silhouettes and boundaries first.
#include "sf/lines/priority.h"

#include <algorithm>
#include <numeric>

#include "sf/base/check.h"

namespace sf::lines {

std::vector<float> computePriority(const LinePaths& paths, const PriorityOptions& opt,
                                   std::span<const std::uint8_t> frameKinds) {
  const std::size_t n = paths.pathCount();
  SF_CHECK(frameKinds.empty() || frameKinds.size() == n);
  std::vector<float> p(paths.length3d.begin(), paths.length3d.end());
  if (opt.rule == PriorityRule::SilhouettesBoundariesFirst) {
    // Every outline above every other path: offset by more than the longest path.
    const float offset = 1.f + 2.f * (n ? *std::max_element(p.begin(), p.end()) : 0.f);
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::uint8_t>(paths.kinds[i] | (frameKinds.empty() ? 0 : frameKinds[i]));
      if (k & (kSilhouette | kBoundary)) p[i] += offset;
    }
  }
  return p;
}

std::vector<std::uint32_t> drawOrderLowToHigh(std::span<const float> priority) {
  std::vector<std::uint32_t> order(priority.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return priority[a] < priority[b]; });
  return order;
}

}  // namespace sf::lines
