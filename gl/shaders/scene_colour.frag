#version 450 core
// Colour pass (Cole et al. 2006, §3.2): the model's colour under a key light + ambient, and the
// per-pixel emphasis E computed in the same pass (pixel-accurate, as the paper recommends).
// Feature sets as in scene.vert; SF_AUX also writes world position and component id, and then
// lights per fragment (dFdx of the position for flat faces) and evaluates any focus model.
#include "common.glsl"
#include "emphasis.glsl"

#ifdef SF_VERTEX_LIGHT
flat in vec3 vLit;
#else
#include "lighting.glsl"
flat in vec3 vBase;
#endif
#if defined(SF_SMOOTH) || defined(SF_AUX)
in vec3 vNormal;
in vec3 vWorld;
#endif
#ifdef SF_TEXTURE
in vec2 vUv;
layout(binding = 0) uniform sampler2D uTexture;
#endif
#ifdef SF_AUX
flat in uint vComponent;
uniform int uFlat;
#else
#if SF_FOCUS_MODEL == SF_FOCUS_SEGMENT
flat in float vE;
#elif SF_FOCUS_MODEL == SF_FOCUS_PLANE
in float vPlane;
#elif SF_FOCUS_MODEL == SF_FOCUS_3D
in vec3 vFromFocus;
#endif
#endif

layout(location = 0) out vec4 oColour;     // lit colour, alpha 1 (background clears to 0)
layout(location = 1) out vec4 oEmphasis;   // E in r (premultiplied by coverage after resolve)
#ifdef SF_AUX
layout(location = 2) out vec4 oPosition;   // world position
layout(location = 3) out uint oId;         // component + 1
#endif

void main() {
#ifdef SF_VERTEX_LIGHT
  vec3 lit = vLit;
#elif defined(SF_AUX)
  vec3 n = uFlat != 0 ? normalize(cross(dFdx(vWorld), dFdy(vWorld))) : normalize(vNormal);
  vec3 lit = vBase * lightOf(n, vWorld);
#else
  vec3 lit = vBase * lightOf(normalize(vNormal), vWorld);
#endif
#ifdef SF_TEXTURE
  lit *= texture(uTexture, vUv).rgb;
#endif
  oColour = vec4(clamp(lit, 0.0, 1.0), 1.0);
#ifdef SF_AUX
  float E = emphasisOf(focusValue(vWorld, gl_FragCoord.xy, vComponent));
  oPosition = vec4(vWorld, 1.0);
  oId = vComponent + 1u;
#else
#if SF_FOCUS_MODEL == SF_FOCUS_SEGMENT
  float E = vE;
#elif SF_FOCUS_MODEL == SF_FOCUS_PLANE
  float E = emphasisOf(abs(vPlane));
#elif SF_FOCUS_MODEL == SF_FOCUS_3D
  float E = emphasisOf(length(vFromFocus));
#else
  float E = emphasisOf(focus2D(gl_FragCoord.xy));
#endif
#endif
  oEmphasis = vec4(E, 1.0, 0.0, 0.0);  // (E, coverage): resolves to (E * cov, cov)
}
