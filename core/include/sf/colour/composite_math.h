// Cole et al. 2006, §3.2: the colour pass's composite maths per pixel, one text compiled by all
// three composites — the GLSL one (gl/shaders/composite.frag, through common.glsl), the CPU
// production one (core/src/colour/composite_pixel.cpp) and the CPU reference
// (core/src/colour/colour_effects.cpp): E from the sharp and the most blurred emphasis, B(E) as a
// position in the blur pyramid and the hat weights of its levels, un-premultiply, desaturation
// D(E) toward luminance, fade F(E) toward the background, the background by coverage, the paper
// multiply, and the transfer functions with their coefficients.
//
// The subset GLSL 4.50 and C++ with glm share: the types float, vec2, vec3, vec4 (constructors,
// .x .y .z .w, arithmetic), the built-ins abs, clamp, dot, max, min, the ?: operator, float
// literals with an f suffix (a bare 0.5 is a double in C++), plain value parameters. No swizzles
// (glm has none by default), no `const` locals (GLSL wants constant initialisers), no built-in
// mix: glm's is x (1 - a) + y a, the CPU's loops x + (y - x) a; every blend here is written out.
// Each function opens with SF_CM (inline in C++, nothing in GLSL); the C++ part is
// #ifdef __cplusplus. gl/src/shader.cpp expands #include "..." as it embeds the shaders
// (gl/sources.cmake lists this file with them), so this file includes nothing with quotes.
#ifndef SF_COLOUR_COMPOSITE_MATH_H
#define SF_COLOUR_COMPOSITE_MATH_H

#ifdef __cplusplus
#include <glm/glm.hpp>
#define SF_CM inline
namespace sf::colour::glsl {
using glm::abs;
using glm::clamp;
using glm::dot;
using glm::max;
using glm::min;
using glm::vec2;
using glm::vec3;
using glm::vec4;
#else
#define SF_CM
#endif

// Luminance of linear RGB (Rec. 709 weights).
SF_CM float luminance(vec3 c) { return dot(c, vec3(0.2126f, 0.7152f, 0.0722f)); }

// A four-parameter transfer function of emphasis E (sf::Transfer: atLo for E <= lo, atHi for
// E >= hi, linear between) prepared as t = (scale, offset, atLo, atHi): one multiply-add and a
// clamp per pixel, no branch or division.
SF_CM float transferFn(vec4 t, float E) {
  return t.z + clamp(E * t.x + t.y, 0.f, 1.f) * (t.w - t.z);
}
// transferFn's t for (lo, hi, atLo, atHi), the outputs multiplied by outScale; lo >= hi is a step
// at hi (sf::Transfer's rule), the ramp below hi 1e-5 wide. Computed once per frame on the CPU
// (sf/colour/blur_levels.h: transferCoeffs) and passed to the shader as uniforms.
SF_CM vec4 transferCoeffs(float lo, float hi, float atLo, float atHi, float outScale) {
  float scale = hi > lo ? 1.f / (hi - lo) : 1e5f;
  float offset = hi > lo ? -lo * scale : 1.f - hi * scale;
  return vec4(scale, offset, atLo * outScale, atHi * outScale);
}

// The emphasis around a pixel, from the most blurred level's (E * coverage, coverage): near a
// (blurred) edge of the model its E, away from the model the weakest emphasis.
SF_CM float emphasisAround(vec2 blurredEmphasis, float weakest) {
  return blurredEmphasis.y > 0.01f ? blurredEmphasis.x / max(blurredEmphasis.y, 0.01f) : weakest;
}
// E at a pixel of coverage cov: its own E (E * coverage / coverage) over the emphasis around it.
SF_CM float pixelEmphasis(float eTimesCoverage, float cov, float around) {
  return cov > 0.002f ? around + (eTimesCoverage / max(cov, 0.002f) - around) * cov : around;
}

// B(E) as a position in the blur pyramid, 0 (sharp) .. 3 (the most blurred of kBlurLevels = 3),
// from the blur's t with outScale kBlurLevels / kMaxBlurRadiusPx (blurLevelCoeffs).
SF_CM float blurLevel(vec4 t, float E) { return clamp(transferFn(t, E), 0.f, 3.f); }
// The hat weights of the sharp level and the three blurred ones at position p: the two levels
// around p blend linearly.
SF_CM vec4 levelWeights(float p) {
  return max(vec4(1.f) - abs(vec4(p) - vec4(0.f, 1.f, 2.f, 3.f)), vec4(0.f));
}
// The premultiplied levels blended with the weights w (the sums in this order).
SF_CM vec4 blendLevels(vec4 w, vec4 c0, vec4 c1, vec4 c2, vec4 c3) {
  return w.x * c0 + w.y * c1 + w.z * c2 + w.w * c3;
}

// The colour of premultiplied c; the background where (almost) nothing covers the pixel.
SF_CM vec3 unpremultiply(vec4 c, vec3 background) {
  return c.w > 1e-4f ? vec3(c) * (1.f / max(c.w, 1e-4f)) : background;
}
// Desaturation toward luminance by d = D(E).
SF_CM vec3 desaturate(vec3 rgb, float d) { return rgb + (vec3(luminance(rgb)) - rgb) * d; }
// The fade toward the background by f = F(E).
SF_CM vec3 fadeToward(vec3 rgb, vec3 background, float f) { return rgb + (background - rgb) * f; }
// The colour over the background by coverage.
SF_CM vec3 overBackground(vec3 rgb, vec3 background, float coverage) {
  return background + (rgb - background) * clamp(coverage, 0.f, 1.f);
}
// The composite of the blended premultiplied colour c at emphasis E: un-premultiply, D(E), F(E),
// the background by coverage; desat, fade: transferFn's t of D and F.
SF_CM vec3 compositeColour(vec4 c, float E, vec4 desat, vec4 fade, vec3 background) {
  vec3 rgb = unpremultiply(c, background);
  rgb = desaturate(rgb, transferFn(desat, E));
  rgb = fadeToward(rgb, background, transferFn(fade, E));
  return overBackground(rgb, background, c.w);
}

// The paper's multiplier from its grain (in [0, 1], mean about 0.5) at an opacity.
SF_CM float paperFactor(float grain, float opacity) {
  return 1.f + (0.82f + 0.36f * grain - 1.f) * opacity;
}

#ifdef __cplusplus
}  // namespace sf::colour::glsl
#endif
#undef SF_CM

#endif  // SF_COLOUR_COMPOSITE_MATH_H
