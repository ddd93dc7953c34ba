// The UI thread's frame times, as the studio's --stats and scripts/studio-bench.sh report them
// (issue 14 point 4: "the UI thread never blocks longer than 20 ms"). The longest frame is one
// frame of the few hundred a scripted drag or orbit draws, and on a software rasteriser it is the
// host's hiccup as often as the studio's; how many frames pass a limit, and the 99th percentile,
// say how often.
#pragma once

#include <vector>

namespace sf::studio {

class FrameTimes {
 public:
  void add(double ms) { ms_.push_back(ms); }
  long count() const { return static_cast<long>(ms_.size()); }
  double maxMs() const;   // 0 without frames
  double meanMs() const;  // 0 without frames
  // The smallest time that at least a fraction q of the frames take no longer than (q in
  // [0, 1]; the nearest rank); 0 without frames.
  double quantileMs(double q) const;
  long over(double ms) const;  // frames longer than ms

 private:
  std::vector<double> ms_;
};

}  // namespace sf::studio
