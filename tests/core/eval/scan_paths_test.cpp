// Pictures of where viewers looked (Cole et al. 2006, Fig. 7): a fixation is drawn where it is,
// in its path's colour and sized by its time; the rest is the stimulus washed; a predicted
// density shows where it is high and leaves the picture alone where it is low.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace sf::eval
