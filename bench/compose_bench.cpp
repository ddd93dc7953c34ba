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
// whole image with a fixed kernel, then the eq. 8 weights. Buffers persist between runs (OpenCV
// reuses a destination of the right size), so the reference does not pay for fresh pages.
struct Naive {
  cv::Mat lab, des, grey, g1, g2, D, ink, lines, w[3], wc, a, b, acc, out;
  std::vector<cv::Mat> ch;
};
const cv::Mat& naiveThree(Naive& n, const cv::Mat& img, const cv::Mat& I, const std::vector<float>& E) {
  cv::cvtColor(img, n.lab, cv::COLOR_BGR2Lab);
  cv::split(n.lab, n.ch);
  n.ch[1].setTo(128);
  n.ch[2].setTo(128);
  cv::merge(n.ch, n.lab);
  cv::cvtColor(n.lab, n.des, cv::COLOR_Lab2BGR);
  cv::cvtColor(img, n.grey, cv::COLOR_BGR2GRAY);
  n.grey.convertTo(n.g2, CV_32F, 1.0 / 255);
  cv::GaussianBlur(n.g2, n.g1, cv::Size(), 1.2);
  cv::GaussianBlur(n.g2, n.g2, cv::Size(), 1.92);
  cv::scaleAdd(n.g2, -0.98, n.g1, n.D);
  cv::compare(n.D, -0.008, n.ink, cv::CMP_LT);
  n.lines.create(img.size(), CV_8UC3);
  n.lines.setTo(cv::Scalar(255, 255, 255));
  n.lines.setTo(cv::Scalar(20, 20, 20), n.ink);
  // Hat weights (evenly spaced levels): W_i = max(0, 1 - |I - E_i| / gap).
  const double gap = E[0] - E[1];
  const cv::Mat* styles[3] = {&img, &n.des, &n.lines};
  for (int i = 0; i < 3; ++i) {
    cv::absdiff(I, cv::Scalar(E[static_cast<std::size_t>(i)]), n.w[i]);
    n.w[i].convertTo(n.w[i], CV_32F, -1.0 / gap, 1.0);
    cv::max(n.w[i], 0.0, n.w[i]);
    cv::merge(std::vector<cv::Mat>{n.w[i], n.w[i], n.w[i]}, n.wc);
    styles[i]->convertTo(n.a, CV_32FC3);
    cv::multiply(n.a, n.wc, n.b);
    if (i == 0) n.b.copyTo(n.acc);
    else cv::add(n.acc, n.b, n.acc);
  }
  n.acc.convertTo(n.out, CV_8UC3);
  return n.out;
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
  Naive naive;
  const double tNaive = sf::bench::medianMs([&] { (void)naiveThree(naive, img, I, evenLevels(3)); }, 9, 2);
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
