// Lines over colour (Cole et al. 2006, §3.2): the lines' ink coverage a composited over the
// colour pass, premultiplied with one line colour per style.
#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "sf/frame/frame_spec.h"

namespace sf::frame {

namespace {
cv::Vec3b bgr8(const glm::vec3& c) {
  auto ch = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.f, 1.f) * 255.f)); };
  return {ch(c.b), ch(c.g), ch(c.r)};
}
}  // namespace

cv::Mat compositeLines(const cv::Mat& colour, const cv::Mat& coverage, const glm::vec3& lineColour) {
  CV_Assert(colour.type() == CV_8UC3 && coverage.type() == CV_8UC1 && colour.size() == coverage.size());
  cv::Mat out(colour.size(), CV_8UC3);
  const cv::Vec3b lc = bgr8(lineColour);
  tbb::parallel_for(tbb::blocked_range<int>(0, colour.rows, 16), [&](const auto& r) {
    for (int y = r.begin(); y < r.end(); ++y) {
      const auto* c = colour.ptr<cv::Vec3b>(y);
      const auto* a = coverage.ptr<std::uint8_t>(y);
      auto* o = out.ptr<cv::Vec3b>(y);
      for (int x = 0; x < colour.cols; ++x) {
        const int ai = a[x];
        if (ai == 0) {
          o[x] = c[x];
          continue;
        }
        for (int k = 0; k < 3; ++k)
          o[x][k] = static_cast<std::uint8_t>((c[x][k] * (255 - ai) + lc[k] * ai + 127) / 255);
      }
    }
  });
  return out;
}

cv::Mat linesLayerRgba(const cv::Mat& coverage, const glm::vec3& lineColour) {
  CV_Assert(coverage.type() == CV_8UC1);
  const cv::Vec3b lc = bgr8(lineColour);
  cv::Mat out(coverage.size(), CV_8UC4, cv::Scalar(0, 0, 0, 0));
  for (int y = 0; y < coverage.rows; ++y) {
    const auto* a = coverage.ptr<std::uint8_t>(y);
    auto* o = out.ptr<cv::Vec4b>(y);
    for (int x = 0; x < coverage.cols; ++x)
      if (a[x]) o[x] = {lc[0], lc[1], lc[2], a[x]};
  }
  return out;
}

}  // namespace sf::frame
