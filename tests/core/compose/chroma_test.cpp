// Colour along the composition: enhance sharpens lightness only (no colour fringes) (issue 12,
// item 4).
#include <algorithm>
#include <cmath>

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
