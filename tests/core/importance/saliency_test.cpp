// Boolean Map Saliency and spectral residual, with the centre prior and the stretch to the subject.
#include "sf/importance/saliency.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <vector>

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
  // Before the stretch to the subject, which gives two clear subjects importance 1 wherever
  // they are (the prior then only ranks what is less clear).
  o.equalize = false;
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

namespace {
// Clutter: overlapping blocks of muted colours (greys with a slight tint), 6-24 px, with noise.
cv::Mat clutter(int w, int h, int seed) {
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::RNG rng(static_cast<uint64_t>(seed));
  for (int i = 0; i < w * h / 60; ++i) {
    const int bw = rng.uniform(6, 25), bh = rng.uniform(6, 25);
    const int x = rng.uniform(-bw / 2, w), y = rng.uniform(-bh / 2, h);
    const int l = rng.uniform(90, 171);
    cv::rectangle(img, cv::Rect(x, y, bw, bh),
                  cv::Scalar(l + rng.uniform(-12, 13), l + rng.uniform(-12, 13), l + rng.uniform(-12, 13)),
                  cv::FILLED);
  }
  cv::Mat n(img.size(), CV_16SC3), i16;
  rng.fill(n, cv::RNG::UNIFORM, -8, 9);
  img.convertTo(i16, CV_16SC3);
  i16 += n;
  i16.convertTo(img, CV_8UC3);
  return img;
}
// Paints `mask` with a textured colour: the base colour, stripes of +-20 levels every 12 px and
// noise of +-20 levels per channel.
void paintTextured(cv::Mat& img, const cv::Mat& mask, cv::Scalar base, int seed) {
  cv::RNG rng(static_cast<uint64_t>(seed));
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      if (!mask.at<uchar>(y, x)) continue;
      const double stripe = 20.0 * std::sin(2.0 * CV_PI * (x + 0.5 * y) / 12.0);
      cv::Vec3b& p = img.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) p[c] = cv::saturate_cast<uchar>(base[c] + stripe + rng.uniform(-20, 21));
    }
}
struct Scene {
  cv::Mat image, object, background;  // masks: the object, and the pixels well away from it
};
Scene discOnClutter(cv::Point centre, int radius, cv::Scalar colour, int margin) {
  Scene s;
  s.image = clutter(320, 240, 11);
  s.object = cv::Mat::zeros(s.image.size(), CV_8U);
  cv::circle(s.object, centre, radius, 255, cv::FILLED);
  paintTextured(s.image, s.object, colour, 12);
  s.background = cv::Mat(s.image.size(), CV_8U, cv::Scalar(255));
  cv::circle(s.background, centre, radius + margin, 0, cv::FILLED);
  return s;
}
double medianIn(const cv::Mat& S, const cv::Mat& mask) {
  std::vector<float> v;
  for (int y = 0; y < S.rows; ++y)
    for (int x = 0; x < S.cols; ++x)
      if (mask.at<uchar>(y, x)) v.push_back(S.at<float>(y, x));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}
// The importance map as compose makes it (default options: centre prior, stretch, gamma) must
// give the object several times the background's importance and importance 1 over most of it.
void expectObjectStandsOut(const Scene& s, const char* name) {
  auto S = computeSaliency(s.image);
  ASSERT_TRUE(S.ok()) << S.error().message;
  const double in = cv::mean(*S, s.object)[0], out = cv::mean(*S, s.background)[0];
  EXPECT_GE(in, 3.0 * out) << name << ": object " << in << " vs background " << out;
  EXPECT_GE(medianIn(*S, s.object), 0.9) << name << ": the object's median importance";
  if (::testing::Test::HasFailure()) {
    sf::test::dumpImages(std::string("saliency_") + name, *S);
    sf::test::dumpImages(std::string("saliency_") + name + "_input", s.image);
  }
}
}  // namespace

TEST(Saliency, FindsALargeObjectThatTouchesTheBorder) {
  // An orange disc cut by the bottom edge of the frame, about half of the frame's area: BMS's
  // flood fill from the border would discard it in every Boolean map.
  const Scene s = discOnClutter({160, 165}, 120, cv::Scalar(30, 110, 235), 24);
  ASSERT_GT(cv::countNonZero(s.object), 0.45 * s.image.total());
  expectObjectStandsOut(s, "large_border");
}

TEST(Saliency, FindsASmallObjectOffCentre) {
  // A teal disc of radius 6 % of the width at (25 %, 70 %) of the frame.
  const Scene s = discOnClutter({80, 168}, 19, cv::Scalar(190, 150, 20), 19);
  expectObjectStandsOut(s, "small_off_centre");
}

TEST(Saliency, SoftSurroundednessKeepsWhatTheHardRuleDrops) {
  // The same large disc under BMS's hard rule (borderSigma 0) keeps almost no importance.
  const Scene s = discOnClutter({160, 165}, 120, cv::Scalar(30, 110, 235), 24);
  SaliencyOptions hard, soft;
  hard.borderSigma = 0.f;
  auto H = computeSaliency(s.image, hard);
  auto S = computeSaliency(s.image, soft);
  ASSERT_TRUE(H.ok() && S.ok());
  EXPECT_GT(cv::mean(*S, s.object)[0], 1.5 * cv::mean(*H, s.object)[0]);
}
