// Chen et al., §V.B: the spatially varying styles.
#include "sf/compose/compose.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "compose_fixtures.h"
#include "test_support.h"

using namespace sf::compose;
using sf::test::maxAbsDiff;

namespace {
cv::Mat render(StyleKind k, const cv::Mat& img, const cv::Mat& w, const StyleSettings& s = {}) {
  StyleInput in;
  in.image = img;
  auto r = renderStyle(k, in, w, s);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? *r : cv::Mat();
}
cv::Mat ones(const cv::Mat& img, float v = 1.f) { return cv::Mat(img.size(), CV_32F, cv::Scalar(v)); }
}  // namespace

class ComposeZeroWeight : public ::testing::TestWithParam<StyleKind> {};

// A step edge inside a zero-weight region, 8 px from where the weight becomes 1: a kernel that
// did not vanish would reach across and change it.
TEST_P(ComposeZeroWeight, StepEdgeNextToZeroWeightRegionIsUntouched) {
  const cv::Mat img = sf::test::stepImage(96, 48, 40);
  cv::Mat w = ones(img);
  w(cv::Rect(0, 0, 48, 48)).setTo(0.f);
  const cv::Mat out = render(GetParam(), img, w);
  const cv::Rect zero(0, 0, 48, 48), full(48, 0, 48, 48);
  EXPECT_EQ(maxAbsDiff(out(zero), img(zero)), 0) << styleName(GetParam());
  EXPECT_GT(maxAbsDiff(out(full), img(full)), 2) << "the style must act where its weight is 1";
  if (HasFailure()) sf::test::dumpImages(styleName(GetParam()), out, img);
}
INSTANTIATE_TEST_SUITE_P(KernelStyles, ComposeZeroWeight,
                         ::testing::Values(StyleKind::Enhance, StyleKind::Smooth, StyleKind::Bilateral),
                         [](const auto& p) { return std::string(styleName(p.param)); });

TEST(ComposeStyles, KernelGrowsWithWeight) {
  const cv::Mat img = sf::test::stepImage(64, 32, 32, 0);
  StyleSettings s;
  // Blur spread across the edge, measured as the count of pixels changed in a row.
  auto spread = [&](float weight) {
    const cv::Mat out = render(StyleKind::Smooth, img, ones(img, weight), s);
    int changed = 0;
    for (int x = 0; x < 64; ++x) changed += maxAbsDiff(out(cv::Rect(x, 16, 1, 1)), img(cv::Rect(x, 16, 1, 1))) > 1;
    return changed;
  };
  EXPECT_LT(spread(0.34f), spread(0.67f));
  EXPECT_LT(spread(0.67f), spread(1.f));
  EXPECT_EQ(spread(0.f), 0);
}

TEST(ComposeStyles, DesaturationRemovesChromaAndKeepsLightness) {
  const cv::Mat img = sf::test::colourfulImage();
  const cv::Mat out = render(StyleKind::Desaturate, img, ones(img));
  cv::Mat fi, fo, li, lo;
  img.convertTo(fi, CV_32FC3, 1.0 / 255);
  out.convertTo(fo, CV_32FC3, 1.0 / 255);
  cv::cvtColor(fi, li, cv::COLOR_BGR2Lab);
  cv::cvtColor(fo, lo, cv::COLOR_BGR2Lab);
  float maxChroma = 0, maxDL = 0, inputChroma = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const auto a = li.at<cv::Vec3f>(y, x), b = lo.at<cv::Vec3f>(y, x);
      maxChroma = std::max(maxChroma, std::hypot(b[1], b[2]));
      inputChroma = std::max(inputChroma, std::hypot(a[1], a[2]));
      maxDL = std::max(maxDL, std::fabs(a[0] - b[0]));
    }
  EXPECT_GT(inputChroma, 30.f) << "the test image must be colourful";
  EXPECT_LT(maxChroma, 2.f) << "CIE Lab chroma left after full desaturation";
  EXPECT_LT(maxDL, 1.f) << "L* must be kept (in L* units, 0..100)";
}

TEST(ComposeStyles, LinesAppearOnEdgesNotOnFlatRegions) {
  cv::Mat img(64, 64, CV_8UC3, cv::Scalar(180, 180, 180));
  img(cv::Rect(20, 20, 24, 24)).setTo(cv::Scalar(60, 60, 60));
  StyleSettings s;
  s.lines.tone = 0.f;  // ink on plain paper: where the lines are (the tone: lines_test.cpp)
  const cv::Mat out = render(StyleKind::Lines, img, ones(img), s);
  cv::Mat grey;
  cv::cvtColor(out, grey, cv::COLOR_BGR2GRAY);
  int onEdge = 0, onFlat = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      // distance to the square's border
      const int dx = std::max({20 - x, x - 43, 0}), dy = std::max({20 - y, y - 43, 0});
      const bool inside = dx == 0 && dy == 0;
      const int dIn = inside ? std::min({x - 20, 43 - x, y - 20, 43 - y}) : 0;
      const int d = inside ? dIn : std::max(dx, dy);
      const bool ink = grey.at<uchar>(y, x) < 128;
      if (d <= 2) onEdge += ink;
      if (d >= 7) onFlat += ink;
    }
  EXPECT_GT(onEdge, 60) << "the square's outline (about 96 px around) should be drawn";
  EXPECT_EQ(onFlat, 0) << "no lines on flat regions";
  if (HasFailure()) sf::test::dumpImages("lines", out, img);
}

TEST(ComposeStyles, LinesThinOutAsTheirWeightFalls) {
  cv::Mat img(64, 64, CV_8UC3, cv::Scalar(200, 200, 200));
  img(cv::Rect(32, 0, 32, 64)).setTo(cv::Scalar(50, 50, 50));
  StyleSettings s;
  s.lines.tone = 0.f;  // ink on plain paper: only the lines are dark
  auto darkness = [&](float w) {
    cv::Mat grey;
    cv::cvtColor(render(StyleKind::Lines, img, ones(img, w), s), grey, cv::COLOR_BGR2GRAY);
    return 255.0 * grey.total() - cv::sum(grey)[0];  // total ink
  };
  const double full = darkness(1.f), half = darkness(0.5f), none = darkness(0.f);
  EXPECT_GT(full, half) << "§V.B: lines become thinner when the weight gets smaller";
  EXPECT_GT(half, none);
  EXPECT_EQ(none, 0.0) << "zero weight: zero kernel, no lines";
}

TEST(ComposeStyles, EachStyleIsTheIdentityAtItsWeakestSetting) {
  const cv::Mat img = sf::test::colourfulImage();
  StyleSettings s;
  s.desaturate.amount = 0.f;
  s.enhance.amount = 0.f;
  s.smooth.sigmaPx = 0.f;
  s.bilateral.diameterPx = 0;
  for (StyleKind k : {StyleKind::Original, StyleKind::Desaturate, StyleKind::Enhance,
                      StyleKind::Smooth, StyleKind::Bilateral})
    EXPECT_EQ(maxAbsDiff(render(k, img, ones(img), s), img), 0) << styleName(k);
  // Kernel styles are also the identity at zero weight.
  for (StyleKind k : {StyleKind::Enhance, StyleKind::Smooth, StyleKind::Bilateral})
    EXPECT_EQ(maxAbsDiff(render(k, img, ones(img, 0.f)), img), 0) << styleName(k);
}

TEST(ComposeStyles, QuantizationMakesFewLightnessBands) {
  const cv::Mat img = sf::test::colourfulImage(96, 64, 0);
  StyleSettings s;
  s.quantize.levels = 4;
  s.quantize.sharpness = 100.f;
  const cv::Mat out = render(StyleKind::Quantize, img, ones(img), s);
  cv::Mat lab;
  cv::cvtColor(out, lab, cv::COLOR_BGR2Lab);
  std::vector<int> hist(256, 0);
  for (int y = 0; y < lab.rows; ++y)
    for (int x = 0; x < lab.cols; ++x) hist[lab.at<cv::Vec3b>(y, x)[0]]++;
  int bands = 0;  // distinct L values holding at least 2% of the pixels
  for (int v : hist) bands += v > static_cast<int>(lab.total() / 50);
  EXPECT_LE(bands, 8);
  EXPECT_GE(bands, 2);
}

TEST(ComposeStyles, SetParamRoutesKeysAndRejectsUnknownOnes) {
  StyleSettings s;
  ASSERT_TRUE(setStyleParam(s, "lines.sigma_px=2").ok());
  EXPECT_FLOAT_EQ(s.lines.sigmaPx, 2.f);
  ASSERT_TRUE(setStyleParam(s, "lines.xdog", "true").ok());
  EXPECT_TRUE(s.lines.xdog);
  auto bad = setStyleParam(s, "lines.sigma_pz=2");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("lines.sigma_px"), std::string::npos) << bad.error().message;
  EXPECT_FALSE(setStyleParam(s, "smooth.sigma_px=100").ok()) << "out of range";
  EXPECT_FALSE(setStyleParam(s, "nothing").ok());
}

TEST(ComposeStyles, UnknownStyleIsAClearError) {
  auto r = parseStyleList("original,desaturat,lines");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("desaturate"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("--styles"), std::string::npos) << r.error().message;
  auto ok = parseStyleList("original,desaturate,lines");
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok->size(), 3u);
}

// The one-pass bilateral (bilateral.cpp) is cv::bilateralFilter's filter: at full weight the
// full diameter, and between levels the blend of the two bracketing diameters (§V.B), up to
// rounding (OpenCV rounds each level to 8 bits before the blend).
TEST(ComposeStyles, OnePassBilateralMatchesOpenCvAtEachLevelAndBetween) {
  const cv::Mat img = sf::test::colourfulImage(97, 61, 12);
  StyleSettings s;  // diameter 9, sigma_color 35, kernel steps 3: levels d = 0, 3, 6, 9
  auto cvBilateral = [&](int d) {
    cv::Mat out;
    cv::bilateralFilter(img, out, d, s.bilateral.sigmaColor, d / 2.0, cv::BORDER_REFLECT_101);
    return out;
  };
  EXPECT_LE(maxAbsDiff(render(StyleKind::Bilateral, img, ones(img, 1.f), s), cvBilateral(9)), 1);
  EXPECT_LE(maxAbsDiff(render(StyleKind::Bilateral, img, ones(img, 2.f / 3.f + 1e-6f), s), cvBilateral(6)), 1);
  cv::Mat half;  // w = 0.5: halfway between d = 3 and d = 6
  cv::addWeighted(cvBilateral(3), 0.5, cvBilateral(6), 0.5, 0.0, half);
  EXPECT_LE(maxAbsDiff(render(StyleKind::Bilateral, img, ones(img, 0.5f), s), half), 1);
  cv::Mat sixth;  // w = 1/6: halfway between the identity and d = 3
  cv::addWeighted(img, 0.5, cvBilateral(3), 0.5, 0.0, sixth);
  EXPECT_LE(maxAbsDiff(render(StyleKind::Bilateral, img, ones(img, 1.f / 6.f), s), sixth), 1);
}

// Each pixel filters at its own weight: a weight ramp gives, pixel by pixel, what a uniform map
// of that pixel's weight gives.
TEST(ComposeStyles, OnePassBilateralIsPerPixel) {
  const cv::Mat img = sf::test::colourfulImage(64, 40, 12);
  cv::Mat w(img.size(), CV_32F);
  for (int y = 0; y < w.rows; ++y)
    for (int x = 0; x < w.cols; ++x) w.at<float>(y, x) = static_cast<float>(x % 8) / 7.f;
  const cv::Mat ramp = render(StyleKind::Bilateral, img, w);
  for (int k = 0; k < 8; ++k) {
    const cv::Mat u = render(StyleKind::Bilateral, img, ones(img, static_cast<float>(k) / 7.f));
    for (int x = k; x < img.cols; x += 8)
      EXPECT_EQ(maxAbsDiff(ramp.col(x), u.col(x)), 0) << "column " << x;
  }
}

TEST(StyleNames, OfAListInItsOrder) {
  EXPECT_EQ(styleNames({StyleKind::Lines, StyleKind::Original, StyleKind::Lines}),
            (std::vector<std::string>{"lines", "original", "lines"}));
  EXPECT_TRUE(styleNames(std::vector<StyleKind>{}).empty());
}

TEST(ComposeLevels, GivenOrEvenlySpaced) {
  ComposeOptions o;
  o.styles = {StyleKind::Original, StyleKind::Desaturate, StyleKind::Lines};
  EXPECT_EQ(levelsOf(o), (std::vector<float>{1.f, 0.5f, 0.f}));
  o.levels = {0.9f, 0.6f, 0.1f};
  EXPECT_EQ(levelsOf(o), o.levels);
}

TEST(PreferGeometryLines, ARendersLayersFeedTheLines) {
  StyleInput photo;
  photo.image = cv::Mat(4, 4, CV_8UC3, cv::Scalar(0));
  StyleSettings s;
  ASSERT_EQ(s.lines.source, "image");
  preferGeometryLines(s, photo);
  EXPECT_EQ(s.lines.source, "image") << "a photo has no layers";
  StyleInput withDepth = photo;
  withDepth.depth = cv::Mat(4, 4, CV_32F, cv::Scalar(1));
  preferGeometryLines(s, withDepth);
  EXPECT_EQ(s.lines.source, "both");
  StyleInput withNormals = photo;
  withNormals.normals = cv::Mat(4, 4, CV_8UC3, cv::Scalar(128));
  s.lines.source = "geometry";
  preferGeometryLines(s, withNormals);
  EXPECT_EQ(s.lines.source, "geometry") << "a source set explicitly to geometry stays";
}
