#version 450 core
// Priority buffer (Cole et al. 2006, §3.3): one instance per visible segment between two samples,
// drawn lowest priority first. The quad bounds the segment's capsule (radius varying linearly from
// ra to rb); the fragment shader keeps the pixels whose centre lies inside, exactly as the CPU
// reference rasterizer (core/src/lines/id_raster.cpp) decides.
layout(location = 0) in vec4 aSeg;     // a.xy, b.xy in px (x right, y down, top-left origin)
layout(location = 1) in vec2 aRadius;  // ra, rb in px
layout(location = 2) in uint aId;
uniform vec2 uSize;
flat out vec4 vSeg;
flat out vec2 vRadius;
flat out uint vId;
void main() {
  vSeg = aSeg;
  vRadius = aRadius;
  vId = aId;
  vec2 a = aSeg.xy, b = aSeg.zw;
  vec2 d = b - a;
  float len = length(d);
  vec2 t = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 n = vec2(-t.y, t.x);
  // A small margin: pixel centres on the capsule's edge lie strictly inside the quad, so the
  // fragment test (not the rasterizer's edge rule) decides them. Every fragment costs on llvmpipe.
  float r = max(aRadius.x, aRadius.y) + 0.02;
  int c = gl_VertexID;                        // triangle strip corners 0..3
  vec2 p = ((c & 1) == 0 ? a - t * r : b + t * r) + n * ((c & 2) == 0 ? -r : r);
  gl_Position = vec4(p.x / uSize.x * 2.0 - 1.0, 1.0 - p.y / uSize.y * 2.0, 0.0, 1.0);
}
