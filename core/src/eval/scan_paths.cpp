// Pictures of where viewers looked (Cole et al. 2006, Fig. 7); see the header.
#include "sf/eval/scan_paths.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace sf::eval {
namespace {

// Distinct, dark enough to read on a washed picture (BGR).
constexpr std::array<std::array<int, 3>, 8> kPalette{{
    {{180, 80, 20}}, {{30, 110, 220}}, {{60, 150, 40}}, {{160, 40, 160}},
    {{20, 40, 200}}, {{140, 130, 0}}, {{0, 90, 140}}, {{90, 90, 90}},
}};

// The time a fixation counts for, as emphasisUnderFixations weighs it.
double weight(const FixationPath& p, std::size_t i) {
  const auto& f = p.fixations;
  if (f[i].duration >= 0) return f[i].duration;
  return i + 1 < f.size() ? f[i + 1].t - f[i].t : 0.0;
}

}  // namespace

cv::Mat drawScanPaths(const cv::Mat& stimulus, std::span<const FixationPath> paths) {
  cv::Mat out;
  cv::addWeighted(stimulus, 2.0 / 3.0, cv::Mat(stimulus.size(), stimulus.type(), cv::Scalar::all(255)), 1.0 / 3.0, 0, out);
  const double scale = std::max(stimulus.cols, stimulus.rows) / 100.0;  // a 1-s fixation: ~4 % of the picture
  const cv::Rect frame(0, 0, stimulus.cols, stimulus.rows);
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const auto& c = kPalette[k % kPalette.size()];
    const cv::Scalar colour(c[0], c[1], c[2]);
    const auto& f = paths[k].fixations;
    const int thickness = std::max(1, static_cast<int>(std::lround(scale / 4)));
    auto at = [](const Fixation& x) { return cv::Point(static_cast<int>(std::floor(x.x)), static_cast<int>(std::floor(x.y))); };
    for (std::size_t i = 0; i + 1 < f.size(); ++i)
      if (frame.contains(at(f[i])) && frame.contains(at(f[i + 1])))
        cv::line(out, at(f[i]), at(f[i + 1]), colour, thickness, cv::LINE_AA);
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (!frame.contains(at(f[i]))) continue;
      const int r = std::max(2, static_cast<int>(std::lround(2 * scale * std::sqrt(std::max(0.0, weight(paths[k], i))))));
      cv::circle(out, at(f[i]), r, colour, cv::FILLED, cv::LINE_AA);
      cv::circle(out, at(f[i]), r, cv::Scalar::all(255), std::max(1, thickness / 2), cv::LINE_AA);
    }
  }
  return out;
}

cv::Mat drawDensity(const cv::Mat& stimulus, const cv::Mat& density) {
  double peak = 0;
  cv::minMaxLoc(density, nullptr, &peak);
  cv::Mat out = stimulus.clone();
  if (!(peak > 0)) return out;
  // 0 at a tenth of the peak, 1 at 99 % of it.
  cv::Mat t = (density / peak - 0.1) / 0.89;
  t = cv::min(cv::max(t, 0.0), 1.0);
  cv::Mat t8, heat;
  t.convertTo(t8, CV_8U, 255.0);
  cv::applyColorMap(t8, heat, cv::COLORMAP_TURBO);
  for (int y = 0; y < out.rows; ++y)
    for (int x = 0; x < out.cols; ++x) {
      const float a = 0.65f * t.at<float>(y, x);
      if (a <= 0) continue;
      auto& o = out.at<cv::Vec3b>(y, x);
      const auto& h = heat.at<cv::Vec3b>(y, x);
      for (int ch = 0; ch < 3; ++ch) o[ch] = cv::saturate_cast<uchar>((1 - a) * o[ch] + a * h[ch]);
    }
  return out;
}

}  // namespace sf::eval
