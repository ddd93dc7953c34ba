// Boolean Map Saliency — Zhang & Sclaroff, "Saliency Detection: A Boolean Map Approach",
// ICCV 2013, §3 (Boolean maps by thresholding, attention from surroundedness, §3.2 attention map
// normalisation by dilation and L2 norm) — and spectral residual (Hou & Zhang 2007) via OpenCV,
// each with an explicit centre prior. Used as Chen et al.'s §IV.A automatic importance map.
#include "sf/importance/saliency.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/saliency.hpp>
#include <tbb/parallel_for.h>

#include "sf/base/strings.h"

namespace sf::importance {

namespace {

// Marks the pixels of `mask` (0/1) connected to the image border (4-connectivity) with 0, leaving
// the surrounded regions at 1: BMS's activation A(B) (§3.1).
void keepSurrounded(cv::Mat& mask, std::vector<int>& stack) {
  const int w = mask.cols, h = mask.rows;
  uchar* m = mask.data;
  stack.clear();
  auto seed = [&](int i) {
    if (m[i]) {
      m[i] = 0;
      stack.push_back(i);
    }
  };
  for (int x = 0; x < w; ++x) {
    seed(x);
    seed((h - 1) * w + x);
  }
  for (int y = 0; y < h; ++y) {
    seed(y * w);
    seed(y * w + w - 1);
  }
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const int x = i % w, y = i / w;
    if (x > 0) seed(i - 1);
    if (x + 1 < w) seed(i + 1);
    if (y > 0) seed(i - w);
    if (y + 1 < h) seed(i + w);
  }
}

cv::Mat booleanMapSaliency(const cv::Mat& small, const SaliencyOptions& o) {
  cv::Mat lab;
  cv::cvtColor(small, lab, cv::COLOR_BGR2Lab);  // 8-bit, each channel spans 0..255
  std::vector<cv::Mat> ch;
  cv::split(lab, ch);
  // Each channel is stretched to the full range so the thresholds sample it evenly (BMS
  // whitens the feature channels for the same reason).
  for (auto& c : ch) cv::normalize(c, c, 0, 255, cv::NORM_MINMAX);
  struct Job {
    int channel;
    int threshold;
  };
  std::vector<Job> jobs;
  const int step = std::max(1, o.thresholdStep);
  for (int c = 0; c < 3; ++c)
    for (int t = step / 2; t < 255; t += step) jobs.push_back({c, t});
  const cv::Mat kernel = cv::getStructuringElement(
      cv::MORPH_RECT, cv::Size(2 * o.dilationPx + 1, 2 * o.dilationPx + 1));
  cv::Mat total = cv::Mat::zeros(small.size(), CV_32F);
  std::mutex mu;
  tbb::parallel_for(std::size_t(0), jobs.size(), [&](std::size_t k) {
    const Job& j = jobs[k];
    std::vector<int> stack;
    cv::Mat sum = cv::Mat::zeros(small.size(), CV_32F);
    for (int polarity = 0; polarity < 2; ++polarity) {
      cv::Mat B = polarity == 0 ? (ch[static_cast<std::size_t>(j.channel)] > j.threshold)
                                : (ch[static_cast<std::size_t>(j.channel)] <= j.threshold);
      B /= 255;  // 0/1
      keepSurrounded(B, stack);
      if (o.dilationPx > 0) cv::dilate(B, B, kernel);
      cv::Mat A;
      B.convertTo(A, CV_32F);
      const double n = cv::norm(A, cv::NORM_L2);  // §3.2: L2 normalisation favours small,
      if (n > 0) sum += A / n;                    // compact surrounded regions
    }
    std::lock_guard<std::mutex> lock(mu);
    total += sum;
  });
  return total;
}

cv::Mat spectralResidual(const cv::Mat& small) {
  auto sr = cv::saliency::StaticSaliencySpectralResidual::create();
  cv::Mat map;
  if (!sr->computeSaliency(small, map)) return cv::Mat::zeros(small.size(), CV_32F);
  map.convertTo(map, CV_32F);
  return map;
}

}  // namespace

Result<SaliencyModel> parseSaliencyModel(const std::string& name) {
  std::string s = toLower(name);
  if (s == "bms" || s == "boolean" || s == "saliency" || s.empty()) return SaliencyModel::BooleanMap;
  if (s == "spectral" || s == "sr" || s == "spectral-residual") return SaliencyModel::SpectralResidual;
  return Error{"unknown saliency model \"" + name + "\" (bms or spectral)"};
}

cv::Mat centrePriorMap(const cv::Size& size, float sigmaFraction) {
  cv::Mat g(size, CV_32F);
  const float cx = 0.5f * static_cast<float>(size.width - 1);
  const float cy = 0.5f * static_cast<float>(size.height - 1);
  const float sx = std::max(1e-3f, sigmaFraction * static_cast<float>(size.width));
  const float sy = std::max(1e-3f, sigmaFraction * static_cast<float>(size.height));
  std::vector<float> gx(static_cast<std::size_t>(size.width));
  for (int x = 0; x < size.width; ++x) {
    const float d = (static_cast<float>(x) - cx) / sx;
    gx[static_cast<std::size_t>(x)] = std::exp(-0.5f * d * d);
  }
  for (int y = 0; y < size.height; ++y) {
    const float d = (static_cast<float>(y) - cy) / sy;
    const float gy = std::exp(-0.5f * d * d);
    float* p = g.ptr<float>(y);
    for (int x = 0; x < size.width; ++x) p[x] = gy * gx[static_cast<std::size_t>(x)];
  }
  return g;
}

Result<cv::Mat> computeSaliency(const cv::Mat& image, const SaliencyOptions& o) {
  if (image.empty()) return Error{"saliency: the image is empty"};
  if (image.depth() != CV_8U) return Error{"saliency: the image must be 8-bit"};
  if (o.workingWidthPx < 16) return Error{"saliency: the working width must be at least 16 px"};
  // Written so that NaN fails each check.
  if (!(o.centrePrior >= 0.f && o.centrePrior <= 1.f))
    return Error{"saliency: the centre prior must be a finite number in [0, 1]"};
  if (!(o.centreSigma > 0.f && o.centreSigma <= 100.f))
    return Error{"saliency: the centre sigma must be a finite number in (0, 100]"};
  if (!(o.blurFraction >= 0.f && o.blurFraction <= 1.f))
    return Error{"saliency: the blur fraction must be a finite number in [0, 1]"};
  if (!(o.gamma >= 0.f && o.gamma <= 100.f)) return Error{"saliency: gamma must be a finite number in [0, 100]"};
  if (o.dilationPx < 0 || o.dilationPx > 1000) return Error{"saliency: the dilation must lie in [0, 1000] px"};
  cv::Mat bgr = image;
  if (image.channels() == 1) cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  else if (image.channels() == 4) cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
  const int ww = std::min(o.workingWidthPx, image.cols);
  const int wh = std::max(1, static_cast<int>(std::lround(static_cast<double>(image.rows) * ww / image.cols)));
  cv::Mat small;
  if (ww == image.cols) small = bgr;
  else cv::resize(bgr, small, cv::Size(ww, wh), 0, 0, cv::INTER_AREA);

  cv::Mat S = o.model == SaliencyModel::BooleanMap ? booleanMapSaliency(small, o)
                                                   : spectralResidual(small);
  const double sigma = std::max(0.5, static_cast<double>(o.blurFraction) * ww);
  cv::GaussianBlur(S, S, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
  cv::normalize(S, S, 0, 1, cv::NORM_MINMAX);
  if (o.centrePrior > 0) {
    cv::Mat G = centrePriorMap(S.size(), o.centreSigma);
    S = S.mul((1.f - o.centrePrior) + o.centrePrior * G);
  }
  if (o.equalize) cv::normalize(S, S, 0, 1, cv::NORM_MINMAX);
  if (o.gamma > 0.f && o.gamma != 1.f) cv::pow(S, o.gamma, S);
  cv::Mat out;
  if (S.size() == image.size()) out = S;
  else cv::resize(S, out, image.size(), 0, 0, cv::INTER_LINEAR);
  cv::min(cv::max(out, 0.0), 1.0, out);
  return out;
}

}  // namespace sf::importance
