// Cole et al. 2006, §3.3 / issue 3 "what it must show" 2 and 3, on synthetic fields of lines.
#include <algorithm>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "lines_test_util.h"
#include "sf/lines/line_frame.h"

namespace sf::lines {
namespace {

constexpr int kW = 400, kH = 200;

// Horizontal parallel lines `spacing` px apart across the whole image, unoccluded.
struct Field {
  test::PlaneView view{kW, kH};
  LinePaths paths;
  ScreenSamples samples;
  cv::Mat item;
  explicit Field(float spacing, float x0 = 0.f, float x1 = static_cast<float>(kW - 1)) {
    for (float y = 4.5f; y < static_cast<float>(kH) - 4.f; y += spacing) view.addLine(paths, {x0, y}, {x1, y});
    samples = sampleScreenPaths(paths, view.cam, kW, kH);
    item = cv::Mat(kH, kW, CV_32SC1, cv::Scalar(0));
    std::vector<std::uint32_t> order(paths.pathCount());
    std::iota(order.begin(), order.end(), 0u);
    drawPathsIntoIdImage(item, samples, std::vector<float>(samples.size(), 1.f), order);
  }
  // Priorities in a fixed pseudo-random order (an arbitrary mix of path importance).
  std::vector<float> shuffledPriority() const {
    std::vector<float> p(paths.pathCount());
    std::iota(p.begin(), p.end(), 0.f);
    std::mt19937 rng(12345);
    std::shuffle(p.begin(), p.end(), rng);
    return p;
  }
};

// Density transfer: narrow priority-buffer lines (dense) at high emphasis, wide (sparse) at low.
float widthOf(float e) { return 9.f + (1.f - 9.f) * e; }

// Sum of v over the samples in [x0, x1): drawn line pixels (opacity-weighted) per strip.
double densityIn(const Field& f, const LineFrame& fr, float x0, float x1) {
  double sum = 0.0;
  for (std::size_t i = 0; i < f.samples.size(); ++i)
    if (f.samples.pixel[i].x >= x0 && f.samples.pixel[i].x < x1) sum += fr.v[i];
  return sum;
}

LineFrame run(const Field& f, const EmphasisFn& e, const WidthFn& w) {
  return evaluateLineFrame(f.samples, f.shuffledPriority(), viewOf(f.item), e, w);
}

const EmphasisFn kFocusLeft = [](const glm::vec2& px, const glm::vec3&) { return std::clamp(1.f - px.x / kW * 1.25f, 0.f, 1.f); };
const EmphasisFn kFocusRight = [](const glm::vec2& px, const glm::vec3&) { return std::clamp((px.x / kW - 0.2f) * 1.25f, 0.f, 1.f); };

TEST(PriorityBuffer, DensityIsHigherNearTheFocus) {
  const Field f(3.f);
  const LineFrame fr = run(f, kFocusLeft, widthOf);
  const double nearF = densityIn(f, fr, 0.f, 100.f), farF = densityIn(f, fr, 300.f, 400.f);
  EXPECT_GE(nearF, 2.0 * farF) << "near " << nearF << " far " << farF;
}

TEST(PriorityBuffer, DensityRelationFlipsWithTheFocus) {
  const Field f(3.f);
  const LineFrame fr = run(f, kFocusRight, widthOf);
  const double left = densityIn(f, fr, 0.f, 100.f), right = densityIn(f, fr, 300.f, 400.f);
  EXPECT_GE(right, 2.0 * left) << "left " << left << " right " << right;
}

TEST(PriorityBuffer, UniformWidthShowsNoDensityDifference) {
  const Field f(3.f);
  const LineFrame fr = run(f, kFocusLeft, [](float) { return 4.f; });
  const double left = densityIn(f, fr, 0.f, 100.f), right = densityIn(f, fr, 300.f, 400.f);
  ASSERT_GT(left, 0.0);
  EXPECT_NEAR(right / left, 1.0, 0.1) << "left " << left << " right " << right;
}

TEST(PriorityBuffer, FullyVisibleIsolatedLineHasVOne) {
  const Field f(20.f);  // far apart: no line overwrites another, even at 9 px
  const LineFrame constant = run(f, kFocusLeft, [](float) { return 5.f; });
  for (std::size_t i = 0; i < f.samples.size(); ++i) ASSERT_EQ(constant.v[i], 1.f) << "sample " << i;
  // Widths varying along the line: the expected count assumes the sample's own width across the
  // window, so a pixel row at the swath's edge may come and go.
  const LineFrame varying = run(f, kFocusLeft, widthOf);
  for (std::size_t i = 0; i < f.samples.size(); ++i) ASSERT_GE(varying.v[i], 0.9f) << "sample " << i << " at " << f.samples.pixel[i].x << "," << f.samples.pixel[i].y << " w " << varying.priorityWidthPx[i];
}

TEST(PriorityBuffer, WiderLinesThinOutNeighbours) {
  const Field f(4.f);
  const auto narrow = run(f, nullptr, [](float) { return 1.f; });
  const auto wide = run(f, nullptr, [](float) { return 8.f; });
  const double vn = std::accumulate(narrow.v.begin(), narrow.v.end(), 0.0);
  const double vw = std::accumulate(wide.v.begin(), wide.v.end(), 0.0);
  EXPECT_NEAR(vn / static_cast<double>(f.samples.size()), 1.0, 1e-6);
  EXPECT_LT(vw, 0.6 * vn);
}

TEST(PriorityBuffer, LongerPathsSurviveWhereShorterOnesAreThinned) {
  // Alternating long and short lines 4 px apart, drawn 8 px wide with the paper's length
  // priority: the long lines carve their swath over the short ones.
  test::PlaneView view{kW, kH};
  LinePaths paths;
  for (int k = 0; k < 40; ++k) {
    const float y = 10.5f + 4.f * static_cast<float>(k);
    if (k % 2 == 0) view.addLine(paths, {20.f, y}, {380.f, y});
    else view.addLine(paths, {100.f, y}, {300.f, y});
  }
  const ScreenSamples s = sampleScreenPaths(paths, view.cam, kW, kH);
  cv::Mat item(kH, kW, CV_32SC1, cv::Scalar(0));
  std::vector<std::uint32_t> order(paths.pathCount());
  std::iota(order.begin(), order.end(), 0u);
  drawPathsIntoIdImage(item, s, std::vector<float>(s.size(), 1.f), order);
  const LineFrame fr = evaluateLineFrame(s, computePriority(paths), viewOf(item), nullptr,
                                         [](float) { return 8.f; });
  double vLong = 0, vShort = 0;
  std::size_t nLong = 0, nShort = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool isLong = (s.pathId[i] - 1) % 2 == 0;
    const float x = s.pixel[i].x;
    if (x < 110.f || x > 290.f) continue;  // where both kinds overlap
    (isLong ? vLong : vShort) += fr.v[i];
    ++(isLong ? nLong : nShort);
  }
  vLong /= static_cast<double>(nLong);
  vShort /= static_cast<double>(nShort);
  EXPECT_GE(vLong, 0.9);
  EXPECT_LE(vShort, 0.1);
}

TEST(PriorityBuffer, ExpectedCountFollowsTheWindowAtRunEnds) {
  // A short isolated line: its end samples see only half a window of own pixels, which must
  // not read as partial visibility.
  test::PlaneView view{kW, kH};
  LinePaths paths;
  view.addLine(paths, {100.f, 100.5f}, {112.f, 100.5f});
  view.addLine(paths, {100.f, 150.f}, {140.f, 110.f});  // diagonal
  const ScreenSamples s = sampleScreenPaths(paths, view.cam, kW, kH);
  cv::Mat item(kH, kW, CV_32SC1, cv::Scalar(0));
  drawPathsIntoIdImage(item, s, std::vector<float>(s.size(), 1.f), std::vector<std::uint32_t>{0, 1});
  const LineFrame fr = evaluateLineFrame(s, std::vector<float>{1.f, 2.f}, viewOf(item), nullptr,
                                         [](float) { return 3.f; });
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_GE(fr.v[i], 0.85f) << "sample " << i << " of path " << s.pathId[i];
}

TEST(PriorityBuffer, FilterAlongRunsSmoothsButKeepsTheMean) {
  const Field f(3.f);
  const LineFrame fr = run(f, kFocusLeft, widthOf);
  const auto smooth = filterAlongRuns(f.samples, fr.v, fr.visible, 4);
  double rough = 0, flat = 0;
  for (std::size_t i = 1; i < fr.v.size(); ++i) {
    if (f.samples.pathId[i] != f.samples.pathId[i - 1]) continue;
    rough += (fr.v[i] - fr.v[i - 1]) * (fr.v[i] - fr.v[i - 1]);
    flat += (smooth[i] - smooth[i - 1]) * (smooth[i] - smooth[i - 1]);
  }
  EXPECT_LT(flat, 0.5 * rough);
  const double m0 = std::accumulate(fr.v.begin(), fr.v.end(), 0.0), m1 = std::accumulate(smooth.begin(), smooth.end(), 0.0);
  EXPECT_NEAR(m1 / m0, 1.0, 0.05);
}

TEST(PriorityBuffer, HysteresisLimitsTheChangeOfAPathPerFrame) {
  ScreenSamples s;
  s.pathSampleStart = {0, 3};
  s.pixel.assign(3, glm::vec2(0.f));
  std::vector<float> v{1.f, 1.f, 1.f};
  PathHysteresis h;
  h.maxStep = 0.25f;
  h.apply(s, v);
  std::vector<float> drop{0.2f, 0.2f, 0.2f};
  h.apply(s, drop);
  EXPECT_NEAR(drop[0], 0.75f, 1e-5f);
}

}  // namespace
}  // namespace sf::lines
