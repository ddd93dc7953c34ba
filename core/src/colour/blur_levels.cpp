#include "sf/colour/blur_levels.h"

#include <algorithm>
#include <cmath>

namespace sf::colour {

BlurLevelPlan planBlurLevels(int imageHeight) {
  BlurLevelPlan plan;
  const float scale = pixelScale(imageHeight);
  auto sigmaFull = [&](int k) {
    return static_cast<float>(k) * kMaxBlurRadiusPx / kBlurLevels * scale * 0.5f;
  };
  // Resolution factor and upsampling of each level.
  for (int k = 1; k <= kBlurLevels; ++k) {
    const float sigma = sigmaFull(k);
    int f = 4;
    while (f > 1 && 0.577f * static_cast<float>(f) > 0.9f * sigma) f /= 2;
    if (k > 1) f = std::max(f, plan.level[k - 1].factor);
    plan.level[k].factor = f;
    plan.level[k].cubic = f > 1 && k == 1;
    plan.level[k].sigmaPx = sigma;
  }
  // The passes, with the variance bookkeeping in full-res px.
  auto missing = [](float want, float have) {
    return std::sqrt(std::max(want * want - have * have, 0.f));
  };
  int srcFactor = 1;
  bool srcIsSharp = true;
  float have = 0.f;
  for (int k = 1; k <= kBlurLevels; ++k) {
    BlurLevel& L = plan.level[k];
    const int f = L.factor;
    while (srcFactor < f) {
      have = std::sqrt(have * have + 0.25f * static_cast<float>(srcFactor * srcFactor));
      srcFactor *= 2;
      srcIsSharp = false;
      ++L.downsamples;
    }
    // Upsampling blur: B-spline sigma 0.577 texels, bilinear (tent) 0.408 texels.
    const float bs = f == 1 ? 0.f : (L.cubic ? 0.577f : 0.408f) * static_cast<float>(f);
    const float pre = std::sqrt(std::max(sigmaFull(k) * sigmaFull(k) - bs * bs, have * have));
    if (pre <= have + 1e-3f && !srcIsSharp) continue;  // nothing left to add
    const float sigmaTexels = missing(pre, have) / static_cast<float>(f);
    if (sigmaTexels < 0.35f && !srcIsSharp) continue;  // the downsample holds (nearly) this blur
    L.sigmaTexels = std::max(sigmaTexels, 0.3f);
    have = std::max(pre, have);
    srcIsSharp = false;
  }
  return plan;
}

TransferCoeffs transferCoeffs(const Transfer& t, float outScale) {
  const glm::vec4 c = glsl::transferCoeffs(t.lo, t.hi, t.atLo, t.atHi, outScale);
  return {c.x, c.y, c.z, c.w};
}

}  // namespace sf::colour
