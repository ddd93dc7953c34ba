// Chen et al., §III eq. 1: C(x) = sum_i W_i S_i / sum_i W_i, with W_i from eq. 8 (slip fixed,
// levels.cpp) and each S_i spatially varying (§V.B, style_eval.cpp): the kernel of style i at x
// scales with W_i(x). Evaluated lazily per tile: only styles (and kernel sizes) whose weight is
// non-zero in a tile are computed there.
#include "sf/compose/compose.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>

#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include "style_eval.h"

namespace sf::compose {

namespace {

Result<cv::Mat> toBgr8(const cv::Mat& image, const char* what) {
  if (image.empty() || image.rows == 0 || image.cols == 0)
    return Error{std::string(what) + " is empty (zero-sized image)"};
  if (image.depth() != CV_8U)
    return Error{std::string(what) + " must be 8-bit (convert 16-bit or float images first)"};
  if (image.channels() == 3) return image;
  cv::Mat out;
  if (image.channels() == 1) cv::cvtColor(image, out, cv::COLOR_GRAY2BGR);
  else if (image.channels() == 4) cv::cvtColor(image, out, cv::COLOR_BGRA2BGR);
  else return Error{std::string(what) + " has " + std::to_string(image.channels()) + " channels"};
  return out;
}

Status checkMap(const cv::Mat& m, const cv::Size& size, const char* what) {
  if (m.empty()) return Error{std::string(what) + " is empty"};
  if (m.type() != CV_32F) return Error{std::string(what) + " must be a 1-channel float map"};
  if (m.size() != size) {
    std::ostringstream s;
    s << what << " is " << m.cols << "x" << m.rows << " but the image is " << size.width << "x"
      << size.height << " (sizes must match)";
    return Error{s.str()};
  }
  return okStatus();
}

// Per-pixel kernel-level selection for a weight w in (0, 1]: levels k0 and k0 + 1, fraction f.
inline void levelOf(float w, int K, int& k0, float& f) {
  const float t = w * static_cast<float>(K);
  k0 = static_cast<int>(t);
  if (k0 >= K) {
    k0 = K;
    f = 0.f;
  } else {
    f = t - static_cast<float>(k0);
  }
}

// Adds w(x) * S(x) over `rect` to acc, S blended from the kernel levels the weights need.
// Returns the number of kernel levels evaluated.
int accumulateStyle(StyleKind kind, const StyleInput& in, const detail::Guides& g,
                    const StyleSettings& s, const cv::Rect& rect, const cv::Mat& w, int K,
                    cv::Mat& acc) {
  if (!detail::hasKernel(kind)) {
    cv::Mat S = detail::evalStyle(kind, in, g, s, rect, 1.f);
    for (int y = 0; y < rect.height; ++y) {
      const float* wp = w.ptr<float>(y);
      const auto* sp = S.ptr<cv::Vec3b>(y);
      auto* ap = acc.ptr<cv::Vec3f>(y);
      for (int x = 0; x < rect.width; ++x) {
        if (wp[x] <= 0.f) continue;
        for (int c = 0; c < 3; ++c) ap[x][c] += wp[x] * static_cast<float>(sp[x][c]);
      }
    }
    return 1;
  }
  std::vector<char> need(static_cast<std::size_t>(K + 1), 0);
  for (int y = 0; y < rect.height; ++y) {
    const float* wp = w.ptr<float>(y);
    for (int x = 0; x < rect.width; ++x) {
      if (wp[x] <= 0.f) continue;
      int k0;
      float f;
      levelOf(wp[x], K, k0, f);
      need[static_cast<std::size_t>(k0)] = 1;
      if (f > 0.f) need[static_cast<std::size_t>(k0 + 1)] = 1;
    }
  }
  std::vector<cv::Mat> L(static_cast<std::size_t>(K + 1));
  int evals = 0;
  for (int k = 0; k <= K; ++k) {
    if (!need[static_cast<std::size_t>(k)]) continue;
    L[static_cast<std::size_t>(k)] =
        detail::evalStyle(kind, in, g, s, rect, static_cast<float>(k) / static_cast<float>(K));
    ++evals;
  }
  for (int y = 0; y < rect.height; ++y) {
    const float* wp = w.ptr<float>(y);
    auto* ap = acc.ptr<cv::Vec3f>(y);
    for (int x = 0; x < rect.width; ++x) {
      if (wp[x] <= 0.f) continue;
      int k0;
      float f;
      levelOf(wp[x], K, k0, f);
      const auto& a = L[static_cast<std::size_t>(k0)].at<cv::Vec3b>(y, x);
      if (f > 0.f) {
        const auto& b = L[static_cast<std::size_t>(k0 + 1)].at<cv::Vec3b>(y, x);
        for (int c = 0; c < 3; ++c)
          ap[x][c] += wp[x] * ((1.f - f) * static_cast<float>(a[c]) + f * static_cast<float>(b[c]));
      } else {
        for (int c = 0; c < 3; ++c) ap[x][c] += wp[x] * static_cast<float>(a[c]);
      }
    }
  }
  return evals;
}

std::vector<cv::Rect> tilesOf(const cv::Size& size, int tile) {
  std::vector<cv::Rect> r;
  for (int y = 0; y < size.height; y += tile)
    for (int x = 0; x < size.width; x += tile)
      r.emplace_back(x, y, std::min(tile, size.width - x), std::min(tile, size.height - y));
  return r;
}

}  // namespace

cv::Mat weightMap(const cv::Mat& importance, const std::vector<float>& levels, std::size_t i) {
  cv::Mat w(importance.size(), CV_32F);
  for (int y = 0; y < importance.rows; ++y) {
    const float* p = importance.ptr<float>(y);
    float* q = w.ptr<float>(y);
    for (int x = 0; x < importance.cols; ++x) q[x] = hatWeight(p[x], levels, i);
  }
  return w;
}

Result<cv::Mat> compose(const StyleInput& input, const cv::Mat& importance,
                        const ComposeOptions& options, ComposeReport* report) {
  SF_ASSIGN(cv::Mat image, toBgr8(input.image, "the image"));
  SF_TRY(checkMap(importance, image.size(), "the importance map"));
  const std::size_t n = options.styles.size();
  if (n == 0) return Error{"no styles given"};
  std::vector<float> E = options.levels.empty() ? evenLevels(static_cast<int>(n)) : options.levels;
  SF_TRY(checkLevels(E, n));
  if (options.tileSizePx < 8) return Error{"tile size must be at least 8 px"};
  if (options.kernelSteps < 1) return Error{"kernel steps must be at least 1"};

  StyleInput in = input;
  in.image = image;
  bool needLines = std::find(options.styles.begin(), options.styles.end(), StyleKind::Lines) !=
                   options.styles.end();
  SF_ASSIGN(detail::Guides guides, detail::makeGuides(in, options.settings, needLines));

  const std::vector<cv::Rect> tiles = tilesOf(image.size(), options.tileSizePx);
  std::vector<std::atomic<int>> perStyle(n), evals(n);
  cv::Mat out(image.size(), CV_8UC3);
  const int K = options.kernelSteps;

  tbb::parallel_for(std::size_t(0), tiles.size(), [&](std::size_t ti) {
    const cv::Rect& r = tiles[ti];
    // Weights of every style on this tile (eq. 8), and which styles are non-zero here.
    std::vector<cv::Mat> W(n);
    std::vector<char> active(n, 0);
    for (std::size_t i = 0; i < n; ++i) W[i] = cv::Mat::zeros(r.size(), CV_32F);
    for (int y = 0; y < r.height; ++y) {
      const float* ip = importance.ptr<float>(r.y + y) + r.x;
      for (int x = 0; x < r.width; ++x) {
        WeightPair p = weightPair(ip[x], E);
        if (p.first == p.second) {
          W[static_cast<std::size_t>(p.first)].at<float>(y, x) = 1.f;
          active[static_cast<std::size_t>(p.first)] = 1;
          continue;
        }
        if (p.t < 1.f) {
          W[static_cast<std::size_t>(p.first)].at<float>(y, x) = 1.f - p.t;
          active[static_cast<std::size_t>(p.first)] = 1;
        }
        if (p.t > 0.f) {
          W[static_cast<std::size_t>(p.second)].at<float>(y, x) = p.t;
          active[static_cast<std::size_t>(p.second)] = 1;
        }
      }
    }
    cv::Mat acc = cv::Mat::zeros(r.size(), CV_32FC3);
    for (std::size_t i = 0; i < n; ++i) {
      if (!active[i]) continue;
      perStyle[i]++;
      evals[i] += accumulateStyle(options.styles[i], in, guides, options.settings, r, W[i], K, acc);
    }
    // Eq. 1: the hat weights already sum to 1 (K = 1), so C = sum_i W_i S_i.
    acc.convertTo(out(r), CV_8UC3);
  });

  if (report) {
    report->tiles = static_cast<int>(tiles.size());
    report->tilesPerStyle.assign(n, 0);
    report->kernelEvals.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      report->tilesPerStyle[i] = perStyle[i].load();
      report->kernelEvals[i] = evals[i].load();
    }
  }
  return out;
}

Result<cv::Mat> compose(const cv::Mat& image, const cv::Mat& importance,
                        const ComposeOptions& options, ComposeReport* report) {
  StyleInput in;
  in.image = image;
  return compose(in, importance, options, report);
}

Result<cv::Mat> renderStyle(StyleKind kind, const StyleInput& input, const cv::Mat& weight,
                            const StyleSettings& settings, int kernelSteps) {
  SF_ASSIGN(cv::Mat image, toBgr8(input.image, "the image"));
  SF_TRY(checkMap(weight, image.size(), "the weight map"));
  if (kernelSteps < 1) return Error{"kernel steps must be at least 1"};
  StyleInput in = input;
  in.image = image;
  SF_ASSIGN(detail::Guides guides, detail::makeGuides(in, settings, kind == StyleKind::Lines));
  const cv::Rect all(0, 0, image.cols, image.rows);
  cv::Mat acc = cv::Mat::zeros(image.size(), CV_32FC3);
  // Where the weight is zero the style is its zero-kernel self, shown at full strength.
  cv::Mat w = weight.clone();
  cv::Mat zero = weight <= 0.f;
  accumulateStyle(kind, in, guides, settings, all, w, kernelSteps, acc);
  cv::Mat base = detail::evalStyle(kind, in, guides, settings, all, 0.f);
  cv::Mat out;
  acc.convertTo(out, CV_8UC3);
  base.copyTo(out, zero);
  // Elsewhere acc = w * S; undo the weight so the layer itself is shown.
  for (int y = 0; y < out.rows; ++y) {
    const float* wp = w.ptr<float>(y);
    const auto* ap = acc.ptr<cv::Vec3f>(y);
    auto* op = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < out.cols; ++x)
      if (wp[x] > 0.f)
        for (int c = 0; c < 3; ++c) op[x][c] = cv::saturate_cast<uchar>(ap[x][c] / wp[x]);
  }
  return out;
}

cv::Mat visualizeLevels(const cv::Mat& importance, const std::vector<float>& levels) {
  const std::size_t n = levels.size();
  cv::Mat out(importance.size(), CV_8UC3);
  auto colourOf = [n](std::size_t i) {
    // red (first) through green to blue (last), as in the paper's figures (BGR order)
    const float t = n <= 1 ? 0.f : static_cast<float>(i) / static_cast<float>(n - 1);
    const float r = std::max(0.f, 1.f - 2.f * t), b = std::max(0.f, 2.f * t - 1.f);
    const float g = 1.f - r - b;
    return cv::Vec3f(255.f * b, 255.f * g, 255.f * r);
  };
  for (int y = 0; y < importance.rows; ++y) {
    const float* p = importance.ptr<float>(y);
    auto* o = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < importance.cols; ++x) {
      WeightPair wp = weightPair(p[x], levels);
      cv::Vec3f c = colourOf(static_cast<std::size_t>(wp.first)) * (1.f - wp.t) +
                    colourOf(static_cast<std::size_t>(wp.second)) * wp.t;
      o[x] = cv::Vec3b(cv::saturate_cast<uchar>(c[0]), cv::saturate_cast<uchar>(c[1]),
                       cv::saturate_cast<uchar>(c[2]));
    }
  }
  return out;
}

}  // namespace sf::compose
