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

// f at world point p / window fragment fragCoord / component. With SF_FOCUS_MODEL defined only
// that model is compiled in (a software rasteriser pays for every untaken branch).

float focusSegment(uint component) { return 1.0 - componentFocus[component]; }
float focusPlane(vec3 p) { return abs(dot(p - uFocusPoint, uViewDir)) / uModelDiameter; }
float focus2D(vec2 fragCoord) {
  vec2 px = vec2(fragCoord.x, uImageHeightPx - fragCoord.y);
  return length(px - uFocusPointPx) / uImageDiameterPx;
}
float focus3D(vec3 p) { return length(p - uFocusPoint) / uModelDiameter; }

float focusValue(vec3 p, vec2 fragCoord, uint component) {
#ifdef SF_FOCUS_MODEL
#if SF_FOCUS_MODEL == SF_FOCUS_SEGMENT
  return focusSegment(component);
#elif SF_FOCUS_MODEL == SF_FOCUS_PLANE
  return focusPlane(p);
#elif SF_FOCUS_MODEL == SF_FOCUS_2D
  return focus2D(fragCoord);
#else
  return focus3D(p);
#endif
#else
  if (uFocusModel == SF_FOCUS_SEGMENT) return focusSegment(component);
  if (uFocusModel == SF_FOCUS_PLANE) return focusPlane(p);
  if (uFocusModel == SF_FOCUS_2D) return focus2D(fragCoord);
  return focus3D(p);
#endif
}

float emphasisOf(float f) {
  float d0 = uEmphasis.x, d1 = uEmphasis.y;
  float T = d1 <= d0 ? (f <= d0 ? 0.0 : 1.0) : clamp((f - d0) / (d1 - d0), 0.0, 1.0);
  return (1.0 - T) * uEmphasis.z + T * uEmphasis.w;
}
