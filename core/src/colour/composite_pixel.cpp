// Cole et al. 2006, §3.2: the per-pixel composite on the CPU — composite.frag's main() after the
// level fetches, one row of planes at a time: E from the sharp and the most blurred emphasis, the
// hat-weighted blend of the levels by B(E), un-premultiply, desaturation D(E), fade F(E), the
// background, the paper, 8 bits with GL's rounding, interleaved as BGR.
#include <algorithm>
#include <cmath>

#include <opencv2/core/hal/intrin.hpp>

#include "composite_kernels.h"
#include "sf/colour/composite_math.h"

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

// composite.frag's main() after the level fetches, for one row of planes: the maths of
// sf/colour/composite_math.h per pixel (E, the level blend, un-premultiply, desaturation, fade,
// background, paper), then 8 bits. Its functions inline into the loop, which vectorises as the
// hand-written loop did.
template <bool Blurs, bool Paper>
SF_KERNEL void shadeRow(int W, const ShadeParams& P, const float* __restrict c0,
                        const float* __restrict L1, const float* __restrict L2,
                        const float* __restrict L3, const float* __restrict e3,
                        const float* __restrict e0, const float* __restrict paper,
                        u8* __restrict outB, u8* __restrict outG, u8* __restrict outR) {
  using glm::vec2;
  using glm::vec4;
  const std::size_t n = sz(W);
  const float* c0r = c0;
  const float* c0g = c0 + n;
  const float* c0b = c0 + 2 * n;
  const float* c0a = c0 + 3 * n;
  const float* e3r = e3;
  const float* e3g = e3 + n;
  const glm::vec3 bg = P.background;
  const float weakest = P.weakest, opacity = P.paperOpacity;
  const vec4 tb = P.blur, td = P.desat, tf = P.fade;
  for (int x = 0; x < W; ++x) {
    const float a0 = c0a[x];
    const float E =
        glsl::pixelEmphasis(e0[x], a0, glsl::emphasisAround(vec2(e3r[x], e3g[x]), weakest));
    vec4 c(c0r[x], c0g[x], c0b[x], a0);
    if constexpr (Blurs)
      c = glsl::blendLevels(glsl::levelWeights(glsl::blurLevel(tb, E)), c,
                            vec4(L1[x], L1[x + n], L1[x + 2 * n], L1[x + 3 * n]),
                            vec4(L2[x], L2[x + n], L2[x + 2 * n], L2[x + 3 * n]),
                            vec4(L3[x], L3[x + n], L3[x + 2 * n], L3[x + 3 * n]));
    glm::vec3 rgb = glsl::compositeColour(c, E, td, tf, bg);
    if constexpr (Paper) rgb *= glsl::paperFactor(paper[x], opacity);
    outR[x] = toU8(std::min(std::max(rgb.x, 0.f), 1.f) * 255.f);
    outG[x] = toU8(std::min(std::max(rgb.y, 0.f), 1.f) * 255.f);
    outB[x] = toU8(std::min(std::max(rgb.z, 0.f), 1.f) * 255.f);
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
