#version 450 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in uint aComponent;

uniform mat4 uViewProj;

// The colour pass's depth is reused by the line renderer's item buffer: every program that
// draws the scene must produce bit-identical depth.
invariant gl_Position;

out vec3 vWorld;
out vec3 vNormal;
out vec2 vUv;
flat out uint vComponent;
#ifdef SF_VERTEX_COLOUR
// Per-component lookups once per vertex rather than once per fragment (llvmpipe pays for every
// buffer access in the fragment stage).
layout(std430, binding = 0) readonly buffer ComponentColour { vec4 componentColour[]; };
flat out vec3 vBase;
#endif

void main() {
  vWorld = aPos;
  vNormal = aNormal;
  vUv = aUv;
  vComponent = aComponent;
#ifdef SF_VERTEX_COLOUR
  vBase = componentColour[aComponent].rgb;
#endif
  gl_Position = uViewProj * vec4(aPos, 1.0);
}
