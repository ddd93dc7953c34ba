// Path priority (Cole et al. 2006, §3.3): the order in which visible paths are drawn into the
// priority buffer, lowest first, so that the highest-priority line in any region prevails.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sf/lines/line_paths.h"

namespace sf::lines {

enum class PriorityRule {
  Length3d,                      // the paper's heuristic: the path's 3D length
  SilhouettesBoundariesFirst,    // silhouettes and boundaries above every other path, then length
};

struct PriorityOptions {
  PriorityRule rule = PriorityRule::Length3d;
};

// One value per path; higher = more important. `frameKinds`, when given (one mask per path),
// is OR-ed with the path's own kinds, e.g. kSilhouette for static paths that are silhouettes in
// this view (SilhouetteLines::staticOnSilhouette).
std::vector<float> computePriority(const LinePaths& paths, const PriorityOptions& opt = {},
                                   std::span<const std::uint8_t> frameKinds = {});

// Path indices sorted by ascending priority (ties: lower index first) — the draw order of the
// priority buffer. One sort of (priority, path) keys: a total order, so the result is the same on
// any number of threads (both cores from kParallelDrawOrder paths on; a small frame's stay on one).
std::vector<std::uint32_t> drawOrderLowToHigh(std::span<const float> priority);
// The same for some of the paths (a frame's visible ones): `paths` in that order.
std::vector<std::uint32_t> drawOrderLowToHigh(std::span<const float> priority, std::span<const std::uint32_t> paths);
inline constexpr std::size_t kParallelDrawOrder = std::size_t{1} << 15;

}  // namespace sf::lines
