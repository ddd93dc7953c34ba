// Continuous visibility (beyond the paper, after Cole & Finkelstein 2010): the depth test of line
// samples against the polygons' depth in their 2 x 2 footprint, and the filter of the visibility
// bits along a path (gaps closed only where only just hidden, slivers dropped), on synthetic
// depth images and hand-set bits with known answers.
#include <random>

#include <gtest/gtest.h>

#include "lines_test_util.h"
#include "sf/lines/continuous_visibility.h"
#include "sf/lines/visibility.h"

namespace sf::lines {
namespace {

// Window depth of a view depth z for the PlaneView camera (near 0.1, far 100).
float windowDepth(float z) {
  const float n = 0.1f, f = 100.f;
  return 0.5f * ((f + n) / (f - n) - 2.f * f * n / (f - n) / z) + 0.5f;
}

ScreenSamples horizontalLine(const test::PlaneView& view, float x0, float x1, float y) {
  LinePaths p;
  view.addLine(p, {x0, y}, {x1, y});
  return sampleScreenPaths(p, view.cam, view.width, view.height);
}

TEST(SurfaceDepth, LineOnItsFaceIsVisibleBehindAnOccluderHiddenAndJustBehindClosable) {
  const test::PlaneView view;
  const ScreenSamples s = horizontalLine(view, 20.5f, 180.5f, 50.5f);  // on the z = 0 plane: view depth 10
  cv::Mat depth(view.height, view.width, CV_32FC1, cv::Scalar(windowDepth(10.f)));
  depth(cv::Rect(60, 0, 20, view.height)).setTo(windowDepth(9.95f));   // 0.5 % in front: only just hidden
  depth(cv::Rect(100, 0, 300, view.height)).setTo(windowDepth(5.f));   // an occluder from x = 100 on
  depth(cv::Rect(160, 48, 5, 5)).setTo(1.f);                           // a hole in it: nothing there
  const std::vector<std::uint8_t> t = testSurfaceDepth(s, depth, 0.1f, 100.f);
  ASSERT_EQ(t.size(), s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const float x = s.pixel[i].x;
    int want = -1;
    if (x < 59.4f || (x > 80.6f && x < 99.4f)) want = 2;
    else if (x > 60.6f && x < 79.4f) want = 1;
    else if (x > 100.6f && (x < 159.4f || x > 165.6f)) want = 0;
    else if (x > 160.6f && x < 164.4f) want = 2;  // the footprint sees through the hole
    if (want >= 0) {
      EXPECT_EQ(t[i], want) << "x = " << x;
    }
  }
  // At the occluder's edge the footprint decides: visible while a pixel centre beside it is not covered.
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.pixel[i].x > 99.4f && s.pixel[i].x < 100.5f) {
      EXPECT_EQ(t[i], 2) << s.pixel[i].x;
    }
}

TEST(SurfaceDepth, SamplesOutsideTheImageAreHidden) {
  const test::PlaneView view;
  const ScreenSamples s = horizontalLine(view, -6.f, 10.f, 50.5f);
  cv::Mat depth(view.height, view.width, CV_32FC1, cv::Scalar(1.f));
  const std::vector<std::uint8_t> t = testSurfaceDepth(s, depth, 0.1f, 100.f);
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(t[i], s.pixel[i].x < 0.f ? 0 : 2) << s.pixel[i].x;
}

TEST(RunFilter, ClosesShortGapsOnlyWhereClosableAndDropsSlivers) {
  const test::PlaneView view;
  ScreenSamples s = horizontalLine(view, 20.5f, 220.5f, 50.5f);  // 101 samples, 2 px apart
  ASSERT_EQ(s.size(), 101u);
  std::vector<std::uint8_t> flags(s.size(), 1), closable(s.size(), 1);
  flags[10] = 0;                                    // one hidden sample: a 4-px gap, closed
  flags[30] = flags[31] = 0;                        // two: 6 px, closed
  flags[50] = flags[51] = flags[52] = 0;            // three: 8 px, kept
  flags[70] = 0, closable[70] = 0;                  // hidden for real: kept
  flags[79] = 0, closable[79] = 0;                  // a one-sample sliver at 80 between two real gaps
  flags[81] = 0, closable[81] = 0;
  const RunFilterCounts n = closeGapsAndDropSlivers(s, flags, closable, {6.f, 3.f});
  EXPECT_EQ(n.gapsClosed, 2u);
  EXPECT_EQ(n.runsDropped, 1u);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool hidden = (i >= 50 && i <= 52) || i == 70 || (i >= 79 && i <= 81);
    EXPECT_EQ(flags[i], hidden ? 0 : 1) << i;
  }
}

TEST(RunFilter, KeepsAShortPathWholeAndNeverBridgesABreak) {
  const test::PlaneView view;
  LinePaths p;
  view.addLine(p, {50.5f, 20.5f}, {52.5f, 20.5f});  // a 2-px path: a detail, not a sliver
  // A path that leaves the view (beyond the 2-px margin) and comes back: a break between.
  const glm::vec3 pts[3] = {view.world(10.f, 100.f), view.world(-30.f, 120.f), view.world(10.f, 140.f)};
  p.addPath(pts, kCrease, 0, false);
  const ScreenSamples s = sampleScreenPaths(p, view.cam, view.width, view.height, {2.f, 2.f});
  std::vector<std::uint8_t> flags(s.size(), 1);
  const RunFilterCounts n = closeGapsAndDropSlivers(s, flags, {}, {6.f, 3.f});
  EXPECT_EQ(n.runsDropped, 0u);
  for (std::uint32_t i = s.begin(1); i < s.end(1); ++i) EXPECT_EQ(flags[i], 1);
  // The samples beside the break hidden: never closed across it, however long a gap may be.
  std::uint32_t brk = 0;
  for (std::uint32_t i = s.begin(2) + 1; i < s.end(2); ++i)
    if (s.flags[i] & kSampleBreakBefore) brk = i;
  ASSERT_GT(brk, s.begin(2) + 2);
  ASSERT_LT(brk + 2, s.end(2));
  flags[brk - 1] = flags[brk] = 0;
  closeGapsAndDropSlivers(s, flags, {}, {1000.f, 0.f});
  EXPECT_EQ(flags[brk - 1], 0) << "closed across a break";
  EXPECT_EQ(flags[brk], 0) << "closed across a break";
}

}  // namespace
}  // namespace sf::lines

namespace sf::lines {

// On a frame large enough for the per-path passes to run over blocks of paths in parallel
// (path_blocks.h: 262,144 samples or more), the run filter and the runs equal what each path gives
// on its own (a frame of one path, which runs on one thread), in path order.
TEST(RunFilter, ALargeFrameFiltersEachPathAsItWouldAlone) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> U(0.f, 1.f);
  ScreenSamples s;
  std::vector<std::uint8_t> flags, closable;
  for (int p = 0; s.size() < 300000; ++p) {
    const int n = 1 + static_cast<int>(U(rng) * 40.f);
    float arc = 0.f;
    for (int k = 0; k < n; ++k) {
      s.pixel.push_back(glm::vec2(static_cast<float>(k), static_cast<float>(p % 500)));
      s.arcPx.push_back(arc);
      arc += 0.5f + 3.f * U(rng);
      s.pathId.push_back(s.firstPathId + static_cast<std::uint32_t>(p));
      s.flags.push_back(k == 0 || U(rng) < 0.05f ? kSampleBreakBefore : 0);
      flags.push_back(U(rng) < 0.6f ? 1 : 0);
      closable.push_back(U(rng) < 0.8f ? 1 : 0);
    }
    s.pathSampleStart.push_back(static_cast<std::uint32_t>(s.size()));
  }
  ASSERT_GE(s.size(), 262144u);
  const RunFilterOptions opt;
  std::vector<std::uint8_t> whole = flags;
  const RunFilterCounts n = closeGapsAndDropSlivers(s, whole, closable, opt);
  const std::vector<SampleRun> runs = visibleRuns(s, whole, 2);

  RunFilterCounts sum;
  std::vector<SampleRun> want;
  for (std::size_t p = 0; p < s.pathCount(); ++p) {
    const std::uint32_t b = s.pathSampleStart[p], e = s.pathSampleStart[p + 1];
    ScreenSamples one;  // path p alone, keeping its id
    one.firstPathId = s.firstPathId + static_cast<std::uint32_t>(p);
    one.pixel.assign(s.pixel.begin() + b, s.pixel.begin() + e);
    one.arcPx.assign(s.arcPx.begin() + b, s.arcPx.begin() + e);
    one.pathId.assign(s.pathId.begin() + b, s.pathId.begin() + e);
    one.flags.assign(s.flags.begin() + b, s.flags.begin() + e);
    one.pathSampleStart = {0, e - b};
    std::vector<std::uint8_t> f(flags.begin() + b, flags.begin() + e), c(closable.begin() + b, closable.begin() + e);
    const RunFilterCounts k = closeGapsAndDropSlivers(one, f, c, opt);
    sum.gapsClosed += k.gapsClosed;
    sum.runsDropped += k.runsDropped;
    for (std::uint32_t i = 0; i < e - b; ++i) ASSERT_EQ(whole[b + i], f[i]) << "path " << p << " sample " << i;
    for (const SampleRun& r : visibleRuns(one, f, 2)) want.push_back({b + r.first, b + r.last, r.pathId});
  }
  EXPECT_EQ(n.gapsClosed, sum.gapsClosed);
  EXPECT_EQ(n.runsDropped, sum.runsDropped);
  EXPECT_GT(n.gapsClosed, 1000u);
  EXPECT_GT(n.runsDropped, 1000u);
  ASSERT_EQ(runs.size(), want.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    EXPECT_EQ(runs[k].first, want[k].first) << k;
    EXPECT_EQ(runs[k].last, want[k].last) << k;
    EXPECT_EQ(runs[k].pathId, want[k].pathId) << k;
  }
}

}  // namespace sf::lines
