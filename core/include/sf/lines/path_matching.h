// Where a point of a path, sampled in one frame, lies among the samples of the same path in
// another frame. A moving camera samples each path at other points every frame (sampleScreenPaths
// steps in screen arc length); the path itself does not move, and each sample carries its own
// coordinate on it (ScreenSamples::along). Used to compare frames sample by sample
// (sf/anim/coherence.h) and to carry a sample's history in time (sf/lines/temporal_visibility.h)
// — exactly, from the geometry: no optical flow.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace sf::lines {

// Between the other frame's samples k and k + 1, at the fraction t of the way.
struct PathPoint {
  std::uint32_t k = 0;
  float t = 0.f;
  bool found = false;  // false: that frame has no samples there (the part outside its view)
};

// For each sample [f0, f1) of one frame's path (its `along` coordinates, in order), where it lies
// among the other frame's samples [t0, t1) of the same path: between two consecutive samples of
// one stretch (no kSampleBreakBefore between them, `toFlags`; empty: none), linear in the
// coordinate, which is linear along each piece of the path. Not found before the first sample,
// after the last, or in a gap between stretches (the part clipped from that frame's view).
std::vector<PathPoint> matchAlongPath(std::span<const double> fromAlong, std::uint32_t f0, std::uint32_t f1,
                                      std::span<const double> toAlong, std::span<const std::uint8_t> toFlags,
                                      std::uint32_t t0, std::uint32_t t1);

// A value of the other frame's samples at a match: linear between sample k and k + 1.
inline float valueAt(const std::vector<float>& values, const PathPoint& q) {
  return values[q.k] + (values[q.k + 1 < values.size() ? q.k + 1 : q.k] - values[q.k]) * q.t;
}
// The sample of the other frame nearest a match (for flags).
inline std::uint32_t nearestSample(const PathPoint& q) { return q.t < 0.5f ? q.k : q.k + 1; }

}  // namespace sf::lines
