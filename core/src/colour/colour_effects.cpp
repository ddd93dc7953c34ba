#include "sf/colour/colour_effects.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>
#include <opencv2/imgproc.hpp>

#include "sf/base/pixel_scale.h"
#include "sf/colour/blur_levels.h"
#include "sf/colour/composite_math.h"

namespace sf::colour {

cv::Mat applyColourEffects(const ColourLayers& in, const style::Style& st) {
  const int W = in.premultiplied.cols, H = in.premultiplied.rows;
  const float scale = pixelScale(H);
  const bool blurs = styleBlurs(st.blur);
  cv::Mat level[kBlurLevels + 1], emph3;
  level[0] = in.premultiplied;
  emph3 = in.emphasisTimesCoverage;
  cv::Mat cov3;
  cv::extractChannel(in.premultiplied, cov3, 3);
  for (int k = 1; k <= kBlurLevels; ++k) {
    if (!blurs) {
      level[k] = level[0];
      continue;
    }
    double sigma = k * kMaxBlurRadiusPx / kBlurLevels * scale * 0.5;
    cv::GaussianBlur(in.premultiplied, level[k], cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
    if (k == kBlurLevels) {
      cv::GaussianBlur(in.emphasisTimesCoverage, emph3, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
      cv::GaussianBlur(cov3, cov3, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
    }
  }
  // The per-pixel maths of the GL and CPU composites (sf/colour/composite_math.h).
  const float weakest = std::min(st.e0, st.e1);
  const glm::vec4 tb = blurLevelCoeffs(st.blur).vec(), td = transferCoeffs(st.desaturation).vec(),
                  tf = transferCoeffs(st.fade).vec();
  auto at = [](const cv::Mat& m, int y, int x) {
    const cv::Vec4f& c = m.at<cv::Vec4f>(y, x);
    return glm::vec4(c[0], c[1], c[2], c[3]);
  };
  cv::Mat out(H, W, CV_8UC3);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const glm::vec4 c0 = at(level[0], y, x);
      const glm::vec2 blurred(emph3.at<float>(y, x), cov3.at<float>(y, x));
      const float E = glsl::pixelEmphasis(in.emphasisTimesCoverage.at<float>(y, x), c0.w,
                                          glsl::emphasisAround(blurred, weakest));
      const glm::vec4 c = glsl::blendLevels(glsl::levelWeights(glsl::blurLevel(tb, E)), c0,
                                            at(level[1], y, x), at(level[2], y, x),
                                            at(level[3], y, x));
      const glm::vec3 rgb = glsl::compositeColour(c, E, td, tf, st.background);
      for (int ch = 0; ch < 3; ++ch)
        out.at<cv::Vec3b>(y, x)[2 - ch] =
            cv::saturate_cast<uchar>(std::clamp(rgb[ch], 0.f, 1.f) * 255.f + 0.5f);
    }
  return out;
}

}  // namespace sf::colour
