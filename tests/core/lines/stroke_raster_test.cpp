// lines::drawStrokes, the CPU strokes: what the anti-aliased, textured strokes must be.
#include <gtest/gtest.h>

#include "sf/lines/stroke_raster.h"
#include "sf/style/line_textures.h"

using namespace sf;

namespace {
struct Fixture {
  lines::StrokeTexture solid = lines::makeStrokeTexture(style::makeLineTexture(style::LineTexture::Solid));
  lines::StrokeTexture dashed = lines::makeStrokeTexture(style::makeLineTexture(style::LineTexture::Dashed));
};

cv::Mat draw(const std::vector<std::vector<lines::StrokePoint>>& strokes, const lines::StrokeTexture& tex,
             const lines::StrokeTexture* weak = nullptr) {
  std::vector<lines::StrokePoint> pts;
  std::vector<std::uint32_t> start{0};
  for (const auto& s : strokes) {
    pts.insert(pts.end(), s.begin(), s.end());
    start.push_back(static_cast<std::uint32_t>(pts.size()));
  }
  cv::Mat cov = cv::Mat::zeros(120, 200, CV_8UC1);
  lines::drawStrokes(cov, pts, start, {&tex, weak ? weak : &tex, 128.f});
  return cov;
}
}  // namespace

TEST(StrokeRaster, MipChainHalvesToOneTexel) {
  Fixture f;
  ASSERT_GE(f.solid.levels.size(), 9u);  // 256 x 32 down to 1 x 1
  EXPECT_EQ(f.solid.levels.back().total(), 1u);
  EXPECT_EQ(lines::strokeTextureLevel(256, 32, 128.f, 8.f), 1);   // along decides: 2 texels / px
  EXPECT_EQ(lines::strokeTextureLevel(256, 32, 128.f, 0.5f), 5);  // across decides: 32 texels / px
}

TEST(StrokeRaster, CoverageIsFullInsideAndFadesOverHalfAPixelOutside) {
  Fixture f;
  const float hw = 2.f;
  cv::Mat c = draw({{{{20.f, 60.f}, hw, 1.f, 0.f, 0.f}, {{180.f, 60.f}, hw, 1.f, 0.f, 160.f}}}, f.solid);
  // Pixel centres at y + 0.5: rows 58..61 lie within 1.5 px of y = 60: full; row 57 and 62 at
  // 2.5 px: coverage hw + 0.5 - 2.5 = 0; nothing beyond.
  for (int y = 58; y <= 61; ++y) EXPECT_GE(c.at<std::uint8_t>(y, 100), 250) << y;
  EXPECT_EQ(c.at<std::uint8_t>(56, 100), 0);
  EXPECT_EQ(c.at<std::uint8_t>(63, 100), 0);
  EXPECT_EQ(cv::countNonZero(c.colRange(0, 17)), 0) << "nothing before the start cap";
  // Half the opacity halves the coverage.
  cv::Mat h = draw({{{{20.f, 60.f}, hw, 0.5f, 0.f, 0.f}, {{180.f, 60.f}, hw, 0.5f, 0.f, 160.f}}}, f.solid);
  EXPECT_NEAR(h.at<std::uint8_t>(60, 100), 128, 2);
}

TEST(StrokeRaster, CrossingsTakeTheMaximumNotTheSum) {
  Fixture f;
  cv::Mat c = draw({{{{20.f, 60.f}, 2.f, 0.6f, 0.f, 0.f}, {{180.f, 60.f}, 2.f, 0.6f, 0.f, 160.f}},
                    {{{100.f, 10.f}, 2.f, 0.6f, 0.f, 0.f}, {{100.f, 110.f}, 2.f, 0.6f, 0.f, 100.f}}},
                   f.solid);
  EXPECT_NEAR(c.at<std::uint8_t>(60, 100), 153, 2);  // 0.6, not 1.2
}

TEST(StrokeRaster, TextureFollowsArcLengthAndTheMixPicksTheWeakOne) {
  Fixture f;
  auto stroke = [](float arc0, float mix) {
    return std::vector<lines::StrokePoint>{{{20.f, 60.f}, 1.5f, 1.f, mix, arc0}, {{180.f, 60.f}, 1.5f, 1.f, mix, arc0 + 160.f}};
  };
  const cv::Mat a = draw({stroke(0.f, 1.f)}, f.solid, &f.dashed);
  const cv::Mat b = draw({stroke(128.f, 1.f)}, f.solid, &f.dashed);  // one period later: the same
  const cv::Mat shifted = draw({stroke(40.f, 1.f)}, f.solid, &f.dashed);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
  EXPECT_GT(cv::countNonZero(a != shifted), 50) << "dashes move with the arc length";
  const cv::Mat solid = draw({stroke(0.f, 0.f)}, f.solid, &f.dashed);
  int gapsDashed = 0, gapsSolid = 0;
  for (int x = 30; x < 170; ++x) {
    gapsDashed += a.at<std::uint8_t>(60, x) < 64;
    gapsSolid += solid.at<std::uint8_t>(60, x) < 64;
  }
  EXPECT_GT(gapsDashed, 20);
  EXPECT_EQ(gapsSolid, 0);
}
