// The UI thread's frame times (issue 14 point 4): see sf/studio/frame_times.h.
#include "sf/studio/frame_times.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sf::studio {

double FrameTimes::maxMs() const { return ms_.empty() ? 0.0 : *std::max_element(ms_.begin(), ms_.end()); }

double FrameTimes::meanMs() const {
  return ms_.empty() ? 0.0 : std::accumulate(ms_.begin(), ms_.end(), 0.0) / static_cast<double>(ms_.size());
}

double FrameTimes::quantileMs(double q) const {
  if (ms_.empty()) return 0.0;
  std::vector<double> s = ms_;
  const double rank = std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(s.size()));
  const auto k = static_cast<std::size_t>(std::max(1.0, rank)) - 1;
  std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(k), s.end());
  return s[k];
}

long FrameTimes::over(double ms) const {
  return static_cast<long>(std::count_if(ms_.begin(), ms_.end(), [&](double x) { return x > ms; }));
}

}  // namespace sf::studio
