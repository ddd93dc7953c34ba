// Colour along the composition: enhance sharpens lightness only (no colour fringes), and with
// compose.monotonic the chroma never comes back as importance falls (issue 12, items 3 and 4).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "sf/compose/compose.h"
#include "test_support.h"

using namespace sf::compose;

namespace {
cv::Mat labOf(const cv::Mat& bgr) {
  cv::Mat f, lab;
  bgr.convertTo(f, CV_32FC3, 1.0 / 255);
  cv::cvtColor(f, lab, cv::COLOR_BGR2Lab);  // L* 0..100, a*, b*
  return lab;
}
float chromaOf(const cv::Vec3f& lab) { return std::hypot(lab[1], lab[2]); }
float hueDeg(const cv::Vec3f& lab) { return std::atan2(lab[2], lab[1]) * 180.f / static_cast<float>(CV_PI); }
float hueDiffDeg(float a, float b) {
  float d = std::fabs(a - b);
  return d > 180.f ? 360.f - d : d;
}

// Gold (left) against dark blue (right), the edge's midpoint column at x = kEdge between them.
constexpr int kW = 64, kH = 24, kEdge = 32;
cv::Mat goldBlueEdge() {
  const cv::Vec3b gold(40, 170, 225), blue(125, 50, 25);  // BGR
  cv::Mat img(kH, kW, CV_8UC3);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      img.at<cv::Vec3b>(y, x) = x < kEdge ? gold : x > kEdge ? blue : cv::Vec3b((gold + blue) / 2);
  return img;
}

// Mean CIE Lab chroma of each column.
std::vector<float> columnChroma(const cv::Mat& bgr) {
  const cv::Mat lab = labOf(bgr);
  std::vector<float> c(static_cast<std::size_t>(bgr.cols), 0.f);
  for (int y = 0; y < lab.rows; ++y)
    for (int x = 0; x < lab.cols; ++x) c[static_cast<std::size_t>(x)] += chromaOf(lab.at<cv::Vec3f>(y, x));
  for (float& v : c) v /= static_cast<float>(bgr.rows);
  return c;
}

// Saturated horizontal stripes (each column holds the same colours) and a ramp 0..1 in x.
cv::Mat stripes(int w, int h) {
  cv::Mat hsv(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    hsv.row(y).setTo(cv::Scalar((y / 16) * 23 % 180, 230, 150 + (y / 16) % 3 * 40));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr;
}
cv::Mat ramp(int w, int h) {
  cv::Mat I(h, w, CV_32F);
  for (int x = 0; x < w; ++x) I.col(x).setTo(static_cast<float>(x) / static_cast<float>(w - 1));
  return I;
}

// The largest rise of the column chroma above its least value at higher importance, walking
// from importance 1 (right) down to 0 (left).
float largestRise(const std::vector<float>& c) {
  float least = c.back(), rise = 0.f;
  for (std::size_t i = c.size(); i-- > 0;) {
    rise = std::max(rise, c[i] - least);
    least = std::min(least, c[i]);
  }
  return rise;
}

struct RampResult {
  float rise = 0.f;    // largestRise of the output
  float chroma = 0.f;  // mean chroma of the input (the scale of the tolerance)
};
RampResult composeRamp(const std::string& order, bool monotonic) {
  const cv::Mat img = stripes(384, 128);
  ComposeOptions o;
  auto styles = parseStyleList(order);
  EXPECT_TRUE(styles.ok());
  o.styles = *styles;
  o.settings.compose.monotonic = monotonic;
  auto c = compose(img, ramp(img.cols, img.rows), o);
  EXPECT_TRUE(c.ok()) << (c.ok() ? "" : c.error().message);
  RampResult r;
  if (!c.ok()) return r;
  const auto in = columnChroma(img);
  for (float v : in) r.chroma += v / static_cast<float>(in.size());
  r.rise = largestRise(columnChroma(*c));
  if (::testing::Test::HasFailure()) {
    std::string name = "ramp_" + order;
    std::replace(name.begin(), name.end(), ',', '_');
    sf::test::dumpImages(name, *c, img);
  }
  return r;
}
}  // namespace

TEST(ComposeEnhance, SharpensLightnessWithoutColourFringes) {
  const cv::Mat img = goldBlueEdge();
  StyleInput in;
  in.image = img;
  auto r = renderStyle(StyleKind::Enhance, in, cv::Mat(img.size(), CV_32F, cv::Scalar(1.f)));
  ASSERT_TRUE(r.ok()) << r.error().message;
  const cv::Mat li = labOf(img), lr = labOf(*r);
  float worstHue = 0.f;
  int measured = 0;
  const int y = kH / 2;
  for (int d = 2; d <= 5; ++d)
    for (int x : {kEdge - d, kEdge + d}) {
      const cv::Vec3f a = li.at<cv::Vec3f>(y, x), b = lr.at<cv::Vec3f>(y, x);
      if (chromaOf(b) < 8.f) continue;  // no hue to speak of (sharpened to near black)
      worstHue = std::max(worstHue, hueDiffDeg(hueDeg(a), hueDeg(b)));
      ++measured;
    }
  EXPECT_GE(measured, 6) << "too few saturated pixels left to measure the hue on";
  EXPECT_LT(worstHue, 3.f) << "enhance changed the hue beside the edge (colour fringe)";
  // The sharpening is still there: the lightness step across the edge grows.
  auto step = [&](const cv::Mat& lab) {
    float hi = 0.f, lo = 100.f;
    for (int x = kEdge - 6; x < kEdge; ++x) hi = std::max(hi, lab.at<cv::Vec3f>(y, x)[0]);
    for (int x = kEdge + 1; x <= kEdge + 6; ++x) lo = std::min(lo, lab.at<cv::Vec3f>(y, x)[0]);
    return hi - lo;
  };
  EXPECT_GT(step(lr), step(li) + 8.f) << "L* step before " << step(li) << ", after " << step(lr);
  if (HasFailure()) sf::test::dumpImages("enhance_gold_blue", *r, img);
}

TEST(ComposeEnhance, FlatColourIsUnchanged) {
  const cv::Mat img(32, 32, CV_8UC3, cv::Scalar(40, 170, 225));
  StyleInput in;
  in.image = img;
  auto r = renderStyle(StyleKind::Enhance, in, cv::Mat(img.size(), CV_32F, cv::Scalar(1.f)));
  ASSERT_TRUE(r.ok());
  cv::Mat d;
  cv::absdiff(*r, img, d);
  double mx = 0;
  cv::minMaxLoc(d.reshape(1), nullptr, &mx);
  EXPECT_EQ(mx, 0.0);
}

class ComposeMonotonic : public ::testing::TestWithParam<const char*> {};

TEST_P(ComposeMonotonic, ChromaDoesNotRiseAsImportanceFalls) {
  const RampResult r = composeRamp(GetParam(), true);
  EXPECT_GT(r.chroma, 30.f) << "the test image must be colourful";
  EXPECT_LE(r.rise, 0.02f * r.chroma) << GetParam() << ": chroma rose by " << r.rise << " of "
                                      << r.chroma << " as importance fell";
}
INSTANTIATE_TEST_SUITE_P(Orders, ComposeMonotonic,
                         ::testing::Values("original,desaturate,lines",
                                           "enhance,original,desaturate,bilateral,lines",
                                           "desaturate,original,bilateral",
                                           "enhance,smooth,desaturate,quantize"),
                         [](const auto& p) {
                           std::string s = p.param;
                           std::replace(s.begin(), s.end(), ',', '_');
                           return s;
                         });

TEST(ComposeMonotonic, OffKeepsEachStyleAsItIs) {
  const RampResult on = composeRamp("enhance,original,desaturate,bilateral,lines", true);
  const RampResult off = composeRamp("enhance,original,desaturate,bilateral,lines", false);
  EXPECT_GT(off.rise, 0.3f * off.chroma) << "the bilateral band after desaturate shows colour again";
  EXPECT_LT(on.rise, off.rise);
}

TEST(ComposeMonotonic, IsACompositionParameter) {
  StyleSettings s;
  EXPECT_TRUE(s.compose.monotonic) << "on by default";
  ASSERT_TRUE(setStyleParam(s, "compose.monotonic=false").ok());
  EXPECT_FALSE(s.compose.monotonic);
  const auto all = allStyleParams();
  EXPECT_TRUE(std::any_of(all.begin(), all.end(), [](const auto& i) { return i.key == "compose.monotonic"; }));
  EXPECT_EQ(styleSettingsToJson(s)["compose"]["monotonic"], false);
}
