#version 450 core
// Anti-aliased stroke coverage x opacity x texture. Texture coordinates: s along the stroke from
// its screen arc length (fixed to the line, so a still line's texture does not slide), t across.
// The layer is one channel of ink coverage blended with MAX: crossings and the inside of tight
// joins do not darken twice, and the colour is applied when compositing.
in vec4 vShape;
in vec2 vLook;
flat in float vLod;
uniform sampler2DArray uTextures;
uniform float uLayerStrong;
uniform float uLayerWeak;
uniform float uPeriodPx;
layout(location = 0) out vec4 oCoverage;
void main() {
  float across = vShape.x, hw = vShape.y, cap = vShape.z, arc = vShape.w;
  float hwc = max(hw, 0.5);
  float dist = length(vec2(max(cap, 0.0), across));
  float cov = clamp(hwc + 0.5 - dist, 0.0, 1.0) * min(2.0 * hw, 1.0);
  if (cov <= 0.0) discard;
  vec2 st = vec2(arc / uPeriodPx, clamp(across / hwc * 0.5 + 0.5, 0.0, 1.0));
  float ts = textureLod(uTextures, vec3(st, uLayerStrong), vLod).r;
  float tw = textureLod(uTextures, vec3(st, uLayerWeak), vLod).r;
  float a = cov * vLook.x * mix(ts, tw, clamp(vLook.y, 0.0, 1.0));
  oCoverage = vec4(a, 0.0, 0.0, a);
}
