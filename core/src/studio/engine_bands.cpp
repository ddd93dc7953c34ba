// The emphasis bands of Cole et al. 2006, Figure 2 (sf/studio/bands.h): one pass over the frame,
// on the render worker's thread.
#include "sf/studio/bands.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include "sf/base/check.h"

namespace sf::studio {

EmphasisBand bandOf(float E, float e0, float e1) {
  const float eps = 1e-3f * std::max(1e-3f, std::abs(e1 - e0));
  if (std::abs(E - e0) <= eps) return EmphasisBand::Focus;
  if (std::abs(E - e1) <= eps) return EmphasisBand::Far;
  // Past either end (an emphasis outside [e0, e1]) counts as that end.
  const float t = e1 != e0 ? (E - e0) / (e1 - e0) : 0.f;
  if (t <= 0.f) return EmphasisBand::Focus;
  if (t >= 1.f) return EmphasisBand::Far;
  return EmphasisBand::Transition;
}

cv::Vec3b bandColour(EmphasisBand b) {
  switch (b) {
    case EmphasisBand::Focus: return {90, 200, 60};
    case EmphasisBand::Transition: return {40, 200, 250};
    case EmphasisBand::Far: return {200, 110, 50};
  }
  return {0, 0, 0};
}

cv::Mat tintByEmphasisBands(const cv::Mat& bgr, const cv::Mat& emphasis, float e0, float e1) {
  SF_CHECK(bgr.empty() || bgr.type() == CV_8UC3);
  cv::Mat out;
  if (emphasis.empty() || emphasis.size() != bgr.size() || emphasis.type() != CV_32FC1) {
    if (!bgr.empty()) cv::cvtColor(bgr, out, cv::COLOR_BGR2BGRA);
    return out;
  }
  out.create(bgr.size(), CV_8UC4);
  const cv::Vec3b colours[3] = {bandColour(EmphasisBand::Focus), bandColour(EmphasisBand::Transition),
                                bandColour(EmphasisBand::Far)};
  tbb::parallel_for(0, bgr.rows, [&](int y) {
    const auto* src = bgr.ptr<cv::Vec3b>(y);
    const auto* E = emphasis.ptr<float>(y);
    auto* dst = out.ptr<cv::Vec4b>(y);
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b& t = colours[static_cast<int>(bandOf(E[x], e0, e1))];
      for (int c = 0; c < 3; ++c)
        dst[x][c] = static_cast<std::uint8_t>((6 * src[x][c] + 4 * t[c] + 5) / 10);  // 0.6 image + 0.4 tint
      dst[x][3] = 255;
    }
  });
  return out;
}

}  // namespace sf::studio
