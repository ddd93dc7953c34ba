// Cole et al. 2006, §3.2: the paper grain the CPU composite multiplies in — composite.frag's
// texture(uPaper, gl_FragCoord.xy * uPaperScale) per pixel: the tileable texture of
// sf/colour/paper.h as an R8 texture with GL_REPEAT and GL_LINEAR, read with llvmpipe's unorm8
// bilinear with the texel indices wrapped. GL row j is row h - 1 - j here; the texture's row r is
// its image row r (uploaded as is).
#include <cmath>
#include <vector>

#include "composite_kernels.h"

namespace sf::colour::kernels {

namespace {

Fixed8Tap wrapTap(float uv, int size) {
  const int fx = static_cast<int>(std::lrint((uv * static_cast<float>(size) - 0.5f) * 256.f));
  const int i = fx >> 8;
  auto wrap = [size](int k) { return ((k % size) + size) % size; };
  return Fixed8Tap{wrap(i), wrap(i + 1), fx & 255};
}

}  // namespace

PaperGrain::PaperGrain(const cv::Mat& texture, int w, int h, float inv)
    : tex_(texture), h_(h), inv_(inv), cx_(sz(w)) {
  const int tw = tex_.cols;
  for (int x = 0; x < w; ++x) cx_[sz(x)] = wrapTap((static_cast<float>(x) + 0.5f) * inv_, tw);
}

void PaperGrain::row(int y, float* o) const {
  const Fixed8Tap ty = wrapTap((static_cast<float>(h_ - 1 - y) + 0.5f) * inv_, tex_.rows);
  const u8* t0 = tex_.ptr<u8>(ty.i0);
  const u8* t1 = tex_.ptr<u8>(ty.i1);
  const int w = static_cast<int>(cx_.size());
  for (int x = 0; x < w; ++x) {
    const Fixed8Tap& t = cx_[sz(x)];
    const int h0 = lerp8(t0[t.i0], t0[t.i1], t.f), h1 = lerp8(t1[t.i0], t1[t.i1], t.f);
    o[x] = static_cast<float>(lerp8(h0, h1, ty.f)) * kU8ToFloat;
  }
}

}  // namespace sf::colour::kernels
