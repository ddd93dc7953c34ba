// The UI thread's frame times, as the studio's --stats and scripts/studio-bench.sh report them
// (issue 14 point 4: "the UI thread never blocks longer than 20 ms"). The longest frame is one
// frame of the few hundred a scripted drag or orbit draws, and on a software rasteriser it is the
// host's hiccup as often as the studio's; how many frames pass the limit, and the 99th
// percentile, say how often. Constant memory however long the studio stays open: the frames are
// counted in bins of kBinMs; the longest, the mean and the count over the limit are exact.
#pragma once

#include <array>
#include <cstdint>

namespace sf::studio {

class FrameTimes {
 public:
  static constexpr double kBinMs = 0.05;
  static constexpr int kBins = 4000;  // 0 .. 200 ms; longer frames in the last bin

  explicit FrameTimes(double limitMs = 20.0) : limitMs_(limitMs) {}
  void add(double ms);
  long count() const { return count_; }
  double maxMs() const { return max_; }                                       // 0 without frames
  double meanMs() const { return count_ ? sum_ / static_cast<double>(count_) : 0.0; }  // 0 without frames
  // The time that at least a fraction q of the frames take no longer than (q in [0, 1], the
  // nearest rank), to a bin's width; never more than the longest frame; 0 without frames.
  double quantileMs(double q) const;
  double limitMs() const { return limitMs_; }
  long overLimit() const { return over_; }  // frames longer than the limit

 private:
  double limitMs_;
  std::array<std::uint32_t, kBins> bins_{};
  long count_ = 0, over_ = 0;
  double sum_ = 0, max_ = 0;
};

}  // namespace sf::studio
