// Chen et al.: the composition at 1920x1080, each figure beside its reference measured in the
// same run (the naive global-filter blend, cv::stylization, cv::bilateralFilter d = 19).
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include "bench_support.h"
#include "sf/compose/compose.h"
#include "sf/importance/gradients.h"
#include "sf/importance/saliency.h"

namespace {

using namespace sf::compose;

// mate_Garden.jpg resized to 1920x1080, or a synthetic picture when ../shared is absent.
cv::Mat photo1080(std::string& source) {
  const cv::Size size(1920, 1080);
  auto p = sf::bench::sharedAsset("images/mate_Garden.jpg");
  cv::Mat img;
  if (!p.empty()) img = cv::imread(p.string());
  if (!img.empty()) {
    source = "mate_Garden.jpg";
    cv::resize(img, img, size, 0, 0, cv::INTER_AREA);
    return img;
  }
  source = "synthetic";
  img.create(size, CV_8UC3);
  cv::RNG rng(1);
  rng.fill(img, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(img, img, cv::Size(), 6);
  cv::normalize(img, img, 0, 255, cv::NORM_MINMAX);
  return img;
}

cv::Mat radialImportance(const cv::Size& size) {
  auto g = sf::importance::makeGradient(
      {sf::importance::GradientKind::Radial, {size.width * 0.5f, size.height * 0.5f},
       {size.width * 0.5f + size.height * 0.75f, size.height * 0.5f}}, size);
  return *g;
}

// The naive blend of the paper's three styles with global OpenCV calls: each style over the
// whole image with a fixed kernel, then the eq. 8 weights.
cv::Mat naiveThree(const cv::Mat& img, const cv::Mat& I, const std::vector<float>& E) {
  cv::Mat lab, des;
  cv::cvtColor(img, lab, cv::COLOR_BGR2Lab);
  std::vector<cv::Mat> ch;
  cv::split(lab, ch);
  ch[1].setTo(128);
  ch[2].setTo(128);
  cv::merge(ch, lab);
  cv::cvtColor(lab, des, cv::COLOR_Lab2BGR);
  cv::Mat grey, g1, g2, lines;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  grey.convertTo(grey, CV_32F, 1.0 / 255);
  cv::GaussianBlur(grey, g1, cv::Size(), 1.2);
  cv::GaussianBlur(grey, g2, cv::Size(), 1.92);
  cv::Mat D = g1 - 0.98 * g2;
  cv::Mat ink = D < -0.008;
  lines = cv::Mat(img.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  lines.setTo(cv::Scalar(20, 20, 20), ink);
  // Hat weights with matrix expressions (evenly spaced levels 1, 0.5, 0).
  const double gap = E[0] - E[1];
  auto hat = [&](double e) {
    cv::Mat w = 1.0 - cv::abs(I - e) / gap;
    return cv::Mat(cv::max(w, 0.0));
  };
  cv::Mat w0 = hat(E[0]), w1 = hat(E[1]), w2 = hat(E[2]);
  cv::Mat a, b, c, out;
  cv::Mat w0c, w1c, w2c;
  cv::merge(std::vector<cv::Mat>{w0, w0, w0}, w0c);
  cv::merge(std::vector<cv::Mat>{w1, w1, w1}, w1c);
  cv::merge(std::vector<cv::Mat>{w2, w2, w2}, w2c);
  img.convertTo(a, CV_32FC3);
  des.convertTo(b, CV_32FC3);
  lines.convertTo(c, CV_32FC3);
  cv::Mat acc = a.mul(w0c) + b.mul(w1c) + c.mul(w2c);
  acc.convertTo(out, CV_8UC3);
  return out;
}

}  // namespace

SF_BENCH("compose") {
  std::string source;
  const cv::Mat img = photo1080(source);
  const cv::Mat I = radialImportance(img.size());
  const std::string on = " (" + source + ", radial importance)";

  ComposeOptions three;
  three.styles = {StyleKind::Original, StyleKind::Desaturate, StyleKind::Lines};
  const double tThree = sf::bench::medianMs([&] { (void)compose(img, I, three); }, 9, 2);
  const double tNaive = sf::bench::medianMs([&] { (void)naiveThree(img, I, evenLevels(3)); }, 9, 2);
  r.report("compose.3styles_1080p", tThree, "ms", "target <= 25; varying kernels" + on);
  r.report("opencv.naive3_1080p", tNaive, "ms", "reference: same 3 styles, global calls, same run");

  ComposeOptions five;
  five.styles = {StyleKind::Enhance, StyleKind::Original, StyleKind::Desaturate,
                 StyleKind::Bilateral, StyleKind::Lines};
  const double tFive = sf::bench::medianMs([&] { (void)compose(img, I, five); }, 7, 1);
  r.report("compose.5styles_1080p", tFive, "ms", "target <= 80; enhance,original,desaturate,bilateral,lines");

  const double tSal = sf::bench::medianMs([&] { (void)sf::importance::computeSaliency(img); }, 9, 2);
  r.report("saliency_1080p", tSal, "ms", "target <= 40; Boolean Map Saliency + centre prior");
  sf::importance::SaliencyOptions sr;
  sr.model = sf::importance::SaliencyModel::SpectralResidual;
  const double tSr = sf::bench::medianMs([&] { (void)sf::importance::computeSaliency(img, sr); }, 9, 2);
  r.report("saliency.spectral_1080p", tSr, "ms", "preview model (OpenCV spectral residual)");

  const double tBil = sf::bench::medianMs([&] {
    cv::Mat out;
    cv::bilateralFilter(img, out, 19, 35, 9.5);
  }, 3, 1);
  r.report("opencv.bilateral_d19_1080p", tBil, "ms", "reference: global cv::bilateralFilter d = 19");
  const double tSty = sf::bench::medianMs([&] {
    cv::Mat out;
    cv::stylization(img, out);
  }, 1, 0);
  r.report("opencv.stylization_1080p", tSty, "ms", "reference: global cv::stylization");
}
