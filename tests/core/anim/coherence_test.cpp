// Issue 13, point 3: the popping score measures what a viewer sees change (sf/anim/coherence.h) —
// for an opacity that varies along a path it is the integral of |Δ opacity| along the path, so
// a binary test whose samples flip on and off inside a path scores high even when the path's mean
// is unchanged — and the near/far-third density is taken along the pull's direction.
#include "sf/anim/coherence.h"

#include <gtest/gtest.h>

#include "sf/frame/frame_spec.h"
#include "sf/lines/temporal_visibility.h"
#include "sf/style/style.h"

using namespace sf;

namespace {
constexpr int kSamples = 20;
constexpr float kSpacing = 2.f;  // px

// One static path of kSamples samples along a line, kSpacing px apart.
std::shared_ptr<const lines::ScreenSamples> onePath() {
  auto s = std::make_shared<lines::ScreenSamples>();
  for (int i = 0; i < kSamples; ++i) {
    s->pixel.emplace_back(10.f + kSpacing * i, 10.f);
    s->arcPx.push_back(kSpacing * i);
    s->pathId.push_back(1);
  }
  s->pathSampleStart = {0, kSamples};
  return s;
}

// A frame whose drawn samples are those with `on(i)`, each at v = 1 and emphasis E.
frame::LineResult frameOf(const std::shared_ptr<const lines::ScreenSamples>& s, const std::function<bool(int)>& on,
                          float E = 1.f) {
  frame::LineResult L;
  L.samplesShared = s;
  L.staticPaths = 1;
  L.visible.assign(kSamples, 1);
  L.emphasis.assign(kSamples, E);
  L.v.assign(kSamples, 0.f);
  for (int i = 0; i < kSamples; ++i) L.v[i] = on(i) ? 1.f : 0.f;
  // Runs of consecutive drawn samples, as visibleRuns makes them.
  for (int i = 0; i < kSamples;) {
    if (!on(i)) {
      ++i;
      continue;
    }
    int j = i;
    while (j + 1 < kSamples && on(j + 1)) ++j;
    L.runs.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), 1});
    i = j + 1;
  }
  return L;
}
}  // namespace

TEST(Coherence, BinaryFlipsInsideAPathScoreHighThoughThePathMeanHoldsStill) {
  const auto s = onePath();
  style::Style st;
  // Two halves of the path drawn in turn (the binary test's v flipping along a path): the path's
  // mean opacity is the same in both frames, half the path appears and half disappears.
  const auto a = anim::snapshotOf(frameOf(s, [](int i) { return i < kSamples / 2; }), st);
  const auto b = anim::snapshotOf(frameOf(s, [](int i) { return i >= kSamples / 2; }), st);
  const anim::CoherenceStep c = anim::compareFrames(a, b);
  const double pathPx = kSpacing * (kSamples - 1);
  EXPECT_NEAR(c.poppingPathMeanPx, 0.0, 1e-3) << "the old, per-path-mean score sees nothing";
  // Every sample changed its v by 1: the whole length of the path, within a sample at each end.
  EXPECT_GT(c.poppingVPx, pathPx - 2 * kSpacing);
  EXPECT_LE(c.poppingVPx, pathPx + 1e-3);
  EXPECT_NEAR(c.poppingPx, c.poppingVPx * st.lineOpacity(1.f), 1e-3);
  EXPECT_GT(c.togglePercent(), 90.0);
}

TEST(Coherence, AnUnchangedFrameScoresZeroAndAFadeScoresItsChangeTimesItsLength) {
  const auto s = onePath();
  style::Style st;
  auto f = frameOf(s, [](int) { return true; });
  const auto a = anim::snapshotOf(f, st);
  const anim::CoherenceStep same = anim::compareFrames(a, a);
  EXPECT_EQ(same.poppingPx, 0.0);
  EXPECT_EQ(same.poppingVPx, 0.0);
  EXPECT_EQ(same.toggledPx, 0.0);
  for (float& v : f.v) v = 0.75f;
  const anim::CoherenceStep fade = anim::compareFrames(a, anim::snapshotOf(f, st));
  EXPECT_NEAR(fade.poppingVPx, 0.25 * kSpacing * (kSamples - 1), 1e-3);
  EXPECT_EQ(fade.toggledPx, 0.0) << "a fade draws the same length";
  // The emphasis's own change of opacity is in the full score, not in v's.
  auto e = frameOf(s, [](int) { return true; }, 0.f);
  const anim::CoherenceStep emph = anim::compareFrames(a, anim::snapshotOf(e, st));
  EXPECT_EQ(emph.poppingVPx, 0.0);
  EXPECT_GT(emph.poppingPx, 0.0);
}

TEST(Coherence, ThirdsAreTakenAlongThePullDirectionOverTheModelsExtent) {
  // A model covering x in [20, 80) of a 100 x 40 image; ink only in x in [60, 80).
  cv::Mat model(40, 100, CV_32F, cv::Scalar(0.f)), ink(40, 100, CV_8U, cv::Scalar(0));
  model(cv::Rect(20, 0, 60, 40)).setTo(1.f);
  ink(cv::Rect(60, 0, 20, 40)).setTo(255);
  const anim::ThirdsInk right = anim::thirdsInk(ink, model, {1.f, 0.f});
  EXPECT_NEAR(right.nearInk, 1.0, 0.06);
  EXPECT_NEAR(right.farInk, 0.0, 1e-9);
  const anim::ThirdsInk left = anim::thirdsInk(ink, model, {-1.f, 0.f});
  EXPECT_NEAR(left.farInk, 1.0, 0.06);
  EXPECT_NEAR(left.nearInk, 0.0, 1e-9);
}

TEST(Coherence, TheFiltersDrawingThresholdIsTheFrameSpecs) {
  EXPECT_EQ(lines::TemporalVisibility{}.drawThreshold, frame::FrameSpec{}.minVisibility);
}
