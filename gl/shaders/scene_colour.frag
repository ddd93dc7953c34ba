#version 450 core
// Colour pass (Cole et al. 2006, §3.2): the model's colour under a key light + ambient, and the
// per-pixel emphasis E computed in the same pass (pixel-accurate, as the paper recommends).
#include "common.glsl"
#include "emphasis.glsl"

in vec3 vWorld;
in vec3 vNormal;
in vec2 vUv;
flat in uint vComponent;

uniform vec3 uEye;
uniform vec3 uLightDir;    // towards the light, world space
uniform float uAmbient;
uniform float uKey;
uniform int uFlat;
uniform int uHasTexture;
uniform int uQuantize;
layout(binding = 0) uniform sampler2D uTexture;
flat in vec3 vBase;  // the component's colour, looked up once per vertex (scene.vert, SF_VERTEX_COLOUR)

layout(location = 0) out vec4 oColour;     // lit colour, alpha 1 (background clears to 0)
layout(location = 1) out vec4 oEmphasis;   // E in r (premultiplied by coverage after resolve)
layout(location = 2) out vec4 oPosition;   // world position (1-sample auxiliary pass only)
layout(location = 3) out uint oId;         // component + 1 (1-sample auxiliary pass only)

void main() {
  vec3 n = uFlat != 0 ? normalize(cross(dFdx(vWorld), dFdy(vWorld))) : normalize(vNormal);
  vec3 toEye = normalize(uEye - vWorld);
  if (dot(n, toEye) < 0.0) n = -n;  // two-sided: CAD exports flip faces freely
  float diffuse = max(dot(n, uLightDir), 0.0);
  // A soft sky term keeps faces turned from the key light readable.
  float sky = 0.5 + 0.5 * n.y;
  float light = uAmbient * mix(0.75, 1.0, sky) + uKey * diffuse;
  if (uQuantize > 0) light = (floor(light * float(uQuantize)) + 0.5) / float(uQuantize);
  vec3 base = vBase;
  if (uHasTexture != 0) base *= texture(uTexture, vUv).rgb;
  oColour = vec4(clamp(base * light, 0.0, 1.0), 1.0);
  float E = emphasisOf(focusValue(vWorld, gl_FragCoord.xy, vComponent));
  oEmphasis = vec4(E, 1.0, 0.0, 0.0);  // (E, coverage): resolves to (E * cov, cov)
  oPosition = vec4(vWorld, 1.0);
  oId = vComponent + 1u;
}
