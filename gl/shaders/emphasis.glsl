// Cole et al. 2006, §3.1: focus models and emphasis — the GLSL twin of core/src/focus/focus.cpp.
// E = (1 - T) e0 + T e1 with T = clamp((f - d0) / (d1 - d0)): e0 at the focus (the paper's
// printed formula swaps e0 and e1; see docs/focus.md).
#define SF_FOCUS_SEGMENT 0
#define SF_FOCUS_PLANE 1
#define SF_FOCUS_2D 2
#define SF_FOCUS_3D 3

uniform int uFocusModel;
uniform vec3 uFocusPoint;
uniform vec2 uFocusPointPx;   // top-left origin
uniform vec3 uViewDir;
uniform float uModelDiameter;
uniform float uImageDiameterPx;
uniform float uImageHeightPx;
uniform vec4 uEmphasis;       // d0, d1, e0, e1

layout(std430, binding = 1) readonly buffer ComponentFocus { float componentFocus[]; };

float focusValue(vec3 p, vec2 fragCoord, uint component) {
  if (uFocusModel == SF_FOCUS_SEGMENT) return 1.0 - componentFocus[component];
  if (uFocusModel == SF_FOCUS_PLANE) return abs(dot(p - uFocusPoint, uViewDir)) / uModelDiameter;
  if (uFocusModel == SF_FOCUS_2D) {
    vec2 px = vec2(fragCoord.x, uImageHeightPx - fragCoord.y);
    return length(px - uFocusPointPx) / uImageDiameterPx;
  }
  return length(p - uFocusPoint) / uModelDiameter;
}

float emphasisOf(float f) {
  float d0 = uEmphasis.x, d1 = uEmphasis.y;
  float T = d1 <= d0 ? (f <= d0 ? 0.0 : 1.0) : clamp((f - d0) / (d1 - d0), 0.0, 1.0);
  return (1.0 - T) * uEmphasis.z + T * uEmphasis.w;
}
