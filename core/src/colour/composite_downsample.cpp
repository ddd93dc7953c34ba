// Cole et al. 2006, §3.2: the blur pyramid's 2x downsample on the CPU — gl/shaders/downsample.frag,
// a bilinear fetch at each coarse texel's centre (a 2x2 box for even sizes), of the premultiplied
// colour (RGBA8) and the E * coverage, coverage pair (RG8, or GL's RG16F filtered in float).
#include <algorithm>
#include <cmath>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "composite_kernels.h"

namespace sf::colour::kernels {

namespace {

// C interleaved 8-bit channels from source rows A (GL's lower row) and B.
template <int C>
SF_KERNEL void downsampleBoxU8(const u8* __restrict A, const u8* __restrict B, int dw,
                               u8* __restrict out) {
  for (int x = 0; x < dw; ++x)
    for (int ch = 0; ch < C; ++ch)
      out[x * C + ch] = static_cast<u8>(avg8(avg8(A[2 * x * C + ch], A[(2 * x + 1) * C + ch]),
                                             avg8(B[2 * x * C + ch], B[(2 * x + 1) * C + ch])));
}

SF_SIMD_CLONES void downsampleBox4(const u8* __restrict A, const u8* __restrict B, int dw,
                                   u8* __restrict out) {
  downsampleBoxU8<4>(A, B, dw, out);
}
SF_SIMD_CLONES void downsampleBox2(const u8* __restrict A, const u8* __restrict B, int dw,
                                   u8* __restrict out) {
  downsampleBoxU8<2>(A, B, dw, out);
}

template <int C>
void downsampleRowU8(const u8* A, const u8* B, int dw, const std::vector<Fixed8Tap>& tx, int fy,
                     bool box, u8* out) {
  if (box) {  // even size: every fetch at a texel corner, w = 128 on both axes
    if constexpr (C == 4)
      downsampleBox4(A, B, dw, out);
    else
      downsampleBox2(A, B, dw, out);
    return;
  }
  for (int x = 0; x < dw; ++x) {
    const Fixed8Tap& t = tx[sz(x)];
    for (int ch = 0; ch < C; ++ch) {
      const int h0 = lerp8(A[t.i0 * C + ch], A[t.i1 * C + ch], t.f);
      const int h1 = lerp8(B[t.i0 * C + ch], B[t.i1 * C + ch], t.f);
      out[x * C + ch] = static_cast<u8>(lerp8(h0, h1, fy));
    }
  }
}

// A float bilinear tap (GL filters the sharp RG16F emphasis in float).
struct FloatTap {
  int i0 = 0, i1 = 0;
  float f = 0.f;
};
FloatTap floatTap(int i, int dst, int src, bool mirrored) {
  const int g = mirrored ? dst - 1 - i : i;
  const float p =
      (static_cast<float>(g) + 0.5f) / static_cast<float>(dst) * static_cast<float>(src) - 0.5f;
  const float fl = std::floor(p);
  const int i0 = static_cast<int>(fl);
  auto img = [&](int k) {
    const int c = std::clamp(k, 0, src - 1);
    return mirrored ? src - 1 - c : c;
  };
  return {img(i0), img(i0 + 1), p - fl};
}

// The float emphasis of an even-sized source: texels 2x, 2x + 1 of rows A (GL's lower) and B.
SF_SIMD_CLONES void downsampleFloatBox(const float* __restrict A, const float* __restrict B,
                                       const float* __restrict fx, float fy, int dw,
                                       u8* __restrict out) {
  for (int x = 0; x < dw; ++x)
    for (int ch = 0; ch < 2; ++ch) {
      const float a = A[4 * x + ch] + fx[x] * (A[4 * x + 2 + ch] - A[4 * x + ch]);
      const float b = B[4 * x + ch] + fx[x] * (B[4 * x + 2 + ch] - B[4 * x + ch]);
      out[2 * x + ch] = toU8((a + fy * (b - a)) * 255.f);
    }
}

}  // namespace

void downsamplePass(const cv::Mat& c, const cv::Mat& e, cv::Mat& cOut, cv::Mat& eOut,
                    bool colour) {
  const int sw = c.cols, sh = c.rows;
  const int dw = std::max(1, (sw + 1) / 2), dh = std::max(1, (sh + 1) / 2);
  if (colour) cOut.create(dh, dw, CV_8UC4);
  eOut.create(dh, dw, CV_8UC2);
  std::vector<Fixed8Tap> tx(sz(dw));
  std::vector<FloatTap> txf(sz(dw));
  bool boxX = sw == 2 * dw;
  for (int x = 0; x < dw; ++x) {
    const Fixed8Tap t = tx[sz(x)] = fixed8Tap(x, dw, sw);
    txf[sz(x)] = floatTap(x, dw, sw, false);
    boxX = boxX && t.i0 == 2 * x && t.i1 == 2 * x + 1 && t.f == 128;
  }
  const bool floatE = e.depth() == CV_32F;
  std::vector<float> fxw(sz(dw));
  for (int x = 0; x < dw; ++x) fxw[sz(x)] = txf[sz(x)].f;
  tbb::parallel_for(tbb::blocked_range<int>(0, dh, 8), [&](const tbb::blocked_range<int>& r) {
    RowBuffers& rb = rowBuffers().local();
    for (int y = r.begin(); y < r.end(); ++y) {
      const Fixed8Tap ty = fixed8TapMirrored(y, dh, sh);
      const bool box = boxX && ty.f == 128 && ty.i0 == ty.i1 + 1;
      if (colour)
        downsampleRowU8<4>(c.ptr<u8>(ty.i0), c.ptr<u8>(ty.i1), dw, tx, ty.f, box, cOut.ptr<u8>(y));
      if (!floatE) {
        downsampleRowU8<2>(e.ptr<u8>(ty.i0), e.ptr<u8>(ty.i1), dw, tx, ty.f, box, eOut.ptr<u8>(y));
        continue;
      }
      // In [0, 1] as GL filters it, then x 255 and rounded (a 2x2 mean is often a tie).
      const FloatTap fy = floatTap(y, dh, sh, true);
      const std::size_t n2 = sz(sw) * 2;
      float* A = grow(rb.a, n2);
      float* B = grow(rb.b, n2);
      loadEmphasisRow(c, e, fy.i0, A, kU8ToFloat);
      loadEmphasisRow(c, e, fy.i1, B, kU8ToFloat);
      u8* o = eOut.ptr<u8>(y);
      if (boxX && fy.i0 == fy.i1 + 1) {
        downsampleFloatBox(A, B, fxw.data(), fy.f, dw, o);
        continue;
      }
      for (int x = 0; x < dw; ++x) {
        const FloatTap& t = txf[sz(x)];
        for (int ch = 0; ch < 2; ++ch) {
          const float a = A[t.i0 * 2 + ch] + t.f * (A[t.i1 * 2 + ch] - A[t.i0 * 2 + ch]);
          const float b = B[t.i0 * 2 + ch] + t.f * (B[t.i1 * 2 + ch] - B[t.i0 * 2 + ch]);
          o[x * 2 + ch] = toU8((a + fy.f * (b - a)) * 255.f);
        }
      }
    }
  });
}

}  // namespace sf::colour::kernels
