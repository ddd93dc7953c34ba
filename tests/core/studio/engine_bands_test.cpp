// The emphasis bands of Cole et al. 2006, Figure 2 (sf/studio/bands.h): E at e0 is the focus band,
// at e1 the far band, between them the transition, for either order of e0 and e1; the tint is
// the 60/40 blend of the frame with its band's colour, and without E the frame itself.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "sf/studio/bands.h"

namespace sf::studio {
namespace {

TEST(EmphasisBands, EachValueFallsInItsBandForEitherOrderOfTheEnds) {
  EXPECT_EQ(bandOf(1.f, 1.f, 0.2f), EmphasisBand::Focus);
  EXPECT_EQ(bandOf(0.2f, 1.f, 0.2f), EmphasisBand::Far);
  EXPECT_EQ(bandOf(0.6f, 1.f, 0.2f), EmphasisBand::Transition);
  EXPECT_EQ(bandOf(1.f - 1e-4f, 1.f, 0.2f), EmphasisBand::Focus) << "within 1e-3 of the span counts as the end";
  EXPECT_EQ(bandOf(0.99f, 1.f, 0.2f), EmphasisBand::Transition);
  // e0 below e1 (a focus drawn weaker than its surroundings).
  EXPECT_EQ(bandOf(0.1f, 0.1f, 0.9f), EmphasisBand::Focus);
  EXPECT_EQ(bandOf(0.9f, 0.1f, 0.9f), EmphasisBand::Far);
  EXPECT_EQ(bandOf(0.5f, 0.1f, 0.9f), EmphasisBand::Transition);
  // Past the ends count as the ends; equal ends are all focus.
  EXPECT_EQ(bandOf(1.2f, 1.f, 0.2f), EmphasisBand::Focus);
  EXPECT_EQ(bandOf(0.f, 1.f, 0.2f), EmphasisBand::Far);
  EXPECT_EQ(bandOf(0.5f, 0.5f, 0.5f), EmphasisBand::Focus);
}

TEST(EmphasisBands, TheTintBlendsEachPixelWithItsBandsColour) {
  cv::Mat bgr(1, 3, CV_8UC3, cv::Scalar(100, 150, 200));
  cv::Mat E(1, 3, CV_32FC1);
  E.at<float>(0, 0) = 1.f;   // focus
  E.at<float>(0, 1) = 0.5f;  // transition
  E.at<float>(0, 2) = 0.2f;  // far
  const cv::Mat t = tintByEmphasisBands(bgr, E, 1.f, 0.2f);
  ASSERT_EQ(t.type(), CV_8UC4);
  const EmphasisBand bands[] = {EmphasisBand::Focus, EmphasisBand::Transition, EmphasisBand::Far};
  for (int x = 0; x < 3; ++x) {
    const cv::Vec3b c = bandColour(bands[x]);
    const cv::Vec3b src = bgr.at<cv::Vec3b>(0, x);
    const cv::Vec4b got = t.at<cv::Vec4b>(0, x);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], 0.6 * src[k] + 0.4 * c[k], 0.51) << "pixel " << x << " channel " << k;
    EXPECT_EQ(got[3], 255);
  }
  EXPECT_NE(bandColour(EmphasisBand::Focus), bandColour(EmphasisBand::Far));
  EXPECT_NE(bandColour(EmphasisBand::Focus), bandColour(EmphasisBand::Transition));
}

TEST(EmphasisBands, WithoutAnEmphasisOfItsSizeTheFrameComesBackAsItIs) {
  cv::Mat bgr(4, 5, CV_8UC3, cv::Scalar(10, 20, 30));
  cv::Mat want;
  cv::cvtColor(bgr, want, cv::COLOR_BGR2BGRA);
  for (const cv::Mat& E : {cv::Mat(), cv::Mat(2, 2, CV_32FC1, cv::Scalar(1.f))}) {
    const cv::Mat t = tintByEmphasisBands(bgr, E, 1.f, 0.2f);
    ASSERT_EQ(t.size(), bgr.size());
    EXPECT_EQ(cv::norm(t, want, cv::NORM_INF), 0);
  }
  EXPECT_TRUE(tintByEmphasisBands(cv::Mat(), cv::Mat(), 1.f, 0.2f).empty());
}

}  // namespace
}  // namespace sf::studio
