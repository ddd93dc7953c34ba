#version 450 core
// The scene's polygons. Without defines: position only (the item buffer's polygons). The colour
// pass compiles it per feature set (llvmpipe pays for every untaken branch and every varying):
//   SF_VERTEX_COLOUR   the component colour looked up once per vertex
//   SF_VERTEX_LIGHT    flat shading: the vertices are per triangle with its face normal, so the
//                      whole face's lit colour is computed here (flat) — exact for a planar face
//   SF_SMOOTH          smooth shading: interpolated normals, lit per fragment
//   SF_TEXTURE         diffuse texture coordinates
//   SF_FOCUS_MODEL k   one focus model (emphasis.glsl): only what E needs is interpolated
//   SF_AUX             the auxiliary pass: world position and component for every model
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in uint aComponent;

uniform mat4 uViewProj;

// The colour pass's depth is reused by the line renderer's item buffer: every program that
// draws the scene must produce bit-identical depth.
invariant gl_Position;

#ifdef SF_VERTEX_COLOUR
layout(std430, binding = 0) readonly buffer ComponentColour { vec4 componentColour[]; };
#endif
#ifdef SF_VERTEX_LIGHT
#include "lighting.glsl"
flat out vec3 vLit;
#elif defined(SF_VERTEX_COLOUR)
flat out vec3 vBase;
#endif
#if defined(SF_SMOOTH) || defined(SF_AUX)
out vec3 vNormal;
#endif
#ifdef SF_TEXTURE
out vec2 vUv;
#endif
#if defined(SF_AUX) || defined(SF_SMOOTH)
out vec3 vWorld;
#endif
#ifdef SF_AUX
flat out uint vComponent;
#endif
#ifdef SF_FOCUS_MODEL
#include "emphasis.glsl"
#if SF_FOCUS_MODEL == SF_FOCUS_SEGMENT
flat out float vE;
#elif SF_FOCUS_MODEL == SF_FOCUS_PLANE
out float vPlane;      // signed distance to the focal plane / model diameter (affine: exact)
#elif SF_FOCUS_MODEL == SF_FOCUS_3D
out vec3 vFromFocus;   // (p - focus) / model diameter (affine: exact)
#endif
#endif

void main() {
#ifdef SF_VERTEX_LIGHT
  vLit = componentColour[aComponent].rgb * lightOf(aNormal, aPos);
#elif defined(SF_VERTEX_COLOUR)
  vBase = componentColour[aComponent].rgb;
#endif
#if defined(SF_SMOOTH) || defined(SF_AUX)
  vNormal = aNormal;
#endif
#ifdef SF_TEXTURE
  vUv = aUv;
#endif
#if defined(SF_AUX) || defined(SF_SMOOTH)
  vWorld = aPos;
#endif
#ifdef SF_AUX
  vComponent = aComponent;
#endif
#ifdef SF_FOCUS_MODEL
#if SF_FOCUS_MODEL == SF_FOCUS_SEGMENT
  vE = emphasisOf(focusValue(aPos, vec2(0.0), aComponent));
#elif SF_FOCUS_MODEL == SF_FOCUS_PLANE
  vPlane = dot(aPos - uFocusPoint, uViewDir) / uModelDiameter;
#elif SF_FOCUS_MODEL == SF_FOCUS_3D
  vFromFocus = (aPos - uFocusPoint) / uModelDiameter;
#endif
#endif
  gl_Position = uViewProj * vec4(aPos, 1.0);
}
