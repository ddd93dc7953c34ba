// Boolean Map Saliency and spectral residual, with the centre prior.
#include "sf/importance/saliency.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "test_support.h"

using namespace sf::importance;

namespace {
cv::Mat background(int w, int h) {
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(120, 128, 125));
  cv::Mat n(img.size(), CV_16SC3);
  cv::RNG rng(5);
  rng.fill(n, cv::RNG::UNIFORM, -6, 7);
  cv::Mat b16;
  img.convertTo(b16, CV_16SC3);
  b16 += n;
  b16.convertTo(img, CV_8UC3);
  return img;
}
double meanIn(const cv::Mat& S, cv::Point c, int r) {
  cv::Mat mask = cv::Mat::zeros(S.size(), CV_8U);
  cv::circle(mask, c, r, 255, cv::FILLED);
  return cv::mean(S, mask)[0];
}
double meanOut(const cv::Mat& S, cv::Point c, int r) {
  cv::Mat mask(S.size(), CV_8U, cv::Scalar(255));
  cv::circle(mask, c, 2 * r, 0, cv::FILLED);
  return cv::mean(S, mask)[0];
}
}  // namespace

class SaliencyModels : public ::testing::TestWithParam<SaliencyModel> {};

TEST_P(SaliencyModels, SalientObjectGetsMoreMassThanUniformBackground) {
  cv::Mat img = background(240, 160);
  const cv::Point c(170, 60);
  cv::circle(img, c, 14, cv::Scalar(30, 40, 220), cv::FILLED);  // a red disc, off centre
  SaliencyOptions o;
  o.model = GetParam();
  o.centrePrior = 0.f;
  o.gamma = 1.f;  // the model's own prediction, before shaping it into an importance map
  auto S = computeSaliency(img, o);
  ASSERT_TRUE(S.ok()) << S.error().message;
  ASSERT_EQ(S->size(), img.size());
  const double in = meanIn(*S, c, 14), out = meanOut(*S, c, 14);
  EXPECT_GT(in, 3.0 * out) << "object " << in << " vs background " << out;
  // As a density: the disc (1.6% of the image) holds a larger share of the mass than its area.
  cv::Mat mask = cv::Mat::zeros(img.size(), CV_32F);
  cv::circle(mask, c, 14, 1.0, cv::FILLED);
  const double share = cv::sum(S->mul(mask))[0] / cv::sum(*S)[0];
  EXPECT_GT(share, 3.0 * cv::mean(mask)[0]);
  if (HasFailure()) sf::test::dumpImages("saliency", *S);
}
INSTANTIATE_TEST_SUITE_P(Models, SaliencyModels,
                         ::testing::Values(SaliencyModel::BooleanMap, SaliencyModel::SpectralResidual),
                         [](const auto& p) {
                           return std::string(p.param == SaliencyModel::BooleanMap ? "BooleanMap" : "SpectralResidual");
                         });

TEST(Saliency, CentrePriorFavoursTheCentre) {
  cv::Mat img = background(240, 160);
  const cv::Point centre(120, 80), corner(40, 30);
  cv::circle(img, centre, 12, cv::Scalar(30, 200, 40), cv::FILLED);
  cv::circle(img, corner, 12, cv::Scalar(30, 200, 40), cv::FILLED);
  SaliencyOptions o;
  o.centrePrior = 0.f;
  auto flat = computeSaliency(img, o);
  o.centrePrior = 0.9f;
  auto prior = computeSaliency(img, o);
  ASSERT_TRUE(flat.ok() && prior.ok());
  const double r0 = meanIn(*flat, centre, 12) / meanIn(*flat, corner, 12);
  const double r1 = meanIn(*prior, centre, 12) / meanIn(*prior, corner, 12);
  EXPECT_GT(r1, 1.5 * r0) << "without prior " << r0 << ", with " << r1;
}

TEST(Saliency, MapIsInUnitRangeAndImageSized) {
  cv::Mat img = background(333, 111);
  cv::rectangle(img, cv::Rect(100, 30, 40, 40), cv::Scalar(255, 255, 255), cv::FILLED);
  auto S = computeSaliency(img);
  ASSERT_TRUE(S.ok());
  double lo, hi;
  cv::minMaxLoc(*S, &lo, &hi);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_EQ(S->size(), img.size());
  EXPECT_FALSE(computeSaliency(cv::Mat()).ok());
}

TEST(Saliency, PhotoMassConcentratesOnFewPixels) {
  SF_REQUIRE_SHARED_ASSET(path, "images/skimage_coffee.png");
  cv::Mat img = cv::imread(path.string());
  ASSERT_FALSE(img.empty());
  SaliencyOptions o;
  o.gamma = 1.f;
  auto S = computeSaliency(img, o);
  ASSERT_TRUE(S.ok());
  // The brightest quarter of the map holds well over a quarter of its mass.
  cv::Mat v = S->reshape(1, 1).clone();
  cv::sort(v, v, cv::SORT_DESCENDING);
  const int q = static_cast<int>(v.total() / 4);
  const double top = cv::sum(v.colRange(0, q))[0], all = cv::sum(v)[0];
  EXPECT_GT(top / all, 0.45);
}
