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

uniform vec4 uDesaturation;  // transfer functions: lo, hi, atLo, atHi
uniform vec4 uFade;
uniform vec4 uBlur;          // outputs in px at 720 lines
uniform float uLevelRadiusPx;  // radius step between levels, px at 720 lines
uniform vec3 uBackground;
uniform float uWeakestE;
uniform float uPaperOpacity;
uniform vec2 uPaperScale;    // uv -> paper tiles
uniform int uHasPaper;

layout(location = 0) out vec4 oColour;

vec4 level(int i) {
  if (i <= 0) return texture(uLevel0, vUv);
  if (i == 1) return texture(uLevel1, vUv);
  if (i == 2) return texture(uLevel2, vUv);
  return texture(uLevel3, vUv);
}

void main() {
  vec4 c0 = texture(uLevel0, vUv);
  float e0 = texture(uEmph0, vUv).r;
  vec4 e3 = texture(uEmph3, vUv);
  float Ebg = e3.g > 0.01 ? e3.r / e3.g : uWeakestE;  // near a blurred edge: its emphasis
  float E = c0.a > 0.002 ? mix(Ebg, e0 / c0.a, c0.a) : Ebg;

  float radius = transferFn(uBlur, E);
  float t = clamp(radius / uLevelRadiusPx, 0.0, 3.0);
  int i = int(floor(t));
  vec4 c = i >= 3 ? level(3) : mix(level(i), level(i + 1), t - float(i));

  vec3 rgb = c.a > 1e-4 ? c.rgb / c.a : uBackground;
  rgb = mix(rgb, vec3(luminance(rgb)), transferFn(uDesaturation, E));
  rgb = mix(rgb, uBackground, transferFn(uFade, E));
  vec3 outRgb = mix(uBackground, rgb, clamp(c.a, 0.0, 1.0));
  if (uHasPaper != 0) {
    float g = texture(uPaper, gl_FragCoord.xy * uPaperScale).r;  // mean ~0.5
    outRgb *= mix(1.0, 0.82 + 0.36 * g, uPaperOpacity);
  }
  oColour = vec4(clamp(outRgb, 0.0, 1.0), 1.0);
}
