#include <algorithm>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "sf/lines/priority.h"

namespace sf::lines {
namespace {

LinePaths threePaths() {
  LinePaths p;
  const glm::vec3 a[2] = {{0, 0, 0}, {1, 0, 0}}, b[2] = {{0, 1, 0}, {3, 1, 0}}, c[2] = {{0, 2, 0}, {2, 2, 0}};
  p.addPath(a, kBoundary, 0, false);
  p.addPath(b, kCrease, 0, false);
  p.addPath(c, kCrease, 0, false);
  return p;
}

TEST(Priority, DefaultIsThreeDLengthSoLongerPathsDrawLast) {
  const LinePaths p = threePaths();
  const auto pr = computePriority(p);
  EXPECT_EQ(drawOrderLowToHigh(pr), (std::vector<std::uint32_t>{0, 2, 1}));
}

TEST(Priority, SilhouettesAndBoundariesFirstRankOutlinesAboveLongerCreases) {
  const LinePaths p = threePaths();
  PriorityOptions opt;
  opt.rule = PriorityRule::SilhouettesBoundariesFirst;
  EXPECT_EQ(drawOrderLowToHigh(computePriority(p, opt)), (std::vector<std::uint32_t>{2, 1, 0}));
  // A static crease that is a silhouette in this view joins them (and still ranks by length).
  const std::vector<std::uint8_t> frame{0, 0, kSilhouette};
  EXPECT_EQ(drawOrderLowToHigh(computePriority(p, opt, frame)), (std::vector<std::uint32_t>{1, 0, 2}));
}

TEST(Priority, TiesKeepPathOrder) {
  const std::vector<float> pr{1.f, 1.f, 0.5f, 1.f};
  EXPECT_EQ(drawOrderLowToHigh(pr), (std::vector<std::uint32_t>{2, 0, 1, 3}));
}

// The sort of (priority, path) keys gives the stable sort's order — ties in path order — on one
// thread and, past kParallelDrawOrder paths, on several; for all paths and for a subset.
TEST(Priority, TheDrawOrderIsTheStableSortsOnAnyFrame) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> level(0, 40);  // few distinct values: many ties
  for (std::size_t n : {std::size_t{1000}, 3 * kParallelDrawOrder}) {
    std::vector<float> pr(n);
    for (auto& v : pr) v = 0.25f * static_cast<float>(level(rng));
    std::vector<std::uint32_t> want(n);
    std::iota(want.begin(), want.end(), 0u);
    std::stable_sort(want.begin(), want.end(), [&](std::uint32_t a, std::uint32_t b) { return pr[a] < pr[b]; });
    EXPECT_EQ(drawOrderLowToHigh(pr), want) << n << " paths";
    std::vector<std::uint32_t> some;
    for (std::uint32_t p = 0; p < n; p += 3) some.push_back(p);
    std::vector<std::uint32_t> wantSome = some;
    std::stable_sort(wantSome.begin(), wantSome.end(), [&](std::uint32_t a, std::uint32_t b) { return pr[a] < pr[b]; });
    EXPECT_EQ(drawOrderLowToHigh(pr, some), wantSome) << n << " paths, every third";
  }
}

}  // namespace
}  // namespace sf::lines
