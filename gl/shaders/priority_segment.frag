#version 450 core
flat in vec4 vSeg;
flat in vec2 vRadius;
flat in uint vId;
uniform vec2 uSize;
layout(location = 0) out uint oId;
void main() {
  vec2 c = vec2(gl_FragCoord.x, uSize.y - gl_FragCoord.y);  // pixel centre, top-left origin
  vec2 a = vSeg.xy, d = vSeg.zw - vSeg.xy;
  float dd = dot(d, d);
  float t = dd > 0.0 ? clamp(dot(c - a, d) / dd, 0.0, 1.0) : 0.0;
  vec2 q = a + d * t - c;
  float rr = vRadius.x + (vRadius.y - vRadius.x) * t;
  if (dot(q, q) > rr * rr) discard;
  oId = vId;
}
