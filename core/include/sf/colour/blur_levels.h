// Cole et al. 2006, §3.2: the blur pyramid of the colour pass — three Gaussian-blurred copies of
// the premultiplied sharp image (and of its E * coverage), blended per pixel by B(E). This is the
// one plan of that pyramid, shared by the GL pass (gl/src/backend_gl.cpp) and its CPU twin
// (sf/colour/colour_composite.h), so that both build the same levels:
//   - level k (1..3) has sigma k * 8/3 / 2 px at 720 lines (radius k * 8/3, sigma = radius / 2);
//   - it is stored at the coarsest resolution factor f in {1, 2, 4} whose upsampling blur (a cubic
//     B-spline: sigma 0.577 texels) stays below 0.9 sigma, never finer than the level before;
//     only level 1 below full resolution is upsampled with the B-spline, the others bilinearly;
//   - variance bookkeeping in full-res px: each 2x2 box downsample at factor f adds f/4 (half a
//     source texel); the upsample adds 0.577 f (B-spline) or 0.408 f (bilinear); a level blurs
//     its source by the missing variance only, and reads its source as is when that is < 0.35
//     texels (the downsample already holds the blur).
// All of it depends only on the image height.
#pragma once

#include <glm/glm.hpp>

#include "sf/base/params.h"
#include "sf/base/pixel_scale.h"
#include "sf/colour/colour_effects.h"  // kMaxBlurRadiusPx, kBlurLevels
#include "sf/colour/composite_math.h"

namespace sf::colour {

static_assert(kBlurLevels == 3, "composite_math.h's blurLevel and levelWeights hold 3 blurred levels");

// Pixel-sized style parameters (blur radius, paper grain) are defined at kReferenceHeightPx lines
// (sf/base/pixel_scale.h).

struct BlurLevel {
  int factor = 1;      // stored at ceil(W / factor) x ceil(H / factor); 1, 2 or 4
  bool cubic = false;  // the composite upsamples it with a cubic B-spline (else bilinearly)
  // Before this level, the running source (the sharp image, then the last level or downsample)
  // is downsampled 2x (2x2 box) this many times, into the downsample target at each factor.
  int downsamples = 0;
  // > 0: a separable Gaussian of this sigma (in texels of this level; blur.frag's uSigma) turns
  // the running source into this level's own target, which becomes the running source.
  // 0: the level is the running source as it stands (a downsample or the previous level).
  float sigmaTexels = 0.f;
  float sigmaPx = 0.f;  // the level's target sigma in full-resolution px (for information)
};

struct BlurLevelPlan {
  BlurLevel level[kBlurLevels + 1];  // [0]: the sharp image (factor 1, no passes)
};

BlurLevelPlan planBlurLevels(int imageHeight);

// The style blurs at all (else the composite reads only the sharp level).
inline bool styleBlurs(const Transfer& blur) { return blur.atLo > 0.f || blur.atHi > 0.f; }

// A transfer function as sf/colour/composite_math.h's transferFn takes it (the GL composite's
// uniforms): t = (scale, offset, atLo, atHi), value = atLo + clamp(E * scale + offset, 0, 1) *
// (atHi - atLo), the outputs multiplied by outScale. lo >= hi is a step at hi (Transfer's rule);
// the ramp below hi is 1e-5 wide.
struct TransferCoeffs {
  float scale = 0.f, offset = 0.f, atLo = 0.f, atHi = 0.f;
  glm::vec4 vec() const { return {scale, offset, atLo, atHi}; }
};
TransferCoeffs transferCoeffs(const Transfer& t, float outScale = 1.f);
inline float evalTransfer(const TransferCoeffs& c, float E) { return glsl::transferFn(c.vec(), E); }
// B(E) as a position in the pyramid (0 sharp .. kBlurLevels): radius / the radius step.
inline TransferCoeffs blurLevelCoeffs(const Transfer& blur) {
  return transferCoeffs(blur, static_cast<float>(kBlurLevels) / kMaxBlurRadiusPx);
}

// The paper texture's tile size in px (a 512-texel tile at paperScale 1 and 720 lines).
inline float paperTilePx(int imageHeight, float paperScale) {
  return 512.f * paperScale * (pixelScale(imageHeight));
}

}  // namespace sf::colour
