// Chen et al., eq. 1 with lazy tile evaluation.
#include "sf/compose/compose.h"

#include <gtest/gtest.h>

#include "compose_fixtures.h"
#include "test_support.h"

using namespace sf::compose;
using sf::test::maxAbsDiff;

namespace {
ComposeOptions threeStyles() {
  ComposeOptions o;
  o.styles = {StyleKind::Original, StyleKind::Desaturate, StyleKind::Lines};
  return o;
}
cv::Mat constant(const cv::Mat& img, float v) { return cv::Mat(img.size(), CV_32F, cv::Scalar(v)); }
}  // namespace

TEST(Compose, AtEachLevelTheOutputIsExactlyThatStyle) {
  const cv::Mat img = sf::test::colourfulImage();
  const ComposeOptions o = threeStyles();
  const auto E = evenLevels(3);
  for (std::size_t i = 0; i < 3; ++i) {
    auto c = compose(img, constant(img, E[i]), o);
    ASSERT_TRUE(c.ok()) << c.error().message;
    StyleInput in;
    in.image = img;
    auto s = renderStyle(o.styles[i], in, constant(img, 1.f), o.settings);
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(maxAbsDiff(*c, *s), 0) << "I = E_" << i << " must give style " << styleName(o.styles[i]);
  }
}

TEST(Compose, BandsAtTheLevelsShowExactlyTheirStyles) {
  const cv::Mat img = sf::test::colourfulImage(120, 60);
  cv::Mat I(img.size(), CV_32F);
  I.colRange(0, 40).setTo(1.f);
  I.colRange(40, 80).setTo(0.5f);
  I.colRange(80, 120).setTo(0.f);
  const ComposeOptions o = threeStyles();
  auto c = compose(img, I, o);
  ASSERT_TRUE(c.ok());
  StyleInput in;
  in.image = img;
  for (int i = 0; i < 3; ++i) {
    auto s = renderStyle(o.styles[static_cast<std::size_t>(i)], in, constant(img, 1.f), o.settings);
    ASSERT_TRUE(s.ok());
    const cv::Rect band(40 * i, 0, 40, 60);
    EXPECT_EQ(maxAbsDiff((*c)(band), (*s)(band)), 0) << "band " << i;
  }
}

TEST(Compose, BetweenLevelsTheOutputBlendsTheTwoNeighbours) {
  const cv::Mat img = sf::test::colourfulImage();
  ComposeOptions o;
  o.styles = {StyleKind::Original, StyleKind::Desaturate};
  auto c = compose(img, constant(img, 0.25f), o);  // W_0 = 0.25, W_1 = 0.75
  ASSERT_TRUE(c.ok());
  StyleInput in;
  in.image = img;
  auto d = renderStyle(StyleKind::Desaturate, in, constant(img, 1.f), o.settings);
  ASSERT_TRUE(d.ok());
  cv::Mat expected;
  cv::addWeighted(img, 0.25, *d, 0.75, 0.0, expected);
  EXPECT_LE(maxAbsDiff(*c, expected), 1);
}

TEST(Compose, KernelOfAZeroWeightStyleDoesNotReachAcross) {
  // Original on the left (I = 1), smoothing on the right (I = 0): the step edge 6 px left of
  // the border must stay sharp; a naive blend of a globally blurred image would smear it.
  const cv::Mat img = sf::test::stepImage(128, 64, 58);
  cv::Mat I = constant(img, 0.f);
  I.colRange(0, 64).setTo(1.f);
  ComposeOptions o;
  o.styles = {StyleKind::Original, StyleKind::Smooth};
  auto c = compose(img, I, o);
  ASSERT_TRUE(c.ok());
  const cv::Rect left(0, 0, 64, 64);
  EXPECT_EQ(maxAbsDiff((*c)(left), img(left)), 0);
}

TEST(Compose, TilingDoesNotChangeTheResult) {
  const cv::Mat img = sf::test::colourfulImage(150, 90);
  cv::Mat I(img.size(), CV_32F);
  for (int y = 0; y < I.rows; ++y)
    for (int x = 0; x < I.cols; ++x) I.at<float>(y, x) = static_cast<float>(x) / 149.f;
  ComposeOptions o;
  o.styles = {StyleKind::Lines, StyleKind::Smooth, StyleKind::Original, StyleKind::Bilateral, StyleKind::Enhance};
  o.tileSizePx = 16;
  auto a = compose(img, I, o);
  o.tileSizePx = 4096;
  auto b = compose(img, I, o);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(maxAbsDiff(*a, *b), 0);
}

TEST(Compose, LazyEvaluationComputesOnlyStylesWithWeightInATile) {
  const cv::Mat img = sf::test::colourfulImage(256, 128);
  cv::Mat I = constant(img, 0.f);
  I.colRange(0, 128).setTo(1.f);
  ComposeOptions o = threeStyles();
  o.tileSizePx = 64;
  ComposeReport rep;
  auto c = compose(img, I, o, &rep);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(rep.tiles, 8);
  EXPECT_EQ(rep.tilesPerStyle[0], 4) << "original: left tiles only";
  EXPECT_EQ(rep.tilesPerStyle[1], 0) << "desaturate has zero weight everywhere";
  EXPECT_EQ(rep.tilesPerStyle[2], 4) << "lines: right tiles only";
  EXPECT_EQ(rep.kernelEvals[2], 4) << "full weight needs only the full kernel";
}

TEST(Compose, BadInputIsAClearError) {
  const cv::Mat img = sf::test::colourfulImage();
  const ComposeOptions o = threeStyles();
  auto empty = compose(cv::Mat(), cv::Mat(), o);
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message.find("empty"), std::string::npos) << empty.error().message;

  auto size = compose(img, cv::Mat(10, 10, CV_32F, cv::Scalar(0.5f)), o);
  ASSERT_FALSE(size.ok());
  EXPECT_NE(size.error().message.find("10x10"), std::string::npos) << size.error().message;

  ComposeOptions bad = o;
  bad.levels = {0.2f, 0.5f, 0.f};
  auto lv = compose(img, constant(img, 0.5f), bad);
  ASSERT_FALSE(lv.ok());
  EXPECT_NE(lv.error().message.find("decrease"), std::string::npos) << lv.error().message;

  ComposeOptions none;
  EXPECT_FALSE(compose(img, constant(img, 0.5f), none).ok());

  cv::Mat img16;
  img.convertTo(img16, CV_16UC3, 256);
  EXPECT_FALSE(compose(img16, constant(img, 0.5f), o).ok());
}

TEST(Compose, GreyAndAlphaInputsAreAccepted) {
  const cv::Mat img = sf::test::colourfulImage();
  cv::Mat grey, bgra;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  cv::cvtColor(img, bgra, cv::COLOR_BGR2BGRA);
  EXPECT_TRUE(compose(grey, constant(img, 0.3f), threeStyles()).ok());
  EXPECT_TRUE(compose(bgra, constant(img, 0.3f), threeStyles()).ok());
}

TEST(Compose, LinesFromGeometryFollowDepthEdgesNotTexture) {
  // A flat-shaded render whose colour has a texture stripe but whose depth has one step.
  cv::Mat img(64, 64, CV_8UC3, cv::Scalar(150, 150, 150));
  img.colRange(10, 14).setTo(cv::Scalar(30, 30, 30));  // texture only
  cv::Mat depth(64, 64, CV_32F, cv::Scalar(1.f));
  depth.colRange(40, 64).setTo(3.f);  // depth edge at x = 40
  StyleInput in;
  in.image = img;
  in.depth = depth;
  StyleSettings s;
  s.lines.source = "geometry";
  s.lines.tone = 0.f;  // plain paper: only the lines are dark
  auto out = renderStyle(StyleKind::Lines, in, constant(img, 1.f), s);
  ASSERT_TRUE(out.ok()) << out.error().message;
  cv::Mat grey;
  cv::cvtColor(*out, grey, cv::COLOR_BGR2GRAY);
  double texMin, depMin;
  cv::minMaxLoc(grey.colRange(6, 18), &texMin);
  cv::minMaxLoc(grey.colRange(36, 44), &depMin);
  EXPECT_GT(texMin, 200) << "no line on the texture stripe";
  EXPECT_LT(depMin, 100) << "a line on the depth edge";
}
