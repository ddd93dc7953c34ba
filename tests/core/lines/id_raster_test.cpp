// The banded, multi-threaded ID rasterisers of the CPU backend: lines::drawCapsules
// against the plain definition (capsules drawn one after another, a pixel taken when its centre
// lies inside), and lines::drawDepthTestedLines for what a 1-px line must be — gap-free, one pixel
// per major-axis step, on the line, hidden behind nearer depth, nearest wins.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "sf/lines/id_image.h"

using namespace sf;

namespace {
bool inside(const lines::IdCapsule& c, int x, int y, float* tOut) {
  const glm::vec2 p(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
  const glm::vec2 d = c.b - c.a;
  const float dd = glm::dot(d, d);
  const float t = dd > 0.f ? std::clamp(glm::dot(p - c.a, d) * (1.f / dd), 0.f, 1.f) : 0.f;
  const glm::vec2 q = c.a + d * t - p;
  const float rr = c.ra + (c.rb - c.ra) * t;
  *tOut = t;
  return glm::dot(q, q) <= rr * rr;
}

// The plain definition: each capsule in turn over every pixel of the image.
cv::Mat drawnOneByOne(const std::vector<lines::IdCapsule>& caps, int W, int H) {
  cv::Mat ids = cv::Mat::zeros(H, W, CV_32SC1);
  for (const auto& c : caps)
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        float t;
        if (inside(c, x, y, &t)) ids.at<std::int32_t>(y, x) = static_cast<std::int32_t>(c.id);
      }
  return ids;
}

std::vector<lines::IdCapsule> randomCapsules(int n, int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> X(-10.f, static_cast<float>(w) + 10.f), Y(-10.f, static_cast<float>(h) + 10.f),
      L(-40.f, 40.f), R(0.3f, 6.f);
  std::vector<lines::IdCapsule> caps;
  for (int k = 0; k < n; ++k) {
    glm::vec2 a(X(rng), Y(rng));
    glm::vec2 b = k % 7 == 0 ? a : a + glm::vec2(L(rng), L(rng));  // some are discs
    caps.push_back({a, b, R(rng), R(rng), static_cast<std::uint32_t>(k + 1)});
  }
  return caps;
}
}  // namespace

TEST(IdRaster, BandedCapsulesEqualDrawingThemInOrder) {
  const int W = 160, H = 150;  // not a multiple of the 32-row band
  auto caps = randomCapsules(400, W, H, 7);
  const cv::Mat want = drawnOneByOne(caps, W, H);
  cv::Mat got = cv::Mat::zeros(H, W, CV_32SC1);
  lines::drawCapsules(got, caps);
  EXPECT_EQ(cv::countNonZero(want != got), 0);
  EXPECT_GT(cv::countNonZero(got), W * H / 2);  // the test draws something
}

// Each row is drawn over the columns its capsule can reach only (detail::capsuleColumns): on the
// shapes where an interval could come out too short — axis-aligned segments, segments shorter
// than a pixel, pixel centres exactly on the edge, radii below a pixel, long diagonals, tapers —
// the result still equals testing every pixel.
TEST(IdRaster, RowSpansLeaveOutNoPixelTheCapsuleCovers) {
  const int W = 96, H = 90;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> X(-8.f, W + 8.f), Y(-8.f, H + 8.f), L(-90.f, 90.f), R(0.05f, 5.f), U(0.f, 1.f);
  for (int round = 0; round < 6; ++round) {
    std::vector<lines::IdCapsule> caps;
    for (int k = 0; k < 300; ++k) {
      glm::vec2 a(X(rng), Y(rng));
      if (k % 3 == 0) a = glm::round(a) + glm::vec2(0.5f * (k % 2));  // on pixel edges or centres
      glm::vec2 b = a + glm::vec2(L(rng), L(rng));
      switch (k % 6) {
        case 0: b.x = a.x; break;                                // vertical
        case 1: b.y = a.y; break;                                // horizontal
        case 2: b = a + glm::vec2(1e-4f, -2e-4f); break;         // shorter than a pixel
        case 3: b = a + glm::vec2(L(rng)) * glm::vec2(1.f, U(rng) < 0.5f ? 1.f : -1.f); break;  // 45 degrees
        default: break;
      }
      const float ra = k % 5 == 0 ? std::round(R(rng)) + 0.5f : R(rng);  // radii reaching exact centres
      caps.push_back({a, b, ra, k % 4 == 0 ? ra : R(rng), static_cast<std::uint32_t>(k + 1)});
    }
    const cv::Mat want = drawnOneByOne(caps, W, H);
    cv::Mat got = cv::Mat::zeros(H, W, CV_32SC1);
    lines::drawCapsules(got, caps);
    EXPECT_EQ(cv::countNonZero(want != got), 0) << "round " << round;
  }
}

TEST(IdRaster, OnePixelLinesAreGapFreeAndOnTheLine) {
  const int W = 120, H = 110;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> X(5.f, 115.f), Y(5.f, 105.f);
  for (int k = 0; k < 200; ++k) {
    const lines::DepthLine l{{X(rng), Y(rng)}, {X(rng), Y(rng)}, 1.f, 1.f, 7};
    cv::Mat ids = cv::Mat::zeros(H, W, CV_32SC1);
    cv::Mat depth(H, W, CV_32FC1, cv::Scalar(std::numeric_limits<float>::infinity()));
    lines::drawDepthTestedLines(ids, depth, std::span(&l, 1));
    const glm::vec2 d = l.b - l.a;
    const bool xMajor = std::abs(d.x) >= std::abs(d.y);
    // Every major-axis step whose pixel centre lies within [a, b) holds exactly one pixel, within
    // half a pixel of the line across it.
    const float lo = xMajor ? std::min(l.a.x, l.b.x) : std::min(l.a.y, l.b.y);
    const float hi = xMajor ? std::max(l.a.x, l.b.x) : std::max(l.a.y, l.b.y);
    int drawn = 0;
    for (int m = 0; m < (xMajor ? W : H); ++m) {
      const float c = static_cast<float>(m) + 0.5f;
      const int n = xMajor ? cv::countNonZero(ids.col(m)) : cv::countNonZero(ids.row(m));
      if (c < lo || c >= hi) {
        EXPECT_EQ(n, 0) << "step " << m << " outside the line, line " << k;
        continue;
      }
      ASSERT_EQ(n, 1) << "step " << m << " of line " << k;
      ++drawn;
      cv::Point p;
      cv::minMaxLoc(xMajor ? ids.col(m) : ids.row(m), nullptr, nullptr, nullptr, &p);
      const float t = (c - (xMajor ? l.a.x : l.a.y)) / (xMajor ? d.x : d.y);
      const float across = xMajor ? l.a.y + d.y * t : l.a.x + d.x * t;
      EXPECT_LE(std::abs(static_cast<float>(xMajor ? p.y : p.x) + 0.5f - across), 0.5f + 1e-4f);
    }
    EXPECT_NEAR(drawn, hi - lo, 1.01f);
  }
}

TEST(IdRaster, DepthTestedLinesKeepTheNearestAndHideBehindDepth) {
  const int W = 100, H = 80;
  cv::Mat ids = cv::Mat::zeros(H, W, CV_32SC1);
  cv::Mat depth(H, W, CV_32FC1, cv::Scalar(std::numeric_limits<float>::infinity()));
  depth(cv::Rect(50, 0, 50, H)).setTo(5.f);  // an occluder at depth 5 on the right half
  const lines::DepthLine ls[] = {
      {{10.f, 20.f}, {90.f, 20.f}, 6.f, 6.f, 1},   // behind the occluder on the right
      {{10.f, 40.f}, {90.f, 40.f}, 4.f, 4.f, 2},   // in front everywhere
      {{30.f, 5.f}, {30.f, 75.f}, 3.f, 3.f, 3},    // crosses 1 and 2 in front of both
      {{70.f, 5.f}, {70.f, 75.f}, 4.5f, 4.5f, 4},  // crosses 2 (4 < 4.5: 2 keeps the pixel)
  };
  lines::drawDepthTestedLines(ids, depth, ls);
  EXPECT_EQ(ids.at<std::int32_t>(20, 20), 1);
  EXPECT_EQ(ids.at<std::int32_t>(20, 60), 0) << "hidden behind the occluder";
  EXPECT_EQ(ids.at<std::int32_t>(40, 60), 2);
  EXPECT_EQ(ids.at<std::int32_t>(20, 30), 3) << "nearer line drawn later wins";
  EXPECT_EQ(ids.at<std::int32_t>(40, 30), 3);
  EXPECT_EQ(ids.at<std::int32_t>(40, 70), 2) << "farther line drawn later loses";
  EXPECT_EQ(ids.at<std::int32_t>(30, 70), 4);
  EXPECT_FLOAT_EQ(depth.at<float>(40, 70), 4.f);
}
