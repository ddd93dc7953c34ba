// Cole et al. 2006, §3.3: line priority — "the length of the original line in the 3D model,
// before visibility testing", or (as the paper suggests) silhouettes and boundaries first.
#include "sf/lines/priority.h"

#include <algorithm>
#include <numeric>

#include <tbb/parallel_sort.h>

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

std::vector<std::uint32_t> drawOrderLowToHigh(std::span<const float> priority, std::span<const std::uint32_t> paths) {
  struct Key {
    float priority;
    std::uint32_t path;
  };
  std::vector<Key> keys(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    SF_CHECK_LT(paths[i], priority.size());
    keys[i] = {priority[paths[i]], paths[i]};
  }
  auto lower = [](const Key& a, const Key& b) {
    return a.priority < b.priority || (!(b.priority < a.priority) && a.path < b.path);
  };
  if (keys.size() < kParallelDrawOrder) std::sort(keys.begin(), keys.end(), lower);
  else tbb::parallel_sort(keys.begin(), keys.end(), lower);
  std::vector<std::uint32_t> order(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) order[i] = keys[i].path;
  return order;
}

std::vector<std::uint32_t> drawOrderLowToHigh(std::span<const float> priority) {
  std::vector<std::uint32_t> all(priority.size());
  std::iota(all.begin(), all.end(), 0u);
  return drawOrderLowToHigh(priority, all);
}

}  // namespace sf::lines
