// Cole et al. 2006, §3.2: the per-pixel composite on the CPU — composite.frag's main() after the
// level fetches, one row of planes at a time: E from the sharp and the most blurred emphasis, the
// hat-weighted blend of the levels by B(E), un-premultiply, desaturation D(E), fade F(E), the
// background, the paper, 8 bits with GL's rounding, interleaved as BGR.
#include <algorithm>
#include <cmath>

#include <opencv2/core/hal/intrin.hpp>

#include "composite_kernels.h"

namespace sf::colour::kernels {

namespace {

// The sharp row as 4 planes in [0, 1].
SF_SIMD_CLONES void sharpPlanes(const u8* __restrict p, int W, float* __restrict c0) {
  for (int x = 0; x < W; ++x) {
    c0[x] = static_cast<float>(p[4 * x]) * kU8ToFloat;
    c0[x + W] = static_cast<float>(p[4 * x + 1]) * kU8ToFloat;
    c0[x + 2 * W] = static_cast<float>(p[4 * x + 2]) * kU8ToFloat;
    c0[x + 3 * W] = static_cast<float>(p[4 * x + 3]) * kU8ToFloat;
  }
}

// composite.frag's main() after the level fetches, for one row of planes: E, the level blend,
// un-premultiply, desaturation, fade, background, paper, 8 bits.
template <bool Blurs, bool Paper>
SF_KERNEL void shadeRow(int W, const ShadeParams& P, const float* __restrict c0,
                        const float* __restrict L1, const float* __restrict L2,
                        const float* __restrict L3, const float* __restrict e3,
                        const float* __restrict e0, const float* __restrict paper,
                        u8* __restrict outB, u8* __restrict outG, u8* __restrict outR) {
  const std::size_t n = sz(W);
  const float* c0r = c0;
  const float* c0g = c0 + n;
  const float* c0b = c0 + 2 * n;
  const float* c0a = c0 + 3 * n;
  const float* e3r = e3;
  const float* e3g = e3 + n;
  const float bgR = P.bg[0], bgG = P.bg[1], bgB = P.bg[2], weakest = P.weakest,
              opacity = P.paperOpacity;
  const TransferCoeffs tb = P.blur, td = P.desat, tf = P.fade;
  for (int x = 0; x < W; ++x) {
    const float a0 = c0a[x];
    const float er = e3r[x], eg = e3g[x];
    const float Ebg = eg > 0.01f ? er / std::max(eg, 0.01f) : weakest;
    const float own = e0[x] / std::max(a0, 0.002f);
    const float E = a0 > 0.002f ? Ebg + (own - Ebg) * a0 : Ebg;
    float cr = c0r[x], cg = c0g[x], cb = c0b[x], ca = a0;
    if constexpr (Blurs) {
      const float t = std::min(std::max(evalTransfer(tb, E), 0.f), 3.f);
      const float w0 = std::max(1.f - std::abs(t), 0.f);
      const float w1 = std::max(1.f - std::abs(t - 1.f), 0.f);
      const float w2 = std::max(1.f - std::abs(t - 2.f), 0.f);
      const float w3 = std::max(1.f - std::abs(t - 3.f), 0.f);
      cr = w0 * cr + w1 * L1[x] + w2 * L2[x] + w3 * L3[x];
      cg = w0 * cg + w1 * L1[x + n] + w2 * L2[x + n] + w3 * L3[x + n];
      cb = w0 * cb + w1 * L1[x + 2 * n] + w2 * L2[x + 2 * n] + w3 * L3[x + 2 * n];
      ca = w0 * ca + w1 * L1[x + 3 * n] + w2 * L2[x + 3 * n] + w3 * L3[x + 3 * n];
    }
    const bool covered = ca > 1e-4f;
    const float inv = 1.f / std::max(ca, 1e-4f);
    float r = covered ? cr * inv : bgR;
    float g = covered ? cg * inv : bgG;
    float b = covered ? cb * inv : bgB;
    const float l = luminance(r, g, b);
    const float d = evalTransfer(td, E);
    r += (l - r) * d;
    g += (l - g) * d;
    b += (l - b) * d;
    const float f = evalTransfer(tf, E);
    r += (bgR - r) * f;
    g += (bgG - g) * f;
    b += (bgB - b) * f;
    const float a = std::min(std::max(ca, 0.f), 1.f);
    r = bgR + (r - bgR) * a;
    g = bgG + (g - bgG) * a;
    b = bgB + (b - bgB) * a;
    if constexpr (Paper) {
      const float k = 1.f + opacity * ((0.82f + 0.36f * paper[x]) - 1.f);
      r *= k;
      g *= k;
      b *= k;
    }
    outR[x] = toU8(std::min(std::max(r, 0.f), 1.f) * 255.f);
    outG[x] = toU8(std::min(std::max(g, 0.f), 1.f) * 255.f);
    outB[x] = toU8(std::min(std::max(b, 0.f), 1.f) * 255.f);
  }
}

#define SF_SHADE_ROW_ARGS                                                                 \
  int W, const ShadeParams &P, const float *__restrict c0, const float *__restrict L1,    \
      const float *__restrict L2, const float *__restrict L3, const float *__restrict e3, \
      const float *__restrict e0, const float *__restrict paper, u8 *__restrict outB,     \
      u8 *__restrict outG, u8 *__restrict outR
#define SF_SHADE_ROW_PASS W, P, c0, L1, L2, L3, e3, e0, paper, outB, outG, outR
SF_SIMD_CLONES void shadeBlurPaper(SF_SHADE_ROW_ARGS) { shadeRow<true, true>(SF_SHADE_ROW_PASS); }
SF_SIMD_CLONES void shadeBlur(SF_SHADE_ROW_ARGS) { shadeRow<true, false>(SF_SHADE_ROW_PASS); }
SF_SIMD_CLONES void shadePaper(SF_SHADE_ROW_ARGS) { shadeRow<false, true>(SF_SHADE_ROW_PASS); }
SF_SIMD_CLONES void shadePlain(SF_SHADE_ROW_ARGS) { shadeRow<false, false>(SF_SHADE_ROW_PASS); }
#undef SF_SHADE_ROW_ARGS
#undef SF_SHADE_ROW_PASS

void interleaveBGR(const u8* b, const u8* g, const u8* r, int n, u8* out) {
  int x = 0;
#if CV_SIMD128
  for (; x + 16 <= n; x += 16)
    cv::v_store_interleave(out + 3 * x, cv::v_load(b + x), cv::v_load(g + x), cv::v_load(r + x));
#endif
  for (; x < n; ++x) {
    out[3 * x] = b[x];
    out[3 * x + 1] = g[x];
    out[3 * x + 2] = r[x];
  }
}

}  // namespace

void sharpRowPlanes(const u8* rgba, int W, float* c0) { sharpPlanes(rgba, W, c0); }

void compositeRow(int W, const ShadeParams& P, bool blurs, const float* c0,
                  const float* const L[kBlurLevels + 1], const float* e3, const float* e0,
                  const float* paper, u8* planes, u8* out) {
  const std::size_t n = sz(W);
  u8* pb = planes;
  u8* pgn = planes + n;
  u8* pr = planes + 2 * n;
  if (blurs) {
    if (paper)
      shadeBlurPaper(W, P, c0, L[1], L[2], L[3], e3, e0, paper, pb, pgn, pr);
    else
      shadeBlur(W, P, c0, L[1], L[2], L[3], e3, e0, paper, pb, pgn, pr);
  } else {
    if (paper)
      shadePaper(W, P, c0, nullptr, nullptr, nullptr, e3, e0, paper, pb, pgn, pr);
    else
      shadePlain(W, P, c0, nullptr, nullptr, nullptr, e3, e0, paper, pb, pgn, pr);
  }
  interleaveBGR(pb, pgn, pr, W, out);
}

}  // namespace sf::colour::kernels
