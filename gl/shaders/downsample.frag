#version 450 core
// Half-resolution copy of the premultiplied colour and coverage-weighted emphasis, a 2×2 box.
in vec2 vUv;
layout(binding = 0) uniform sampler2D uColour;
layout(binding = 1) uniform sampler2D uEmphasis;
layout(location = 0) out vec4 oColour;
layout(location = 1) out vec4 oEmphasis;
void main() {
  oColour = texture(uColour, vUv);      // bilinear at the texel corner = 2×2 box
  oEmphasis = texture(uEmphasis, vUv);
}
