// A path's samples in one frame found among its samples in another (sf/lines/path_matching.h):
// the same points exactly, points between two samples at their fraction, and nothing before the
// first sample, after the last, or in a gap where the other frame's view clipped the path.
#include "sf/lines/path_matching.h"

#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "sf/lines/screen_samples.h"

namespace sf::lines {
namespace {

TEST(PathMatching, PointsAreFoundBetweenTheOtherFramesSamplesOfOneStretch) {
  // The other frame: two stretches, [0.5, 1.5] and [2.5, 3], the part between out of its view.
  const std::vector<double> to{0.5, 1.0, 1.5, 2.5, 3.0};
  const std::vector<std::uint8_t> flags{kSampleBreakBefore, 0, 0, kSampleBreakBefore, 0};
  const std::vector<double> from{0.25, 0.5, 0.75, 1.5, 2.0, 2.75, 3.0, 3.5};
  const auto m = matchAlongPath(from, 0, 8, to, flags, 0, 5);
  // Each point of `from`: found or not, and where (the other frame's sample k, fraction t).
  struct Want {
    bool found;
    std::size_t k;
    float t;
  };
  const Want want[] = {
      {false, 0, 0.f},   // 0.25: before the first
      {true, 0, 0.f},    // 0.5
      {true, 0, 0.5f},   // 0.75
      {true, 2, 0.f},    // 1.5
      {false, 0, 0.f},   // 2.0: in the gap
      {true, 3, 0.5f},   // 2.75
      {true, 4, 0.f},    // 3.0
      {false, 0, 0.f}};  // 3.5: after the last
  ASSERT_EQ(m.size(), std::size(want));
  for (std::size_t i = 0; i < m.size(); ++i) {
    SCOPED_TRACE("from[" + std::to_string(i) + "] = " + std::to_string(from[i]));
    EXPECT_EQ(m[i].found, want[i].found);
    if (!want[i].found || !m[i].found) continue;
    EXPECT_EQ(m[i].k, want[i].k);
    EXPECT_FLOAT_EQ(m[i].t, want[i].t);
  }

  const std::vector<float> values{0.f, 1.f, 0.f, 0.2f, 0.6f};
  EXPECT_FLOAT_EQ(valueAt(values, m[2]), 0.5f);
  EXPECT_FLOAT_EQ(valueAt(values, m[5]), 0.4f);
  EXPECT_FLOAT_EQ(valueAt(values, m[6]), 0.6f);
  EXPECT_EQ(nearestSample(m[2]), 1u);
  // Without flags, no gaps.
  EXPECT_TRUE(matchAlongPath(from, 4, 5, to, {}, 0, 5)[0].found);
  // Ranges inside longer arrays (one path among others).
  const auto sub = matchAlongPath(from, 2, 4, to, flags, 1, 3);  // 0.75, 1.5 among 1.0, 1.5
  ASSERT_EQ(sub.size(), 2u);
  EXPECT_FALSE(sub[0].found);
  EXPECT_TRUE(sub[1].found);
  EXPECT_EQ(sub[1].k, 2u);
  // The other frame has no samples of the path: nothing found.
  for (const PathPoint& q : matchAlongPath(from, 0, 8, to, flags, 0, 0)) EXPECT_FALSE(q.found);
}

}  // namespace
}  // namespace sf::lines
