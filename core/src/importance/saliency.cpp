// Boolean Map Saliency — Zhang & Sclaroff, "Saliency Detection: A Boolean Map Approach",
// ICCV 2013, §3 (Boolean maps by thresholding feature channels, attention from surroundedness,
// the attention maps dilated by ω, averaged and smoothed), with the colour-space whitening of its
// journal version (Zhang & Sclaroff, TPAMI 2016) — and spectral residual (Hou & Zhang 2007) via
// OpenCV. Used as Chen et al.'s §IV.A automatic importance map.
//
// Beyond the paper (BMS predicts fixations; an importance map must cover the subject):
//  - Surroundedness is soft: a region of a Boolean map keeps the weight exp(-BndCon²/2σ²), with
//    BndCon = (its pixels on the image border) / sqrt(its area), the boundary connectivity of
//    Zhu, Liang, Wei & Sun, "Saliency Optimization from Robust Background Detection", CVPR 2014
//    (σ = 1 as theirs). BMS's flood fill from the border is the limit σ → 0, which zeroes a
//    subject the frame cuts (petals filling a close-up, a person at the edge of a street); here a
//    region that touches one border along part of its outline keeps most of its weight, while
//    one spread along the border (sky, ground, the complement of a subject) keeps almost none.
//  - BMS's L2 normalisation of each attention map (§3.2) favours small regions: a large subject
//    gets 1/sqrt(its area) per pixel and loses to clutter. Instead each region is damped by its
//    size, 1 - exp(-area / 1 % of the frame) (specks and clutter fragments count little), and each
//    map by sqrt(the share of its surrounded mass that is its largest region): a map that isolates
//    one region says more than one that cuts the image into fragments.
//  - The centre prior is explicit and mild: S' = S * ((1 - w) + w * G(x)).
//  - The map is stretched to the subject rather than to its single brightest pixel: the mean of
//    its Otsu background (the class below the threshold of the map's own histogram) goes to 0 and
//    the mean of its Otsu foreground to 1 (clamped), so a subject reaches importance 1 over most
//    of its area and the background stays low.
#include "sf/importance/saliency.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/saliency.hpp>
#include <tbb/parallel_for.h>

#include "sf/base/strings.h"

namespace sf::importance {

namespace {

// The feature channels: CIE Lab, whitened with the image's own colour covariance (ZCA: the
// channels decorrelated and scaled to unit variance, as BMS's journal version does), quantised
// so that 0..255 spans ±3 standard deviations about the mean. The regulariser (in Lab units)
// keeps a channel with almost no variance — a grey photo's a*, b* — from being blown up into
// noise that every threshold would cut.
std::array<cv::Mat, 3> whitenedLab(const cv::Mat& small) {
  constexpr double kRegulariserLab = 4.0, kSpanSd = 3.0;
  cv::Mat f, lab;
  small.convertTo(f, CV_32FC3, 1.0 / 255.0);
  cv::cvtColor(f, lab, cv::COLOR_BGR2Lab);  // L* 0..100, a*, b* about -110..110
  const cv::Mat X = lab.reshape(1, lab.rows * lab.cols);
  cv::Mat cov, mean;
  cv::calcCovarMatrix(X, cov, mean, cv::COVAR_NORMAL | cv::COVAR_ROWS | cv::COVAR_SCALE, CV_64F);
  cv::Mat values, vectors;  // cov = vectors^T diag(values) vectors
  cv::eigen(cov, values, vectors);
  cv::Mat D = cv::Mat::zeros(3, 3, CV_64F);
  for (int i = 0; i < 3; ++i)
    D.at<double>(i, i) = 1.0 / std::sqrt(std::max(0.0, values.at<double>(i)) + kRegulariserLab * kRegulariserLab);
  const double scale = 127.5 / kSpanSd;
  const cv::Mat W = scale * (vectors.t() * D * vectors);
  cv::Mat M(3, 4, CV_64F);  // q = W (x - mean) + 127.5
  W.copyTo(M.colRange(0, 3));
  const cv::Mat offset = 127.5 - W * mean.t();
  offset.copyTo(M.col(3));
  cv::Mat q, q8;
  cv::transform(lab, q, M);
  q.convertTo(q8, CV_8UC3);  // rounds and saturates
  std::array<cv::Mat, 3> ch;
  cv::split(q8, ch.data());
  return ch;
}

struct Scratch {
  cv::Mat labels;
  std::vector<int> border, area;
  std::vector<uchar> weight;
};

// The attention of one Boolean map B (0/1), 0..255: each 4-connected region of B weighted by its
// boundary connectivity and its size (see the header comment). Returns the share of the map's
// surrounded mass held by its largest region.
double softSurroundedness(const cv::Mat& B, float sigma, Scratch& s, cv::Mat& A) {
  constexpr double kSmallRegionFraction = 0.01;
  const int n = cv::connectedComponents(B, s.labels, 4, CV_32S);
  const int w = B.cols, h = B.rows;
  s.border.assign(static_cast<std::size_t>(n), 0);
  s.area.assign(static_cast<std::size_t>(n), 0);
  for (int y = 0; y < h; ++y) {
    const int* L = s.labels.ptr<int>(y);
    for (int x = 0; x < w; ++x) s.area[static_cast<std::size_t>(L[x])]++;
  }
  auto count = [&](int y, int x) { s.border[static_cast<std::size_t>(s.labels.at<int>(y, x))]++; };
  for (int x = 0; x < w; ++x) {
    count(0, x);
    if (h > 1) count(h - 1, x);
  }
  for (int y = 1; y + 1 < h; ++y) {
    count(y, 0);
    if (w > 1) count(y, w - 1);
  }
  s.weight.assign(static_cast<std::size_t>(n), 0);  // label 0: the pixels where B is 0
  const double k = sigma > 0.f ? 1.0 / (2.0 * sigma * sigma) : 0.0;
  const double smallArea = kSmallRegionFraction * w * h;
  double total = 0, largest = 0;
  for (int l = 1; l < n; ++l) {
    const auto b = static_cast<double>(s.border[static_cast<std::size_t>(l)]);
    if (b > 0 && sigma <= 0.f) continue;  // BMS's hard rule
    const double area = s.area[static_cast<std::size_t>(l)];
    const double wt = std::exp(-b * b / area * k) * (1.0 - std::exp(-area / smallArea));  // BndCon² = b²/area
    const auto w8 = static_cast<uchar>(std::lround(255.0 * wt));
    s.weight[static_cast<std::size_t>(l)] = w8;
    total += w8 * area;
    largest = std::max(largest, w8 * area);
  }
  A.create(B.size(), CV_8U);
  for (int y = 0; y < h; ++y) {
    const int* L = s.labels.ptr<int>(y);
    uchar* a = A.ptr<uchar>(y);
    for (int x = 0; x < w; ++x) a[x] = s.weight[static_cast<std::size_t>(L[x])];
  }
  return total > 0 ? largest / total : 0.0;
}

cv::Mat booleanMapSaliency(const cv::Mat& small, const SaliencyOptions& o) {
  const std::array<cv::Mat, 3> ch = whitenedLab(small);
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
  // One sum a job, added in job order afterwards: the map does not depend on the scheduling.
  std::vector<cv::Mat> sums(jobs.size());
  tbb::parallel_for(std::size_t(0), jobs.size(), [&](std::size_t k) {
    const Job& j = jobs[k];
    const cv::Mat& c = ch[static_cast<std::size_t>(j.channel)];
    Scratch scratch;
    cv::Mat sum = cv::Mat::zeros(small.size(), CV_32F), B, A;
    for (int polarity = 0; polarity < 2; ++polarity) {
      cv::compare(c, j.threshold, B, polarity == 0 ? cv::CMP_GT : cv::CMP_LE);  // a map and its complement
      const double single = softSurroundedness(B, o.borderSigma, scratch, A);
      if (single <= 0) continue;
      if (o.dilationPx > 0) cv::dilate(A, A, kernel);  // §3.2: dilation by ω
      cv::addWeighted(sum, 1.0, A, std::sqrt(single) / 255.0, 0.0, sum, CV_32F);
    }
    sums[k] = sum;
  });
  cv::Mat total = cv::Mat::zeros(small.size(), CV_32F);
  for (const cv::Mat& sum : sums) total += sum;
  return total;
}

cv::Mat spectralResidual(const cv::Mat& small) {
  auto sr = cv::saliency::StaticSaliencySpectralResidual::create();
  cv::Mat map;
  if (!sr->computeSaliency(small, map)) return cv::Mat::zeros(small.size(), CV_32F);
  map.convertTo(map, CV_32F);
  return map;
}

// Stretches S (in [0, 1]) so that the mean of its Otsu background becomes 0 and the mean of its
// Otsu foreground 1, clamped to [0, 1]; a flat map is left as it is.
void stretchToSubject(cv::Mat& S) {
  constexpr int kBins = 256;
  std::array<double, kBins> hist{}, value{};
  for (int y = 0; y < S.rows; ++y) {
    const float* p = S.ptr<float>(y);
    for (int x = 0; x < S.cols; ++x) {
      const auto b = static_cast<std::size_t>(std::clamp(static_cast<int>(p[x] * (kBins - 1) + 0.5f), 0, kBins - 1));
      hist[b] += 1.0;
      value[b] += p[x];
    }
  }
  double total = 0, totalValue = 0;
  for (std::size_t b = 0; b < kBins; ++b) {
    total += hist[b];
    totalValue += value[b];
  }
  // Otsu: the split that maximises the between-class variance w0 w1 (m1 - m0)².
  double w0 = 0, v0 = 0, best = -1, bgMean = 0, fgMean = 0;
  for (std::size_t b = 0; b + 1 < kBins; ++b) {
    w0 += hist[b];
    v0 += value[b];
    const double w1 = total - w0;
    if (w0 <= 0 || w1 <= 0) continue;
    const double m0 = v0 / w0, m1 = (totalValue - v0) / w1;
    const double between = w0 * w1 * (m1 - m0) * (m1 - m0);
    if (between > best) {
      best = between;
      bgMean = m0;
      fgMean = m1;
    }
  }
  if (fgMean - bgMean < 1e-6) return;
  S = (S - bgMean) * (1.0 / (fgMean - bgMean));
  cv::min(cv::max(S, 0.0), 1.0, S);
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
  if (!(o.borderSigma >= 0.f && o.borderSigma <= 100.f))
    return Error{"saliency: the border sigma must be a finite number in [0, 100]"};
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
  if (o.equalize) {
    cv::normalize(S, S, 0, 1, cv::NORM_MINMAX);
    stretchToSubject(S);
  }
  if (o.gamma > 0.f && o.gamma != 1.f) cv::pow(S, o.gamma, S);
  cv::Mat out;
  if (S.size() == image.size()) out = S;
  else cv::resize(S, out, image.size(), 0, 0, cv::INTER_LINEAR);
  cv::min(cv::max(out, 0.0), 1.0, out);
  return out;
}

}  // namespace sf::importance
