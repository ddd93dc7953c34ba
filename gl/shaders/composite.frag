#version 450 core
// Colour effects (Cole et al. 2006, §3.2), per pixel from E: blur B(E) by blending the two
// nearest of four pre-blurred images, desaturation D(E), fade toward the background F(E); then
// the paper texture and background.
#include "common.glsl"

in vec2 vUv;
layout(binding = 0) uniform sampler2D uLevel0;   // full-res premultiplied colour
layout(binding = 1) uniform sampler2D uLevel1;   // half-res, blurred
layout(binding = 2) uniform sampler2D uLevel2;
layout(binding = 3) uniform sampler2D uLevel3;
layout(binding = 4) uniform sampler2D uEmph0;    // E * coverage, full res
layout(binding = 5) uniform sampler2D uEmph3;    // E * coverage, most blurred
layout(binding = 6) uniform sampler2D uPaper;

uniform vec4 uDesaturation;  // transferFn coefficients: scale, offset, atLo, atHi
uniform vec4 uFade;
uniform vec4 uBlurLevel;     // blur radius / the radius step between levels (0 sharp .. 3)
uniform vec3 uBackground;
uniform float uWeakestE;
uniform float uPaperOpacity;
uniform vec2 uPaperScale;    // uv -> paper tiles
uniform vec2 uTexel;         // 1 / full-res size
// Compiled in permutations (software rasterisers pay for untaken branches):
//   SF_FXAA   anti-alias the sharp level (when the geometry had no MSAA)
//   SF_BLUR   the style blurs: blend the pyramid levels
//   SF_PAPER  multiply in the paper texture
//   SF_CUBIC1..3  level k is stored below full resolution: upsample with a B-spline

layout(location = 0) out vec4 oColour;

// Cubic B-spline upsampling from 4 bilinear fetches (Sigg & Hadwiger, GPU Gems 2, ch. 20):
// bilinear upsampling of the low-resolution levels leaves kinks at texel centres that read as
// blocks and make sharpness non-monotonic between levels.
vec4 textureBSpline(sampler2D tex, vec2 uv) {
  vec2 size = vec2(textureSize(tex, 0));
  vec2 p = uv * size - 0.5;
  vec2 f = fract(p);
  vec2 f2 = f * f, f3 = f2 * f;
  vec2 w0 = (1.0 - 3.0 * f + 3.0 * f2 - f3) / 6.0;
  vec2 w1 = (4.0 - 6.0 * f2 + 3.0 * f3) / 6.0;
  vec2 w2 = (1.0 + 3.0 * f + 3.0 * f2 - 3.0 * f3) / 6.0;
  vec2 w3 = f3 / 6.0;
  vec2 g0 = w0 + w1, g1 = w2 + w3;
  // The two bilinear fetches, in texel units with centres at k + 0.5: texels floor(p) - 1 and
  // floor(p) blended by w1 / g0, texels floor(p) + 1 and floor(p) + 2 by w3 / g1.
  vec2 h0 = (w1 / g0) - 1.0 + (floor(p) + 0.5), h1 = (w3 / g1) + 1.0 + (floor(p) + 0.5);
  h0 /= size;
  h1 /= size;
  return g0.y * (g0.x * texture(tex, vec2(h0.x, h0.y)) + g1.x * texture(tex, vec2(h1.x, h0.y))) +
         g1.y * (g0.x * texture(tex, vec2(h0.x, h1.y)) + g1.x * texture(tex, vec2(h1.x, h1.y)));
}

#ifdef SF_CUBIC1
#define SF_LEVEL1 textureBSpline(uLevel1, vUv)
#else
#define SF_LEVEL1 texture(uLevel1, vUv)
#endif
#ifdef SF_CUBIC2
#define SF_LEVEL2 textureBSpline(uLevel2, vUv)
#else
#define SF_LEVEL2 texture(uLevel2, vUv)
#endif
#ifdef SF_CUBIC3
#define SF_LEVEL3 textureBSpline(uLevel3, vUv)
#else
#define SF_LEVEL3 texture(uLevel3, vUv)
#endif

// FXAA (after Lottes 2009, the 'console' variant): blend along the local edge direction found
// from the luma of the four diagonal neighbours. Runs on the premultiplied sharp image, so
// silhouettes against the paper are smoothed too.
vec4 fxaa(vec2 uv) {
  // The centre and its diagonal neighbours lie on texel centres: unfiltered fetches (clamped at
  // the border, as the sampler's clamp-to-edge would).
  ivec2 p = ivec2(gl_FragCoord.xy), hi = textureSize(uLevel0, 0) - 1;
  vec4 cM = texelFetch(uLevel0, p, 0);
  float lNW = luminance(texelFetch(uLevel0, clamp(p + ivec2(-1, 1), ivec2(0), hi), 0).rgb);
  float lNE = luminance(texelFetch(uLevel0, clamp(p + ivec2(1, 1), ivec2(0), hi), 0).rgb);
  float lSW = luminance(texelFetch(uLevel0, clamp(p + ivec2(-1, -1), ivec2(0), hi), 0).rgb);
  float lSE = luminance(texelFetch(uLevel0, clamp(p + ivec2(1, -1), ivec2(0), hi), 0).rgb);
  float lM = luminance(cM.rgb);
  float lMin = min(lM, min(min(lNW, lNE), min(lSW, lSE)));
  float lMax = max(lM, max(max(lNW, lNE), max(lSW, lSE)));
  if (lMax - lMin < max(0.03, lMax * 0.1)) return cM;
  vec2 dir = vec2(-((lNW + lNE) - (lSW + lSE)), (lNW + lSW) - (lNE + lSE));
  float reduce = max((lNW + lNE + lSW + lSE) * 0.03125, 1.0 / 128.0);
  float rcpMin = 1.0 / (min(abs(dir.x), abs(dir.y)) + reduce);
  dir = clamp(dir * rcpMin, vec2(-8.0), vec2(8.0)) * uTexel;
  vec4 a = 0.5 * (texture(uLevel0, uv + dir * (1.0 / 3.0 - 0.5)) + texture(uLevel0, uv + dir * (2.0 / 3.0 - 0.5)));
  vec4 b = a * 0.5 + 0.25 * (texture(uLevel0, uv - dir * 0.5) + texture(uLevel0, uv + dir * 0.5));
  float lB = luminance(b.rgb);
  return (lB < lMin || lB > lMax) ? a : b;
}

// The maths per pixel is sf/colour/composite_math.h's (through common.glsl), as the CPU
// composite's and the CPU reference's.
void main() {
#ifdef SF_FXAA
  vec4 c0 = fxaa(vUv);
#else
  vec4 c0 = texelFetch(uLevel0, ivec2(gl_FragCoord.xy), 0);
#endif
  float e0 = texelFetch(uEmph0, ivec2(gl_FragCoord.xy), 0).r;
  vec4 e3 = texture(uEmph3, vUv);
  // E: the pixel's own over the emphasis around it (near a blurred edge: the edge's).
  float E = pixelEmphasis(e0, c0.a, emphasisAround(e3.rg, uWeakestE));

#ifdef SF_BLUR
  // Blend the two nearest levels with hat weights. Each level is fetched once, unconditionally:
  // software rasterisers run both sides of a divergent branch, so indexing levels dynamically
  // costs more than reading all three.
  vec4 c = blendLevels(levelWeights(blurLevel(uBlurLevel, E)), c0, SF_LEVEL1, SF_LEVEL2, SF_LEVEL3);
#else
  vec4 c = c0;  // B(E) = 0 everywhere: the sharp level's weight is 1
#endif

  vec3 outRgb = compositeColour(c, E, uDesaturation, uFade, uBackground);
#ifdef SF_PAPER
  float g = texture(uPaper, gl_FragCoord.xy * uPaperScale).r;  // mean ~0.5
  outRgb *= paperFactor(g, uPaperOpacity);
#endif
  oColour = vec4(clamp(outRgb, 0.0, 1.0), 1.0);
}
