#version 450 core
// Item buffer: line paths with their IDs (path index + 1). Each point is moved toward the eye by
// uBias of its distance (a relative view-depth offset, as the CPU rasterizer's depthOffset), so a
// line lying on its own faces wins the depth test against them; its pixel does not move.
layout(location = 0) in vec3 aPos;
layout(location = 1) in uint aId;
uniform mat4 uViewProj;
uniform vec3 uEye;
uniform float uBias;
flat out uint vId;
void main() {
  vId = aId;
  vec3 p = uEye + (aPos - uEye) * (1.0 - uBias);
  gl_Position = uViewProj * vec4(p, 1.0);
}
