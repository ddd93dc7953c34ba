#include <limits>
#include <numeric>

#include <gtest/gtest.h>

#include "lines_test_util.h"
#include "sf/lines/id_image.h"
#include "sf/lines/visibility.h"

namespace sf::lines {
namespace {

// An item buffer as the GL pass draws it: polygons (a wall at depth wallDepth covering `wall`,
// id 0) and then every path with its id, depth-tested.
struct ItemScene {
  test::PlaneView view;
  LinePaths paths;
  cv::Rect wall;
  float wallDepth = 5.f;  // in front of the z = 0 plane (depth 10)

  std::vector<std::uint8_t> visibility(ScreenSamples* out = nullptr, const ItemBufferOptions& opt = {}) const {
    const ScreenSamples s = sampleScreenPaths(paths, view.cam, view.width, view.height);
    cv::Mat ids(view.height, view.width, CV_32SC1, cv::Scalar(0));
    cv::Mat depth(view.height, view.width, CV_32FC1, cv::Scalar(std::numeric_limits<float>::infinity()));
    depth(wall).setTo(wallDepth);
    std::vector<std::uint32_t> order(paths.pathCount());
    std::iota(order.begin(), order.end(), 0u);
    drawPathsIntoIdImage(ids, s, std::vector<float>(s.size(), 1.f), order, {}, &depth);
    auto vis = testItemBuffer(s, viewOf(ids), opt);
    if (out) *out = s;
    return vis;
  }
};

double visibleFraction(const std::vector<std::uint8_t>& v) {
  return v.empty() ? 0.0 : static_cast<double>(std::accumulate(v.begin(), v.end(), 0)) / static_cast<double>(v.size());
}

TEST(ItemBuffer, UnoccludedLineIsVisible) {
  ItemScene sc;
  sc.view.addLine(sc.paths, {20.f, 100.5f}, {380.f, 100.5f});
  sc.wall = cv::Rect(0, 0, 10, 10);
  EXPECT_EQ(visibleFraction(sc.visibility()), 1.0);
}

TEST(ItemBuffer, LineBehindAWallIsInvisible) {
  ItemScene sc;
  sc.view.addLine(sc.paths, {120.f, 100.5f}, {280.f, 100.5f});
  sc.wall = cv::Rect(100, 50, 200, 100);
  EXPECT_EQ(visibleFraction(sc.visibility()), 0.0);
}

TEST(ItemBuffer, PathHalfBehindAWallIsHalfVisible) {
  ItemScene sc;
  sc.view.addLine(sc.paths, {100.f, 100.5f}, {300.f, 100.5f});
  sc.wall = cv::Rect(200, 0, 200, 200);
  ScreenSamples s;
  const auto vis = sc.visibility(&s);
  EXPECT_NEAR(visibleFraction(vis), 0.5, 0.02);
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(vis[i] != 0, s.pixel[i].x < 200.f) << "x=" << s.pixel[i].x;
}

TEST(ItemBuffer, LineOnItsOwnFaceSurvivesTheDepthOffset) {
  ItemScene sc;
  sc.view.addLine(sc.paths, {100.f, 100.5f}, {300.f, 100.5f});
  sc.wall = cv::Rect(0, 0, 400, 200);
  sc.wallDepth = 10.f * (1.f - 1e-4f);  // the face the line lies on, a hair nearer
  EXPECT_EQ(visibleFraction(sc.visibility()), 1.0);
}

TEST(ItemBuffer, NearerLineHidesTheFartherOneWhereTheyCross) {
  ItemScene sc;
  sc.view.addLine(sc.paths, {100.f, 100.5f}, {300.f, 100.5f});
  const glm::vec3 near[2] = {{sc.view.world(200.5f, 20.f) * 0.5f + glm::vec3(0, 0, 5)},
                             {sc.view.world(200.5f, 180.f) * 0.5f + glm::vec3(0, 0, 5)}};
  sc.paths.addPath(near, kCrease, 0, false);  // at depth 5, projecting onto x = 200.5
  sc.wall = cv::Rect(0, 0, 1, 1);
  ScreenSamples s;
  const auto vis = sc.visibility(&s);
  std::size_t hidden = 0;
  for (std::uint32_t i = s.begin(1); i < s.end(1); ++i) hidden += vis[i] ? 0 : 1;
  EXPECT_GE(hidden, 1u);
  EXPECT_LE(hidden, 2u);
  for (std::uint32_t i = s.begin(2); i < s.end(2); ++i) EXPECT_TRUE(vis[i]);
}

TEST(ItemBuffer, NeighbourhoodOptionToleratesAOnePixelRasterOffset) {
  // The buffer carries the line one row below where the samples fall (another raster rule).
  const test::PlaneView view;
  LinePaths p;
  view.addLine(p, {50.f, 100.5f}, {150.f, 100.5f});
  const ScreenSamples s = sampleScreenPaths(p, view.cam, view.width, view.height);
  cv::Mat ids(view.height, view.width, CV_32SC1, cv::Scalar(0));
  ids(cv::Rect(50, 101, 101, 1)).setTo(1);
  EXPECT_EQ(visibleFraction(testItemBuffer(s, viewOf(ids))), 0.0);
  ItemBufferOptions opt;
  opt.neighbourhoodRadius = 1;
  EXPECT_EQ(visibleFraction(testItemBuffer(s, viewOf(ids), opt)), 1.0);
}

TEST(ItemBuffer, BottomUpViewReadsGlOrder) {
  std::vector<std::uint32_t> buf(4 * 3, 0);
  buf[0] = 9;  // GL row 0 = bottom row
  const IdImageView v = viewOf(buf, 4, 3, /*bottomUp=*/true);
  EXPECT_EQ(v.at(0, 2), 9u);
  EXPECT_EQ(v.at(0, 0), 0u);
}

TEST(VisibleRuns, SplitWhereVisibilityDrops) {
  ItemScene sc;
  sc.view.addLine(sc.paths, {20.f, 100.5f}, {380.f, 100.5f});
  sc.view.addLine(sc.paths, {20.f, 150.5f}, {120.f, 150.5f});
  sc.wall = cv::Rect(150, 0, 100, 120);  // cuts path 1 into two runs, misses path 2
  ScreenSamples s;
  const auto vis = sc.visibility(&s);
  const auto runs = visibleRuns(s, vis);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].pathId, 1u);
  EXPECT_EQ(runs[1].pathId, 1u);
  EXPECT_EQ(runs[2].pathId, 2u);
  EXPECT_LT(s.pixel[runs[0].last].x, 150.f);
  EXPECT_GE(s.pixel[runs[1].first].x, 250.f);
  EXPECT_EQ(runs[2].first, s.begin(2));
  EXPECT_EQ(runs[2].last, s.end(2) - 1);
}

}  // namespace
}  // namespace sf::lines
