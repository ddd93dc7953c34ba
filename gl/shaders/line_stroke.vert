#version 450 core
// Strokes (Cole et al. 2006, §3.2): triangle strips built on the CPU along each visible run.
layout(location = 0) in vec2 aPx;      // px, top-left origin
layout(location = 1) in vec4 aShape;   // across (signed px), half width, cap (px past the end), arc px
layout(location = 2) in vec2 aLook;    // alpha = opacity(E) * v, texture mix (0 strong .. 1 weak)
uniform vec2 uSize;
uniform vec2 uTexels;    // line texture size: along (one period), across
uniform float uPeriodPx;
out vec4 vShape;
out vec2 vLook;
flat out float vLod;     // the texture's mip level, from texels per pixel along or across, whichever is more
void main() {
  vShape = aShape;
  vLook = aLook;
  // An explicit, whole mip level instead of derivatives per pixel: the texture's scale is known
  // here, and one bilinear level per triangle costs llvmpipe a third of a trilinear fetch.
  vLod = floor(log2(max(max(uTexels.x / uPeriodPx, uTexels.y / (2.0 * max(aShape.y, 0.5))), 1.0)) + 0.5);
  gl_Position = vec4(aPx.x / uSize.x * 2.0 - 1.0, 1.0 - aPx.y / uSize.y * 2.0, 0.0, 1.0);
}
