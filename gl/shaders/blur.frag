#version 450 core
// Separable Gaussian (one direction per pass) of premultiplied colour and emphasis.
// Cole et al. 2006, §3.2: blur by blending pre-blurred copies of the image.
in vec2 vUv;
layout(binding = 0) uniform sampler2D uColour;
layout(binding = 1) uniform sampler2D uEmphasis;
uniform vec2 uDirection;  // one texel step, in uv
uniform float uSigma;     // in texels of this level
layout(location = 0) out vec4 oColour;
layout(location = 1) out vec4 oEmphasis;
void main() {
  int radius = int(ceil(3.0 * uSigma));
  float inv = 1.0 / (2.0 * uSigma * uSigma);
  vec4 c = texture(uColour, vUv);
  vec4 e = texture(uEmphasis, vUv);
  float wsum = 1.0;
  // Pairs of taps merged into one bilinear fetch halve the texture reads.
  for (int i = 1; i <= radius; i += 2) {
    float w0 = exp(-float(i * i) * inv);
    float w1 = i + 1 <= radius ? exp(-float((i + 1) * (i + 1)) * inv) : 0.0;
    float w = w0 + w1;
    float off = float(i) + w1 / w;
    vec2 d = uDirection * off;
    c += w * (texture(uColour, vUv + d) + texture(uColour, vUv - d));
    e += w * (texture(uEmphasis, vUv + d) + texture(uEmphasis, vUv - d));
    wsum += 2.0 * w;
  }
  oColour = c / wsum;
  oEmphasis = e / wsum;
}
