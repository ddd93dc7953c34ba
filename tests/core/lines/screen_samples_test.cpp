#include <gtest/gtest.h>

#include "lines_test_util.h"
#include "sf/lines/screen_samples.h"

namespace sf::lines {
namespace {

TEST(ScreenSamples, FixedScreenSpacingAlongAProjectedPath) {
  const test::PlaneView view;
  LinePaths p;
  view.addLine(p, {50.f, 100.5f}, {250.f, 100.5f});
  SampleOptions opt;
  opt.spacingPx = 2.f;
  const ScreenSamples s = sampleScreenPaths(p, view.cam, view.width, view.height, opt);
  ASSERT_EQ(s.pathCount(), 1u);
  ASSERT_EQ(s.size(), 101u);  // 200 px at 2 px: both ends and 99 in between
  EXPECT_EQ(s.flags.front(), kSampleBreakBefore | kSampleCorner);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(s.pixel[i].x, 50.f + 2.f * static_cast<float>(i), 1e-2f);
    EXPECT_NEAR(s.pixel[i].y, 100.5f, 1e-2f);
    EXPECT_NEAR(s.arcPx[i], 2.f * static_cast<float>(i), 1e-2f);
    EXPECT_NEAR(s.depth[i], 10.f, 1e-3f);
    EXPECT_EQ(s.pathId[i], 1u);
  }
  // World positions (what the 3D focus models read) run from the path's first point to its last.
  EXPECT_LT(glm::distance(s.world.front(), p.points.front()), 1e-4f);
  EXPECT_LT(glm::distance(s.world.back(), p.points.back()), 1e-4f);
}

TEST(ScreenSamples, KeepsArcLengthAcrossVerticesAndIdsFollowFirstPathId) {
  const test::PlaneView view;
  LinePaths p;
  const glm::vec3 pts[3] = {view.world(10, 10), view.world(110, 10), view.world(110, 60)};
  p.addPath(pts, kCrease, 0, false);
  const ScreenSamples s = sampleScreenPaths(p, view.cam, view.width, view.height, {}, 7);
  EXPECT_EQ(s.firstPathId, 7u);
  EXPECT_EQ(s.pathId.front(), 7u);
  EXPECT_NEAR(s.arcPx.back(), 150.f, 1e-2f);
  std::size_t corners = 0, breaks = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    corners += (s.flags[i] & kSampleCorner) ? 1 : 0;
    breaks += (s.flags[i] & kSampleBreakBefore) ? 1 : 0;
    if (i) {
      EXPECT_GT(s.arcPx[i], s.arcPx[i - 1]);
    }
  }
  EXPECT_EQ(corners, 3u);
  EXPECT_EQ(breaks, 1u);
}

TEST(ScreenSamples, ClipsToTheViewportWithAMargin) {
  const test::PlaneView view;
  LinePaths p;
  view.addLine(p, {-1000.f, 50.5f}, {1400.f, 50.5f});
  SampleOptions opt;
  opt.marginPx = 8.f;
  const ScreenSamples s = sampleScreenPaths(p, view.cam, view.width, view.height, opt);
  ASSERT_GT(s.size(), 0u);
  EXPECT_NEAR(s.pixel.front().x, -8.f, 1e-2f);
  EXPECT_NEAR(s.pixel.back().x, 408.f, 1e-2f);
  EXPECT_NEAR(s.arcPx.front(), 992.f, 0.1f);  // arc length counts the clipped-off part
  EXPECT_LE(s.size(), 210u);
}

TEST(ScreenSamples, PathsBehindTheEyeGiveNoSamples) {
  const test::PlaneView view;
  LinePaths p;
  const glm::vec3 pts[2] = {{0.f, 0.f, 20.f}, {1.f, 0.f, 20.f}};
  p.addPath(pts, kCrease, 0, false);
  const ScreenSamples s = sampleScreenPaths(p, view.cam, view.width, view.height);
  EXPECT_EQ(s.size(), 0u);
  EXPECT_EQ(s.pathCount(), 1u);
}

// A sample's coordinate on its path names the same point in any view: vertex index plus the
// fraction to the next vertex, in world space; increasing along the path; and a second view,
// which samples the path at other points, gives coordinates of the same points of the path.
TEST(ScreenSamples, EachSampleNamesItsPointOfThePathInAnyView) {
  const test::PlaneView view;
  LinePaths p;
  const glm::vec3 pts[3] = {view.world(10, 10), view.world(110, 10), view.world(110, 60)};
  p.addPath(pts, kCrease, 0, false);
  scene::Camera turned = view.cam;
  turned.eye = {3.f, 2.f, 9.f};
  for (const scene::Camera& cam : {view.cam, turned}) {
    const ScreenSamples s = sampleScreenPaths(p, cam, view.width, view.height);
    ASSERT_EQ(s.along.size(), s.size());
    ASSERT_GT(s.size(), 10u);
    EXPECT_DOUBLE_EQ(s.along.front(), 0.0);
    EXPECT_NEAR(s.along.back(), 2.0, 1e-6);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (i) {
        EXPECT_GT(s.along[i], s.along[i - 1]);
      }
      const auto k = std::min<std::size_t>(static_cast<std::size_t>(s.along[i]), 1);
      const auto t = static_cast<float>(s.along[i] - static_cast<double>(k));
      EXPECT_LT(glm::distance(s.world[i], glm::mix(pts[k], pts[k + 1], t)), 1e-4f) << i;
    }
  }
}

TEST(ScreenSamples, AppendKeepsIdsContiguous) {
  const test::PlaneView view;
  LinePaths a, b;
  view.addLine(a, {10, 10}, {20, 10});
  view.addLine(a, {10, 20}, {20, 20});
  view.addLine(b, {10, 30}, {20, 30});
  ScreenSamples s = sampleScreenPaths(a, view.cam, view.width, view.height);
  appendSamples(s, sampleScreenPaths(b, view.cam, view.width, view.height, {}, 3));
  ASSERT_EQ(s.pathCount(), 3u);
  EXPECT_EQ(s.pathId[s.begin(3)], 3u);
  EXPECT_EQ(s.end(3), s.size());
}

}  // namespace
}  // namespace sf::lines
