// The UI thread's frame times (issue 14 point 4): see sf/studio/frame_times.h.
#include "sf/studio/frame_times.h"

#include <algorithm>
#include <cmath>

namespace sf::studio {

void FrameTimes::add(double ms) {
  ms = std::max(0.0, ms);
  const int bin = std::min(kBins - 1, static_cast<int>(ms / kBinMs));
  ++bins_[static_cast<std::size_t>(bin)];
  ++count_;
  sum_ += ms;
  max_ = std::max(max_, ms);
  if (ms > limitMs_) ++over_;
}

double FrameTimes::quantileMs(double q) const {
  if (count_ == 0) return 0.0;
  const long rank = std::max(1L, static_cast<long>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_))));
  long seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += bins_[static_cast<std::size_t>(b)];
    if (seen >= rank) return b == kBins - 1 ? max_ : std::min(max_, (b + 1) * kBinMs);  // the last bin: beyond it
  }
  return max_;
}

}  // namespace sf::studio
