// When the studio's UI thread draws: an idle window waits for an event, and nothing that changes
// on screen is missed — input settles, work in flight is polled, playback runs every frame, a
// change due on its own is drawn when it comes.
#include "sf/studio/frame_pacer.h"

#include <cmath>

#include <gtest/gtest.h>

namespace sf::studio {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Frames that take `seconds` each until the pacer would wait for an event; how many were drawn.
int framesUntilIdle(FramePacer& p, const FrameNeeds& needs, double seconds = 0.004) {
  for (int n = 1; n <= 100; ++n) {
    if (std::isinf(p.waitAfter(needs, seconds))) return n;
    p.woke(false);  // the wait ran its time: no event
  }
  return -1;
}

// A pacer past its first frames, asked for `needs` 10 frames in a row, each taking `seconds`, waits
// `interval` - `seconds` after each (no event meanwhile).
void expectSteadyWait(FramePacer& p, const FrameNeeds& needs, double seconds, double interval) {
  for (int i = 0; i < 10; ++i) {
    EXPECT_NEAR(p.waitAfter(needs, seconds), interval - seconds, 1e-12) << "frame " << i;
    p.woke(false);
  }
}

}  // namespace

TEST(FramePacer, AnIdleWindowWaitsForAnEventAfterItsFirstFramesSettle) {
  FramePacer p;
  EXPECT_EQ(framesUntilIdle(p, {}), FramePacer::kSettleFrames + 1);  // the settle frames, then the wait
  EXPECT_TRUE(std::isinf(p.waitAfter({}, 0.004)));  // and stays idle
  EXPECT_FALSE(p.settling());
}

TEST(FramePacer, AnEventIsFollowedBySettleFramesAtTheFrameRate) {
  FramePacer p;
  framesUntilIdle(p, {});
  p.woke(true);
  EXPECT_TRUE(p.settling());
  for (int i = 0; i < FramePacer::kSettleFrames; ++i) {
    EXPECT_NEAR(p.waitAfter({}, 0.004), FramePacer::kMinInterval - 0.004, 1e-12) << "settle frame " << i;
    p.woke(false);
  }
  EXPECT_TRUE(std::isinf(p.waitAfter({}, 0.004)));
  // A wait that ran its full time is no event: it does not start the settling again.
  p.woke(false);
  EXPECT_TRUE(std::isinf(p.waitAfter({}, 0.004)));
}

TEST(FramePacer, PlaybackDrawsEveryFrameAndNeverWaitsPastTheFrameRate) {
  FramePacer p;
  framesUntilIdle(p, {});
  FrameNeeds play;
  play.continuous = true;
  expectSteadyWait(p, play, 0.010, FramePacer::kMinInterval);
  // A frame longer than the interval: the next starts at once.
  EXPECT_EQ(p.waitAfter(play, 0.050), 0.0);
}

TEST(FramePacer, WorkInFlightIsPolledAtTheWorkingRate) {
  FramePacer p;
  framesUntilIdle(p, {});
  FrameNeeds work;
  work.working = true;
  expectSteadyWait(p, work, 0.005, FramePacer::kWorkingInterval);
  // A script or playback waiting on the work steps at the working rate too (and at once when its
  // result wakes the wait): the UI's frames would take the worker's cores.
  work.continuous = true;
  EXPECT_NEAR(p.waitAfter(work, 0.005), FramePacer::kWorkingInterval - 0.005, 1e-12);
  // Its result arrives (the worker posts a wake-up): drawn, then idle after the settle frames.
  p.woke(true);
  EXPECT_EQ(framesUntilIdle(p, {}), FramePacer::kSettleFrames + 1);
}

TEST(FramePacer, AnExportInTheBackgroundUpdatesItsProgressAFewTimesASecond) {
  FramePacer p;
  framesUntilIdle(p, {});
  FrameNeeds exporting;
  exporting.progress = true;
  EXPECT_NEAR(p.waitAfter(exporting, 0.004), FramePacer::kProgressInterval - 0.004, 1e-12);
  // Input meanwhile is drawn at the frame rate, and so is anything that plays.
  p.woke(true);
  EXPECT_NEAR(p.waitAfter(exporting, 0.004), FramePacer::kMinInterval - 0.004, 1e-12);
  framesUntilIdle(p, {});
  exporting.continuous = true;
  EXPECT_NEAR(p.waitAfter(exporting, 0.004), FramePacer::kMinInterval - 0.004, 1e-12);
}

TEST(FramePacer, AChangeDueOnItsOwnIsDrawnWhenItComes) {
  FramePacer p;
  framesUntilIdle(p, {});
  FrameNeeds note;
  note.nextChangeIn = 2.5;  // a notification ends in 2.5 s
  EXPECT_DOUBLE_EQ(p.waitAfter(note, 0.004), 2.5);
  // While working, the sooner of the two.
  note.working = true;
  EXPECT_NEAR(p.waitAfter(note, 0.004), FramePacer::kWorkingInterval - 0.004, 1e-12);
  note.nextChangeIn = 0.02;
  EXPECT_DOUBLE_EQ(p.waitAfter(note, 0.004), 0.02);
  // Never faster than the frame rate, however soon it is due.
  note.nextChangeIn = 0.0;
  EXPECT_NEAR(p.waitAfter(note, 0.004), FramePacer::kMinInterval - 0.004, 1e-12);
}

// A focused text field's caret: the wait lasts until its next change (on 0.8 s of every 1.2 s,
// steady while the timer is below 0 after a key), not a fixed poll.
TEST(FramePacer, ACaretIsRedrawnWhenItBlinksNotBefore) {
  EXPECT_NEAR(caretBlinkChangeIn(-0.3f), 0.3 + 0.8 + 0.01, 1e-6);  // just typed: on, then 0.8 s more
  EXPECT_NEAR(caretBlinkChangeIn(0.f), 0.8 + 0.01, 1e-6);
  EXPECT_NEAR(caretBlinkChangeIn(0.5f), 0.3 + 0.01, 1e-6);   // on; off at 0.8
  EXPECT_NEAR(caretBlinkChangeIn(0.81f), 0.39 + 0.01, 1e-5);  // off; on again at 1.2
  EXPECT_NEAR(caretBlinkChangeIn(1.3f), 0.7 + 0.01, 1e-5);   // the second period, on
  EXPECT_NEAR(caretBlinkChangeIn(25.f), 0.2 + 0.01, 1e-5);  // 25 s: 1.0 into its period, off
  // Two frames for each 1.2 s cycle, each landing past its change.
  double t = 0.05;
  int frames = 0;
  while (t < 12.0) {
    t += caretBlinkChangeIn(static_cast<float>(t));
    ++frames;
  }
  EXPECT_EQ(frames, 20);
}

}  // namespace sf::studio
