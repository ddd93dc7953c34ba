#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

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

namespace sf::lines {
namespace {
// The degree of visibility as the paper states it, one window pixel at a time: the count of the
// path's id in the w x w window over the pixels a straight capsule through the sample along its
// run would cover (the reference for the vectorised window of visibility.cpp).
std::vector<float> degreeOneByOne(const ScreenSamples& s, const std::vector<std::uint8_t>& visible,
                                  const std::vector<float>& widthPx, const IdImageView& pri, const DensityOptions& opt) {
  std::vector<float> v(s.size(), 0.f);
  const int half = opt.windowPx / 2;
  for (std::size_t p = 0; p < s.pathCount(); ++p)
    for (std::uint32_t i = s.pathSampleStart[p]; i < s.pathSampleStart[p + 1]; ++i) {
      if (!visible[i]) continue;
      std::uint32_t a = i, b = i;  // the sample's visible run
      while (a > s.pathSampleStart[p] && visible[a - 1] && !(s.flags[a] & kSampleBreakBefore)) --a;
      while (b + 1 < s.pathSampleStart[p + 1] && visible[b + 1] && !(s.flags[b + 1] & kSampleBreakBefore)) ++b;
      if (a == b) continue;
      const std::size_t i0 = i > a ? i - 1 : i, i1 = i < b ? i + 1 : i;
      glm::vec2 d = s.pixel[i1] - s.pixel[i0];
      const float dl = glm::length(d);
      d = dl > 0.f ? d / dl : glm::vec2(1.f, 0.f);
      const glm::vec2 c0 = s.pixel[i] - d * (s.arcPx[i] - s.arcPx[a]), seg = d * (s.arcPx[b] - s.arcPx[a]);
      const float segLen2 = glm::dot(seg, seg);
      const float r = std::max(0.5f * std::max(widthPx[i], opt.minWidthPx) - opt.edgeTolerancePx, 0.f);
      const int px = static_cast<int>(std::floor(s.pixel[i].x)), py = static_cast<int>(std::floor(s.pixel[i].y));
      int count = 0, expected = 0;
      for (int y = std::max(0, py - half); y <= std::min(pri.height - 1, py + half); ++y)
        for (int x = std::max(0, px - half); x <= std::min(pri.width - 1, px + half); ++x) {
          count += pri.at(x, y) == s.pathId[i] ? 1 : 0;
          const glm::vec2 c(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
          const float t = segLen2 > 0.f ? std::clamp(glm::dot(c - c0, seg) / segLen2, 0.f, 1.f) : 0.f;
          const glm::vec2 q = c0 + seg * t - c;
          expected += glm::dot(q, q) <= r * r ? 1 : 0;
        }
      if (count == 0) continue;
      v[i] = std::min(1.f, static_cast<float>(count) / static_cast<float>(std::max(expected, 1)));
    }
  return v;
}
}  // namespace

TEST(DegreeOfVisibility, EqualsTheWindowCountedPixelByPixelInsideAndAtTheImagesEdge) {
  const int W = 120, H = 80;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> X(-3.f, W + 3.f), Y(-3.f, H + 3.f), A(0.f, 6.2832f), Wd(0.5f, 9.f), U(0.f, 1.f);
  ScreenSamples s;
  std::vector<std::uint8_t> visible;
  std::vector<float> width;
  for (int p = 0; p < 400; ++p) {  // short straight paths, some along the image's edges
    glm::vec2 at(X(rng), Y(rng));
    if (p % 7 == 0) at.x = 0.5f + U(rng);
    if (p % 11 == 0) at.y = H - 1.f - U(rng);
    const float a = A(rng);
    const glm::vec2 dir(std::cos(a), std::sin(a));
    const int n = 2 + p % 9;
    for (int k = 0; k < n; ++k) {
      s.pixel.push_back(at + dir * (2.f * static_cast<float>(k)));
      s.arcPx.push_back(2.f * static_cast<float>(k));
      s.pathId.push_back(s.firstPathId + static_cast<std::uint32_t>(p));
      s.flags.push_back(k == 0 || (k == 4 && p % 3 == 0) ? kSampleBreakBefore : 0);
      s.depth.push_back(1.f);
      s.world.push_back(glm::vec3(0.f));
      visible.push_back(U(rng) < 0.85f ? 1 : 0);
      width.push_back(k % 3 == 0 ? std::round(Wd(rng)) : Wd(rng));
    }
    s.pathSampleStart.push_back(static_cast<std::uint32_t>(s.pixel.size()));
  }
  for (std::size_t i = 0; i < s.size(); ++i) {  // outside the image: not visible (as the item test leaves them)
    const glm::vec2 q = s.pixel[i];
    if (q.x < 0.f || q.y < 0.f || q.x >= static_cast<float>(W) || q.y >= static_cast<float>(H)) visible[i] = 0;
  }
  // A priority buffer: the paths drawn at their widths, in their order, then a fifth of its pixels
  // scattered with other ids.
  cv::Mat pri = cv::Mat::zeros(H, W, CV_32SC1);
  std::vector<IdCapsule> caps;
  for (std::size_t p = 0; p < s.pathCount(); ++p)
    for (std::uint32_t i = s.pathSampleStart[p]; i + 1 < s.pathSampleStart[p + 1]; ++i)
      caps.push_back({s.pixel[i], s.pixel[i + 1], 0.5f * width[i], 0.5f * width[i + 1], s.pathId[i]});
  drawCapsules(pri, caps);
  std::uniform_int_distribution<int> id(0, 460);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (U(rng) < 0.2f) pri.at<std::int32_t>(y, x) = id(rng);
  for (int w : {5, 3, 7, 1}) {
    DensityOptions opt;
    opt.windowPx = w;
    const std::vector<float> want = degreeOneByOne(s, visible, width, viewOf(pri), opt);
    const std::vector<float> got = degreeOfVisibility(s, visible, width, viewOf(pri), opt);
    ASSERT_EQ(got.size(), want.size());
    int differ = 0, nonZero = 0;
    for (std::size_t i = 0; i < got.size(); ++i) {
      differ += got[i] != want[i] ? 1 : 0;
      nonZero += got[i] > 0.f ? 1 : 0;
    }
    EXPECT_EQ(differ, 0) << "window " << w;
    EXPECT_GT(nonZero, 100) << "window " << w << ": too few samples see their own id to test anything";
  }
}

}  // namespace sf::lines
