#include <cmath>

#include <gtest/gtest.h>

#include "sf/lines/chain_paths.h"

namespace sf::lines {
namespace {

// A polyline of n segments that turns by turnDeg at every inner vertex.
std::vector<glm::vec3> bentPolyline(int n, float turnDeg) {
  std::vector<glm::vec3> v{{0.f, 0.f, 0.f}};
  float heading = 0.f;
  for (int i = 0; i < n; ++i) {
    v.push_back(v.back() + glm::vec3(std::cos(heading), std::sin(heading), 0.f));
    heading += glm::radians(turnDeg);
  }
  return v;
}

std::vector<FeatureEdge> chainOf(std::size_t n) {
  std::vector<FeatureEdge> e;
  for (std::uint32_t i = 0; i + 1 < n; ++i) e.push_back({i, i + 1, kCrease, 0});
  return e;
}

TEST(ChainPaths, ContinuesThroughBendsBelowTheThreshold) {
  const auto v = bentPolyline(10, 20.f);
  ChainOptions opt;
  opt.maxTurnDeg = 30.f;
  const LinePaths p = chainEdges(chainOf(v.size()), v, opt);
  ASSERT_EQ(p.pathCount(), 1u);
  EXPECT_EQ(p.pointCount(0), 11u);
  EXPECT_NEAR(p.length3d[0], 10.f, 1e-4f);
}

TEST(ChainPaths, BreaksAtBendsAboveTheThreshold) {
  const auto v = bentPolyline(10, 20.f);
  ChainOptions opt;
  opt.maxTurnDeg = 15.f;
  EXPECT_EQ(chainEdges(chainOf(v.size()), v, opt).pathCount(), 10u);
}

TEST(ChainPaths, BreaksOnlyAtTheSharpCorner) {
  // Straight run, then a 60° corner, then straight again.
  std::vector<glm::vec3> v{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2.5f, 0.866f, 0}, {3.f, 1.732f, 0}};
  const LinePaths p = chainEdges(chainOf(v.size()), v, {});
  ASSERT_EQ(p.pathCount(), 2u);
  EXPECT_EQ(p.pointCount(0) + p.pointCount(1), 6u);
}

TEST(ChainPaths, ClosedSmoothLoopIsOneClosedPath) {
  std::vector<glm::vec3> v;
  for (int i = 0; i < 24; ++i) {
    const float a = glm::radians(15.f * static_cast<float>(i));
    v.emplace_back(std::cos(a), std::sin(a), 0.f);
  }
  auto e = chainOf(v.size());
  e.push_back({23, 0, kCrease, 0});
  const LinePaths p = chainEdges(e, v, {});
  ASSERT_EQ(p.pathCount(), 1u);
  EXPECT_TRUE(p.closed[0]);
  EXPECT_EQ(p.pointCount(0), 25u);
  EXPECT_EQ(p.pathPoints(0).front(), p.pathPoints(0).back());
}

TEST(ChainPaths, CoincidentDuplicateEdgesCollapseWithTheirKinds) {
  std::vector<glm::vec3> v{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  std::vector<FeatureEdge> e{{0, 1, kCrease, 0}, {1, 2, kCrease, 0}, {1, 0, kAuthored, 0}, {2, 1, kAuthored, 0},
                             {0, 1, kCrease, 0}};
  const LinePaths p = chainEdges(e, v, {});
  ASSERT_EQ(p.pathCount(), 1u);
  EXPECT_EQ(p.pointCount(0), 3u);
  EXPECT_EQ(p.kinds[0], kCrease | kAuthored);
}

TEST(ChainPaths, StraightLineContinuesThroughAJunction) {
  // A ridge 0-1-2 with a gable edge 1-3 meeting it at its middle.
  std::vector<glm::vec3> v{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, -1, 0}};
  std::vector<FeatureEdge> e{{0, 1, kCrease, 0}, {1, 2, kCrease, 0}, {1, 3, kCrease, 0}};
  const LinePaths through = chainEdges(e, v, {});
  ASSERT_EQ(through.pathCount(), 2u);
  EXPECT_EQ(std::max(through.pointCount(0), through.pointCount(1)), 3u);
  ChainOptions valence2;
  valence2.chainThroughJunctions = false;
  EXPECT_EQ(chainEdges(e, v, valence2).pathCount(), 3u);
}

TEST(ChainPaths, DoesNotContinueAcrossComponents) {
  std::vector<glm::vec3> v{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  std::vector<FeatureEdge> e{{0, 1, kCrease, 0}, {1, 2, kCrease, 1}};
  EXPECT_EQ(chainEdges(e, v, {}).pathCount(), 2u);
}

}  // namespace
}  // namespace sf::lines
