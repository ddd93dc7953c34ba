// Chen et al., eqs. 2-3: refinement of an importance map against the image.
#include "sf/importance/refine.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include "test_support.h"

using namespace sf::importance;

namespace {
// Left half dark red, right half light blue: one strong colour edge at x = 40.
cv::Mat twoRegions() {
  cv::Mat img(48, 80, CV_8UC3, cv::Scalar(40, 40, 160));
  img.colRange(40, 80).setTo(cv::Scalar(220, 180, 120));
  return img;
}
// A noisy map that is high on the left, low on the right.
cv::Mat noisyStepMap() {
  cv::Mat I(48, 80, CV_32F, cv::Scalar(0.1f));
  I.colRange(0, 40).setTo(0.9f);
  cv::Mat n(I.size(), CV_32F);
  cv::RNG rng(3);
  rng.fill(n, cv::RNG::UNIFORM, -0.08, 0.08);
  return I + n;
}
}  // namespace

TEST(ImportanceRefine, CrossBilateralDoesNotBleedAcrossAStrongEdge) {
  const cv::Mat img = twoRegions();
  // The map steps where the colours do: a plain Gaussian of sigma 8 px would carry about half
  // of the importance 8 px across; eq. 2 must not carry it across the colour edge at x = 40.
  cv::Mat I(48, 80, CV_32F, cv::Scalar(0.f));
  I.colRange(0, 40).setTo(1.f);
  RefineOptions o;
  o.sigmaSpatialPx = 8.f;
  auto r = refineCrossBilateral(I, img, o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  double maxRight, minLeft;
  cv::minMaxLoc(r->colRange(40, 80), nullptr, &maxRight);
  cv::minMaxLoc(r->colRange(0, 40), &minLeft);
  EXPECT_LT(maxRight, 0.02) << "importance bled across the edge";
  EXPECT_GT(minLeft, 0.98);
}

TEST(ImportanceRefine, CrossBilateralRemovesSmallSpots) {
  const cv::Mat img = twoRegions();
  const cv::Mat I = noisyStepMap();
  auto r = refineCrossBilateral(I, img);
  ASSERT_TRUE(r.ok());
  cv::Scalar m0, s0, m1, s1;
  cv::meanStdDev(I.colRange(45, 75), m0, s0);
  cv::meanStdDev(r->colRange(45, 75), m1, s1);
  EXPECT_LT(s1[0], 0.5 * s0[0]) << "noise within a region is smoothed";
}

TEST(ImportanceRefine, SegmentAveragingIsConstantWithinEachSegment) {
  const cv::Mat img = twoRegions();
  const cv::Mat I = noisyStepMap();
  auto r = refineSegments(I, img);
  ASSERT_TRUE(r.ok()) << r.error().message;
  double lo, hi;
  cv::minMaxLoc(r->colRange(0, 40), &lo, &hi);
  EXPECT_LT(hi - lo, 1e-5) << "eq. 3: one value per segment";
  EXPECT_NEAR(lo, cv::mean(I.colRange(0, 40))[0], 1e-4) << "the segment's mean";
  cv::minMaxLoc(r->colRange(40, 80), &lo, &hi);
  EXPECT_LT(hi - lo, 1e-5);
  EXPECT_NEAR(lo, cv::mean(I.colRange(40, 80))[0], 1e-4);
}

TEST(ImportanceRefine, MismatchedSizesAreAnError) {
  EXPECT_FALSE(refineCrossBilateral(cv::Mat(10, 10, CV_32F), twoRegions()).ok());
  EXPECT_FALSE(refineSegments(cv::Mat(10, 10, CV_32F), twoRegions()).ok());
  EXPECT_FALSE(parseRefine("blurry").ok());
}

namespace {
// The two regions with a soft edge (a Gaussian of sigma 2 px, as a photo's edge is), and a map
// that steps there as a smoothed saliency map does (sigma 6 px). Mean shift cuts the ramp of
// in-between colours into bands a pixel or two across.
struct SoftEdge {
  cv::Mat image, map;
  int edge;
};
SoftEdge softEdge(int width) {
  const int h = 48, edge = width / 2;
  cv::Mat img(h, width, CV_8UC3, cv::Scalar(40, 40, 160));
  img.colRange(edge, width).setTo(cv::Scalar(220, 180, 120));
  cv::GaussianBlur(img, img, cv::Size(), 2.0);
  cv::Mat I(h, width, CV_32F, cv::Scalar(0.1f));
  I.colRange(0, edge).setTo(0.9f);
  cv::GaussianBlur(I, I, cv::Size(), 6.0);
  return {img, I, edge};
}
// The widest run, over the rows, of pixels whose value is more than `tol` away from both the
// value far inside the left region and far inside the right one.
int widestIntermediateBand(const cv::Mat& r, float tol) {
  int widest = 0;
  for (int y = 0; y < r.rows; ++y) {
    const float left = r.at<float>(y, 2), right = r.at<float>(y, r.cols - 3);
    int run = 0;
    for (int x = 0; x < r.cols; ++x) {
      const float v = r.at<float>(y, x);
      const bool between = std::abs(v - left) > tol && std::abs(v - right) > tol;
      run = between ? run + 1 : 0;
      widest = std::max(widest, run);
    }
  }
  return widest;
}
}  // namespace

TEST(ImportanceRefine, SegmentsLeaveNoGreyOutlineAlongASoftEdge) {
  for (const int width : {80, 1280}) {  // at the working size, and upsampled from 640 px
    const SoftEdge s = softEdge(width);
    auto r = refineSegments(s.map, s.image);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const float left = r->at<float>(24, 2), right = r->at<float>(24, width - 3);
    EXPECT_GT(left - right, 0.5f) << "the step is kept";
    EXPECT_LE(widestIntermediateBand(*r, 0.05f * (left - right)), 2)
        << width << " px wide: a band of in-between importance along the edge";
    if (HasFailure()) sf::test::dumpImages("refine_soft_edge", *r);
  }
}
