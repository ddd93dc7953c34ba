#include "sf/colour/colour_effects.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "sf/base/pixel_scale.h"

namespace sf::colour {

namespace {
float luminance(const cv::Vec4f& c) { return 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2]; }
}  // namespace

cv::Mat applyColourEffects(const ColourLayers& in, const style::Style& st) {
  const int W = in.premultiplied.cols, H = in.premultiplied.rows;
  const float scale = pixelScale(H);
  const bool blurs = st.blur.atLo > 0.f || st.blur.atHi > 0.f;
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
  const float weakest = std::min(st.e0, st.e1);
  const float step = kMaxBlurRadiusPx / kBlurLevels * scale;
  cv::Mat out(H, W, CV_8UC3);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      cv::Vec4f c0 = level[0].at<cv::Vec4f>(y, x);
      float e0 = in.emphasisTimesCoverage.at<float>(y, x);
      float c3 = cov3.at<float>(y, x);
      float Ebg = c3 > 0.01f ? emph3.at<float>(y, x) / c3 : weakest;
      float E = c0[3] > 0.002f ? Ebg + (e0 / c0[3] - Ebg) * c0[3] : Ebg;
      float t = std::clamp(st.blur(E) * scale / step, 0.f, 3.f);
      int i = static_cast<int>(std::floor(t));
      cv::Vec4f c = i >= 3 ? level[3].at<cv::Vec4f>(y, x)
                           : level[i].at<cv::Vec4f>(y, x) * (1.f - (t - static_cast<float>(i))) +
                                 level[i + 1].at<cv::Vec4f>(y, x) * (t - static_cast<float>(i));
      cv::Vec3f rgb = c[3] > 1e-4f ? cv::Vec3f(c[0] / c[3], c[1] / c[3], c[2] / c[3])
                                   : cv::Vec3f(st.background.r, st.background.g, st.background.b);
      float l = luminance(cv::Vec4f(rgb[0], rgb[1], rgb[2], 0.f));
      float d = st.desaturation(E), f = st.fade(E);
      cv::Vec3f bg(st.background.r, st.background.g, st.background.b);
      for (int ch = 0; ch < 3; ++ch) {
        float v = rgb[ch] + (l - rgb[ch]) * d;
        v = v + (bg[ch] - v) * f;
        float a = std::clamp(c[3], 0.f, 1.f);
        v = bg[ch] + (v - bg[ch]) * a;
        out.at<cv::Vec3b>(y, x)[2 - ch] = cv::saturate_cast<uchar>(std::clamp(v, 0.f, 1.f) * 255.f + 0.5f);
      }
    }
  return out;
}

}  // namespace sf::colour
