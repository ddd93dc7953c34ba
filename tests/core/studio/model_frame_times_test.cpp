// The studio's frame-time record (issue 14 point 4): the longest frame, the mean, a percentile by
// the nearest rank (to a bin's width), and how many frames pass the limit, in constant memory.
#include "sf/studio/frame_times.h"

#include <gtest/gtest.h>

using namespace sf;

TEST(FrameTimes, TheLongestFrameThePercentileAndTheFramesOverTheLimit) {
  studio::FrameTimes t(20.0);
  EXPECT_EQ(t.maxMs(), 0.0);
  EXPECT_EQ(t.quantileMs(0.99), 0.0);
  EXPECT_EQ(t.overLimit(), 0);
  // 198 frames of 5 ms, one of 19 and one of 23: one frame over 20 ms of 200.
  for (int i = 0; i < 198; ++i) t.add(5.0);
  t.add(23.0);
  t.add(19.0);
  EXPECT_EQ(t.count(), 200);
  EXPECT_EQ(t.maxMs(), 23.0);
  EXPECT_DOUBLE_EQ(t.meanMs(), (198 * 5.0 + 23 + 19) / 200);
  EXPECT_EQ(t.overLimit(), 1);
  const double bin = 1.001 * studio::FrameTimes::kBinMs;
  EXPECT_NEAR(t.quantileMs(0.99), 5.0, bin);    // the 198th of 200
  EXPECT_NEAR(t.quantileMs(0.995), 19.0, bin);  // the 199th
  EXPECT_EQ(t.quantileMs(1.0), 23.0);           // the longest, exactly
  EXPECT_NEAR(t.quantileMs(0.0), 5.0, bin);
  // A frame exactly at the limit is not over it; one past the bins still counts, as the longest.
  t.add(20.0);
  EXPECT_EQ(t.overLimit(), 1);
  t.add(900.0);
  EXPECT_EQ(t.overLimit(), 2);
  EXPECT_EQ(t.quantileMs(1.0), 900.0);
}
