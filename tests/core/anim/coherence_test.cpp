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

namespace {
// The path of onePath() in world space, x from 0 to 38 (one piece), sampled at the points `xs`, each drawn
// where `on(x)` at v = 1, in front of the polygons where `inFront(x)`: a view that moved samples
// the same path at other points, on other pixels.
frame::LineResult movedFrameOf(const std::vector<float>& xs, const std::function<bool(float)>& on,
                               const std::function<bool(float)>& inFront = [](float) { return true; }) {
  auto s = std::make_shared<lines::ScreenSamples>();
  for (float x : xs) {
    s->pixel.emplace_back(30.f + 1.25f * x, 12.f);
    s->world.emplace_back(x, 0.f, -5.f);
    s->along.push_back(x / 38.0);  // a path of one piece, from x = 0 to 38
    s->arcPx.push_back(1.25f * x - 1.25f * xs.front());
    s->pathId.push_back(1);
  }
  const auto n = static_cast<std::uint32_t>(xs.size());
  s->pathSampleStart = {0, n};
  frame::LineResult L;
  L.samplesShared = s;
  L.staticPaths = 1;
  L.visible.assign(n, 0);
  L.emphasis.assign(n, 1.f);
  L.v.assign(n, 0.f);
  for (std::uint32_t i = 0; i < n; ++i) {
    L.visible[i] = inFront(xs[i]) ? 1 : 0;
    L.v[i] = L.visible[i] && on(xs[i]) ? 1.f : 0.f;
  }
  for (std::uint32_t i = 0; i < n;) {
    if (L.v[i] == 0.f) {
      ++i;
      continue;
    }
    std::uint32_t j = i;
    while (j + 1 < n && L.v[j + 1] > 0.f) ++j;
    L.runs.push_back({i, j, 1});
    i = j + 1;
  }
  return L;
}

// `count` points from `first` to `last`, evenly spaced.
std::vector<float> every(float first, float last, int count) {
  std::vector<float> xs;
  for (int i = 0; i < count; ++i) xs.push_back(first + (last - first) * static_cast<float>(i) / static_cast<float>(count - 1));
  return xs;
}
}  // namespace

// With a moving camera the frames sample a path at different points: each sample is compared with
// the other frame's value at the same point of the path (world space), so a line that holds still
// scores nothing however it is resampled, and binary flips inside a path are seen (the per-path
// mean, which this replaced for moving cameras, sees neither the one nor the other).
TEST(Coherence, AMovedViewComparesTheSamePointsOfEachPath) {
  style::Style st;
  const auto a = every(0.f, 38.f, 20), b = every(0.f, 38.f, 27);  // 2 and 1.46 apart
  const double lengthA = 1.25 * 38.0;                                  // px in both frames
  const auto all = [](float) { return true; };
  const auto still = anim::compareFrames(anim::snapshotOf(movedFrameOf(a, all), st), anim::snapshotOf(movedFrameOf(b, all), st));
  EXPECT_LT(still.poppingVPx, 1e-3);
  EXPECT_LT(still.toggledPx, 1e-3);

  // Half the path drawn in each frame, in turn: the mean holds, the whole path changes.
  const auto left = [](float x) { return x < 19.f; };
  const auto right = [](float x) { return x > 19.f; };
  const auto flip = anim::compareFrames(anim::snapshotOf(movedFrameOf(a, left), st), anim::snapshotOf(movedFrameOf(b, right), st));
  EXPECT_NEAR(flip.poppingPathMeanPx, 0.0, 0.1 * lengthA);
  EXPECT_GT(flip.poppingVPx, lengthA - 2 * 2.5);
  EXPECT_LE(flip.poppingVPx, lengthA + 1e-3);
  EXPECT_GT(flip.abruptPx, lengthA - 2 * 2.5);
  EXPECT_GT(flip.toggledPx, lengthA - 2 * 2.5);

  // Gone behind a wall: what is seen changes, the density does not.
  const auto hidden = anim::compareFrames(anim::snapshotOf(movedFrameOf(a, all), st),
                                          anim::snapshotOf(movedFrameOf(b, all, [](float) { return false; }), st));
  EXPECT_EQ(hidden.poppingVPx, 0.0);
  EXPECT_GT(hidden.poppingPx, 0.9 * lengthA * st.lineOpacity(1.f));

  // The second view sees only the path's first half (the rest out of its view): the second half
  // disappeared, at its whole length, the first half is unchanged, and leaving the view is no
  // density decision either.
  const auto clipped = anim::compareFrames(anim::snapshotOf(movedFrameOf(a, all), st),
                                           anim::snapshotOf(movedFrameOf(every(0.f, 19.f, 14), all), st));
  EXPECT_NEAR(clipped.toggledPx, 0.5 * lengthA, 2 * 2.5);
  EXPECT_NEAR(clipped.poppingPx, 0.5 * lengthA * st.lineOpacity(1.f), 2 * 2.5);
  EXPECT_LT(clipped.poppingVPx, 1e-3);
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

// The ratios of the targets: each setting's total over the one it is measured against,
// the temporal run's toggles and near/far, and 0 (not a division by 0) where nothing popped.
TEST(Coherence, RatiosAreEachSettingOverItsBaseline) {
  std::vector<anim::CoherenceRun> runs(3);
  runs[0].totalPoppingVPx = 200, runs[0].totalPoppingPx = 400, runs[0].totalAbruptPx = 100;
  runs[1].totalPoppingVPx = 100, runs[1].totalPoppingPx = 300, runs[1].totalAbruptPx = 5, runs[1].meanTogglePercent = 3;
  runs[2].totalPoppingVPx = 40, runs[2].totalPoppingPx = 150, runs[2].meanTogglePercent = 0.5;
  runs[2].nearInk = 0.3, runs[2].farInk = 0.1;
  const anim::CoherenceRatios q = anim::coherenceRatios(runs);
  EXPECT_DOUBLE_EQ(q.poppingW5OverBinary, 0.5);
  EXPECT_DOUBLE_EQ(q.poppingTemporalOverW5, 0.4);
  EXPECT_DOUBLE_EQ(q.poppingOpacityW5OverBinary, 0.75);
  EXPECT_DOUBLE_EQ(q.poppingOpacityTemporalOverW5, 0.5);
  EXPECT_DOUBLE_EQ(q.abruptW5OverBinary, 0.05);
  EXPECT_DOUBLE_EQ(q.toggleRatePercent, 0.5);
  EXPECT_DOUBLE_EQ(q.toggleRatePercentW5, 3);
  EXPECT_DOUBLE_EQ(q.nearOverFar, 3);
  runs[0] = {};
  EXPECT_EQ(anim::coherenceRatios(runs).poppingW5OverBinary, 0.0);
}

TEST(Coherence, TheFiltersDrawingThresholdIsTheFrameSpecs) {
  EXPECT_EQ(lines::TemporalVisibility{}.drawThreshold, frame::FrameSpec{}.minVisibility);
}
