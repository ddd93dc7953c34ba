// Pictures of where viewers looked (Cole et al. 2006, Fig. 7): a fixation is drawn where it is,
// in its path's colour and sized by its time; the rest is the stimulus washed; a predicted
// density shows where it is high and leaves the picture alone where it is low.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "sf/eval/proxy_viewer.h"
#include "sf/eval/scan_paths.h"

namespace sf::eval {
namespace {

cv::Mat grey() { return cv::Mat(200, 400, CV_8UC3, cv::Scalar(90, 120, 150)); }

TEST(ScanPaths, AFixationIsADiscInItsPathsColourWhereItIsAndTheRestIsWashed) {
  const cv::Mat in = grey();
  FixationPath a{"v1", "x.png", {{0, 50, 50, 1.0}, {1, 150, 50, 0.1}}};
  FixationPath b{"v2", "x.png", {{0, 100, 80, 0.5}, {0.5, 800, 80, 0.5}}};  // the second off the picture
  const std::vector<FixationPath> paths{a, b};
  const cv::Mat out = drawScanPaths(in, paths);
  ASSERT_EQ(out.size(), in.size());
  ASSERT_EQ(out.type(), in.type());
  const cv::Vec3b first = out.at<cv::Vec3b>(50, 50), second = out.at<cv::Vec3b>(80, 100);
  EXPECT_NE(first, second) << "two viewers, two colours";
  // Far from every mark: two thirds of the stimulus and a third of white.
  const cv::Vec3b far = out.at<cv::Vec3b>(195, 5);
  EXPECT_NEAR(far[0], (2 * 90 + 255) / 3.0, 1);
  EXPECT_NEAR(far[2], (2 * 150 + 255) / 3.0, 1);
  // The 1-s fixation's disc is larger than the 0.1-s one's (radius 2 % of the picture's larger
  // side for a second, with the square root of the time: 8 px and 3 px here): 4 px below the
  // first centre is inside its disc, 6 px below the second is the washed picture. (Below, not
  // beside: the saccade between them runs along row 50.)
  EXPECT_EQ(out.at<cv::Vec3b>(54, 50), first);
  EXPECT_EQ(out.at<cv::Vec3b>(50, 150), first);
  EXPECT_EQ(out.at<cv::Vec3b>(56, 150), far);
  // The saccade to a point off the picture is not drawn: the row beyond b's fixation is washed.
  EXPECT_EQ(out.at<cv::Vec3b>(80, 390), far);
}

TEST(ScanPaths, ADensityShowsWhereItIsHighAndNothingWhereItIsLow) {
  const cv::Mat in = grey();
  cv::Mat d(in.size(), CV_32F, cv::Scalar(0.01f));
  d(cv::Rect(20, 20, 10, 10)).setTo(1.f);
  const cv::Mat out = drawDensity(in, d);
  EXPECT_EQ(out.at<cv::Vec3b>(190, 390), in.at<cv::Vec3b>(190, 390)) << "below a tenth of the peak: untouched";
  EXPECT_NE(out.at<cv::Vec3b>(25, 25), in.at<cv::Vec3b>(25, 25));
  EXPECT_EQ(cv::norm(drawDensity(in, cv::Mat(in.size(), CV_32F, cv::Scalar(0.f))), in, cv::NORM_INF), 0.0)
      << "no density, no marks";
}

TEST(ProxyPair, APictureAgainstItselfIsEvenAndASmoothedSurroundDrawsTheEyeIn) {
  // A busy picture (a checker of two colours), and the same with everything outside a centre disc
  // blurred away; E is 1 on the disc. Judged by either model, the picture against itself is even
  // and each E_s is the one proxyEmphasis gives. Under BMS the smoothed surround moves the
  // predicted viewer onto the disc. (The spectral residual is not asked: on a periodic pattern it
  // finds the blur's edge, not the disc; tests/cli/study_evaluate.sh asks it on a test picture.)
  cv::Mat busy(120, 160, CV_8UC3);
  for (int y = 0; y < busy.rows; ++y)
    for (int x = 0; x < busy.cols; ++x)
      busy.at<cv::Vec3b>(y, x) = ((x / 4 + y / 6) % 2) ? cv::Vec3b(200, 180, 40) : cv::Vec3b(30, 60, 170);
  cv::Mat e(busy.size(), CV_32F, cv::Scalar(0));
  cv::circle(e, {80, 60}, 30, cv::Scalar(1), cv::FILLED);
  cv::Mat blurred, smoothed = busy.clone();
  cv::GaussianBlur(busy, blurred, {0, 0}, 8);
  blurred.copyTo(smoothed, e == 0);
  for (auto model : {importance::SaliencyModel::BooleanMap, importance::SaliencyModel::SpectralResidual}) {
    auto same = proxyPair(busy, busy, e, model);
    ASSERT_TRUE(same.ok()) << same.error().message;
    EXPECT_DOUBLE_EQ(same->imageEs, same->controlEs);
    auto p = proxyPair(smoothed, busy, e, model);
    ASSERT_TRUE(p.ok()) << p.error().message;
    EXPECT_EQ(p->imageEs, *proxyEmphasis(smoothed, e, model));
    EXPECT_EQ(p->controlEs, *proxyEmphasis(busy, e, model));
    if (model == importance::SaliencyModel::BooleanMap) {
      EXPECT_GT(p->imageEs, 1.1 * p->controlEs);
    }
    EXPECT_NEAR(cv::sum(p->imageDensity)[0], 1.0, 1e-4) << "a density sums to 1";
  }
  auto bad = proxyPair(busy, busy(cv::Rect(0, 0, 80, 60)), e, importance::SaliencyModel::BooleanMap);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("the control is 80x60, the image 160x120"), std::string::npos) << bad.error().message;
}

}  // namespace
}  // namespace sf::eval
