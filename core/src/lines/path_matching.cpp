// A path's samples in one frame matched to its samples in another (sf/lines/path_matching.h): a
// merge of two sorted sequences of the path's own coordinate.
#include "sf/lines/path_matching.h"

#include "sf/lines/screen_samples.h"

namespace sf::lines {

std::vector<PathPoint> matchAlongPath(std::span<const double> fromAlong, std::uint32_t f0, std::uint32_t f1,
                                      std::span<const double> toAlong, std::span<const std::uint8_t> toFlags,
                                      std::uint32_t t0, std::uint32_t t1) {
  std::vector<PathPoint> m(f1 - f0);
  if (t1 <= t0) return m;
  const double eps = 1e-9;
  auto joined = [&](std::uint32_t k) {  // samples k and k + 1 lie on one stretch
    return toFlags.empty() || (toFlags[k + 1] & kSampleBreakBefore) == 0;
  };
  std::uint32_t k = t0;
  for (std::uint32_t i = f0; i < f1; ++i) {
    const double u = fromAlong[i];
    while (k + 1 < t1 && toAlong[k + 1] <= u) ++k;  // the last sample at or before u
    if (u < toAlong[k] - eps) continue;               // before the first
    if (u <= toAlong[k] + eps) {
      m[i - f0] = {k, 0.f, true};
      continue;
    }
    if (k + 1 >= t1 || !joined(k)) continue;  // after the last, or in a gap
    m[i - f0] = {k, static_cast<float>((u - toAlong[k]) / (toAlong[k + 1] - toAlong[k])), true};
  }
  return m;
}

}  // namespace sf::lines
