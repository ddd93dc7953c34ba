// The studio's frame-time record (issue 14 point 4): the longest frame, the mean, a percentile by
// the nearest rank, and how many frames pass a limit.
#include "sf/studio/frame_times.h"

#include <gtest/gtest.h>

using namespace sf;

TEST(FrameTimes, TheLongestFrameThePercentileAndTheFramesOverALimit) {
  studio::FrameTimes t;
  EXPECT_EQ(t.maxMs(), 0.0);
  EXPECT_EQ(t.quantileMs(0.99), 0.0);
  EXPECT_EQ(t.over(20), 0);
  // 198 frames of 5 ms, one of 19 and one of 23: one frame over 20 ms of 200.
  for (int i = 0; i < 198; ++i) t.add(5.0);
  t.add(23.0);
  t.add(19.0);
  EXPECT_EQ(t.count(), 200);
  EXPECT_EQ(t.maxMs(), 23.0);
  EXPECT_DOUBLE_EQ(t.meanMs(), (198 * 5.0 + 23 + 19) / 200);
  EXPECT_EQ(t.over(20), 1);
  EXPECT_EQ(t.over(19), 1);  // longer than, not as long as
  EXPECT_EQ(t.over(4), 200);
  EXPECT_EQ(t.quantileMs(0.99), 5.0);   // the 198th of 200
  EXPECT_EQ(t.quantileMs(0.995), 19.0);  // the 199th
  EXPECT_EQ(t.quantileMs(1.0), 23.0);
  EXPECT_EQ(t.quantileMs(0.0), 5.0);
}
