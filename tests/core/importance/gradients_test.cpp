// Chen et al., eqs. 4-7: gradients and strokes.
#include "sf/importance/gradients.h"

#include <gtest/gtest.h>

using namespace sf::importance;

namespace {
cv::Mat grad(GradientKind k, cv::Point2f b, cv::Point2f e, cv::Size size = {101, 61}) {
  auto r = makeGradient({k, b, e}, size);
  EXPECT_TRUE(r.ok());
  return *r;
}
}  // namespace

TEST(ImportanceGradients, RadialMatchesEq4AtEndPointsAndMidpoint) {
  const cv::Mat I = grad(GradientKind::Radial, {20, 30}, {60, 30});
  EXPECT_FLOAT_EQ(I.at<float>(30, 20), 1.f);   // x_B
  EXPECT_FLOAT_EQ(I.at<float>(30, 60), 0.f);   // x_E
  EXPECT_FLOAT_EQ(I.at<float>(30, 40), 0.5f);  // midpoint
  EXPECT_FLOAT_EQ(I.at<float>(10, 20), 0.5f);  // same distance in another direction
  EXPECT_FLOAT_EQ(I.at<float>(30, 100), 0.f);  // beyond x_E: clamped
}

TEST(ImportanceGradients, LinearMatchesEq5AtEndPointsAndMidpoint) {
  const cv::Mat I = grad(GradientKind::Linear, {20, 10}, {60, 10});
  EXPECT_FLOAT_EQ(I.at<float>(10, 20), 1.f);
  EXPECT_FLOAT_EQ(I.at<float>(10, 60), 0.f);
  EXPECT_FLOAT_EQ(I.at<float>(10, 40), 0.5f);
  EXPECT_FLOAT_EQ(I.at<float>(50, 40), 0.5f) << "constant across the gradient direction";
  EXPECT_FLOAT_EQ(I.at<float>(10, 0), 1.f) << "before x_B: clamped";
}

TEST(ImportanceGradients, SymmetricMatchesEq6AtEndPointsAndMidpoint) {
  const cv::Mat I = grad(GradientKind::Symmetric, {20, 10}, {60, 10});
  EXPECT_FLOAT_EQ(I.at<float>(10, 20), 1.f);
  EXPECT_FLOAT_EQ(I.at<float>(10, 60), 1.f);
  EXPECT_FLOAT_EQ(I.at<float>(10, 40), 0.f);
  EXPECT_FLOAT_EQ(I.at<float>(10, 30), 0.5f);
}

TEST(ImportanceGradients, ParsesPixelsAndFractions) {
  auto px = parseGradient("radial:10,20,30,40", {101, 61});
  ASSERT_TRUE(px.ok());
  EXPECT_FLOAT_EQ(px->begin.x, 10.f);
  EXPECT_FLOAT_EQ(px->end.y, 40.f);
  auto fr = parseGradient("linear:0.5,0.5,1,1", {101, 61});
  ASSERT_TRUE(fr.ok());
  EXPECT_FLOAT_EQ(fr->begin.x, 50.f);
  EXPECT_FLOAT_EQ(fr->end.y, 60.f);
  EXPECT_EQ(fr->kind, GradientKind::Linear);
  EXPECT_FALSE(parseGradient("spiral:0,0,1,1", {10, 10}).ok());
  EXPECT_FALSE(parseGradient("radial:1,2,3", {10, 10}).ok());
  EXPECT_FALSE(parseGradient("radial:5,5,5,5", {10, 10}).ok()) << "coincident points";
}

TEST(ImportanceGradients, TextParsedOnceIsPlacedOnEachSize) {
  auto t = parseGradientText("RADIAL:0.5,0.5,1,1");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_TRUE(t->fractions);
  auto small = placeGradient(*t, {11, 21});
  auto large = placeGradient(*t, {101, 61});
  ASSERT_TRUE(small.ok() && large.ok());
  EXPECT_FLOAT_EQ(small->begin.x, 5.f);
  EXPECT_FLOAT_EQ(small->end.y, 20.f);
  EXPECT_FLOAT_EQ(large->begin.x, 50.f);
  EXPECT_FLOAT_EQ(large->end.y, 60.f);
  auto px = parseGradientText("symmetrical:0,0,2,1");
  ASSERT_TRUE(px.ok());
  EXPECT_FALSE(px->fractions) << "2 is not a fraction: all four are pixels";
  EXPECT_EQ(px->kind, GradientKind::Symmetric);
  EXPECT_FLOAT_EQ(placeGradient(*px, {11, 21})->end.x, 2.f);
  // Everything that does not depend on the image is refused before there is one.
  EXPECT_EQ(parseGradientText("radial").error().message, "expected radial:X0,Y0,X1,Y1 (or linear:, symmetric:)");
  EXPECT_EQ(parseGradientText("radial:1,2").error().message, "expected four numbers X0,Y0,X1,Y1");
  EXPECT_EQ(parseGradientText("radial:5,5,5,5").error().message, "the two points coincide");
  EXPECT_EQ(parseGradientText("linear:0,0,2e7,1").error().message, "the coordinates must lie within +-1e7 pixels");
}

TEST(ImportanceStrokes, InsideAStrokeTakesItsStylesLevel) {
  const std::vector<float> E{1.f, 0.5f, 0.f};
  std::vector<Stroke> strokes{{0, {{{20, 20}, 6}, {{26, 20}, 6}}}, {2, {{{80, 40}, 8}}}, {1, {{{50, 50}, 5}}}};
  auto r = makeStrokeMap(strokes, E, {100, 60});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const cv::Mat& I = *r;
  EXPECT_FLOAT_EQ(I.at<float>(20, 20), 1.f);
  EXPECT_FLOAT_EQ(I.at<float>(20, 30), 1.f);  // inside the second circle of the stroke
  EXPECT_FLOAT_EQ(I.at<float>(40, 80), 0.f);
  EXPECT_FLOAT_EQ(I.at<float>(40, 86), 0.f);
  EXPECT_FLOAT_EQ(I.at<float>(50, 50), 0.5f);
}

TEST(ImportanceStrokes, BetweenStrokesTheMapIsSmoothAndBounded) {
  const std::vector<float> E{1.f, 0.f};
  std::vector<Stroke> strokes{{0, {{{10, 10}, 3}}}, {1, {{{90, 10}, 3}}}};
  auto r = makeStrokeMap(strokes, E, {101, 21});
  ASSERT_TRUE(r.ok());
  // Eq. 7 with two styles: I = D_1 / (D_0 + D_1) — equidistant gives 0.5, decreasing along x.
  EXPECT_NEAR(r->at<float>(10, 50), 0.5f, 1e-5f);
  for (int x = 14; x < 87; ++x) EXPECT_GT(r->at<float>(10, x), r->at<float>(10, x + 1)) << x;
}

TEST(ImportanceStrokes, FileErrorsNameTheFileAndStroke) {
  const std::vector<std::string> names{"original", "desaturate", "lines"};
  auto ok = parseStrokes(R"({"strokes": [{"style": "lines", "circles": [[0.5, 0.5, 0.1]]}]})", "s.json", names, {101, 51});
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ((*ok)[0].style, 2);
  EXPECT_FLOAT_EQ((*ok)[0].circles[0].centre.x, 50.f) << "fractions of the width";
  auto bad = parseStrokes(R"({"strokes": [{"style": "blur", "circles": [[1, 2, 3]]}]})", "s.json", names, {10, 10});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find(": stroke 0"), std::string::npos) << bad.error().message;
  EXPECT_FALSE(parseStrokes("{not json", "s.json", names, {10, 10}).ok());
  EXPECT_FALSE(parseStrokes(R"({"strokes": [{"style": 7, "circles": [[1, 2, 3]]}]})", "s.json", names, {10, 10}).ok());
}
