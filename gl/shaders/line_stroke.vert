#version 450 core
// Strokes (Cole et al. 2006, §3.2): triangle strips built on the CPU along each visible run.
layout(location = 0) in vec2 aPx;      // px, top-left origin
layout(location = 1) in vec4 aShape;   // across (signed px), half width, cap (px past the end), arc px
layout(location = 2) in vec2 aLook;    // alpha = opacity(E) * v, texture mix (0 strong .. 1 weak)
uniform vec2 uSize;
out vec4 vShape;
out vec2 vLook;
void main() {
  vShape = aShape;
  vLook = aLook;
  gl_Position = vec4(aPx.x / uSize.x * 2.0 - 1.0, 1.0 - aPx.y / uSize.y * 2.0, 0.0, 1.0);
}
