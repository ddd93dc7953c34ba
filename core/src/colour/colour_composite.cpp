#include "sf/colour/colour_composite.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/hal/intrin.hpp>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "sf/base/check.h"
#include "sf/colour/blur_levels.h"
#include "sf/colour/paper.h"

// Conventions.
// - GL textures are bottom-up; every image here is top row first. Each position is computed in
//   GL's orientation (row j of GL is row h - 1 - j here), so the sampling, FXAA's diagonal
//   neighbours and direction, and the paper's texture coordinate are GL's exactly.
// - 8-bit values between passes, as GL's RGBA8 / RG8 targets: float -> unorm8 rounds to nearest
//   even (GL's conversion). Within a pass the maths is float, in the shaders' order.
// - Filtered fetches from 8-bit textures follow Mesa llvmpipe's unorm8 bilinear (8.8 fixed-point
//   coordinate, 8-bit lerps; see lerp8), which is what software GL computes: the CPU output
//   then equals the software-GL output to within a step (mostly exactly). A GPU filters with
//   more precision; it differs from both by less than a step per fetch.
// - Loops are written for the auto-vectoriser (planar float rows, no branches); the hottest are
//   compiled twice, for AVX2 and for the baseline, and picked at load time (SF_SIMD_CLONES).

// Templates are inlined into cloned non-template wrappers (Clang clones no templates).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__) && \
    !defined(SF_NO_SIMD_CLONES) && (!defined(__clang__) || __clang_major__ >= 14)
#define SF_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SF_SIMD_CLONES
#endif
#if defined(__GNUC__)
#define SF_KERNEL inline __attribute__((always_inline))
#else
#define SF_KERNEL inline
#endif

namespace sf::colour {

namespace {

using u8 = std::uint8_t;

constexpr float kU8ToFloat = 1.f / 255.f;  // unorm8 -> float, as llvmpipe: x * (1 / 255)

// Round to nearest even for 0 <= v < 2^22 (GL's float -> unorm conversion rounds so).
inline float rne(float v) { return (v + 8388608.f) - 8388608.f; }
// v in 8-bit units.
inline u8 toU8(float v) {
  return static_cast<u8>(static_cast<int>(rne(std::min(std::max(v, 0.f), 255.f))));
}

double msBetween(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

std::size_t sz(int v) { return static_cast<std::size_t>(v); }

template <class T>
T* grow(std::vector<T>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
  return v.data();
}

// ---------------------------------------------------------------------------------------------
// GL's bilinear fetch from an 8-bit texture, as llvmpipe computes it (its AoS sampling path, which
// every RGBA8 / RG8 / R8 texture() here takes): the texel coordinate p = u * size - 0.5 in 8.8
// fixed point (rounded to nearest), lerp(a, b, w) = a + (((b - a) * w + 128) >> 8), first along
// u, then along v, each lerp an 8-bit result.

struct Fixed8Tap {
  int i0 = 0, i1 = 0, f = 0;  // clamped texels, weight of i1 in 1/256
};
// Output texel i of `dst` (GL's orientation) reading a texture of `src` texels at its centre.
Fixed8Tap fixed8Tap(int i, int dst, int src) {
  const float u = (static_cast<float>(i) + 0.5f) / static_cast<float>(dst);
  const int fx = static_cast<int>(std::lrint((u * static_cast<float>(src) - 0.5f) * 256.f));
  const int i0 = fx >> 8;  // floor
  return {std::clamp(i0, 0, src - 1), std::clamp(i0 + 1, 0, src - 1), fx & 255};
}
// The same along an image axis that runs opposite to GL's (rows): texels in image order.
Fixed8Tap fixed8TapMirrored(int i, int dst, int src) {
  Fixed8Tap t = fixed8Tap(dst - 1 - i, dst, src);
  t.i0 = src - 1 - t.i0;
  t.i1 = src - 1 - t.i1;
  return t;
}
inline int lerp8(int a, int b, int w) { return a + (((b - a) * w + 128) >> 8); }
// lerp8 on integers held in floats (exact: every term is a small integer or a multiple of 1/256).
inline float lerp8f(float a, float b, float w) {
  const float q = ((b - a) * w + 128.f) * (1.f / 256.f) + 256.f;  // > 0: truncation is floor
  return a + (static_cast<float>(static_cast<int>(q)) - 256.f);
}
inline int avg8(int a, int b) { return (a + b + 1) >> 1; }  // lerp8 at w = 128

// ---------------------------------------------------------------------------------------------
// Row loaders: a layer's row as floats in 8-bit units (0..255), channels interleaved.

void loadColourRow(const cv::Mat& c, int y, float* out) {
  const u8* p = c.ptr<u8>(y);
  const int n = c.cols * 4;
  for (int i = 0; i < n; ++i) out[i] = static_cast<float>(p[i]);
}

// (E * coverage, coverage) pairs from CV_8UC2, CV_32FC2, or CV_32F with coverage = alpha.
// `unit`: the value of 1/255 (1: 8-bit units; 1/255: floats in [0, 1]).
void loadEmphasisRow(const cv::Mat& c, const cv::Mat& e, int y, float* out, float unit = 1.f) {
  const int w = e.cols;
  const float full = unit * 255.f;
  if (e.type() == CV_8UC2) {
    const u8* p = e.ptr<u8>(y);
    for (int i = 0; i < 2 * w; ++i) out[i] = static_cast<float>(p[i]) * unit;
  } else if (e.type() == CV_32FC2) {
    const float* p = e.ptr<float>(y);
    if (full == 1.f)
      std::copy(p, p + 2 * w, out);
    else
      for (int i = 0; i < 2 * w; ++i) out[i] = p[i] * full;
  } else {
    const float* p = e.ptr<float>(y);
    const u8* a = c.ptr<u8>(y);
    for (int x = 0; x < w; ++x) {
      out[2 * x] = p[x] * full;
      out[2 * x + 1] = static_cast<float>(a[4 * x + 3]) * unit;
    }
  }
}

// P holds a row of w texels of C channels at [R C, (R + w) C); replicate its edges into the
// margins.
void padRow(float* P, int w, int C, int R) {
  for (int i = 0; i < R; ++i)
    for (int ch = 0; ch < C; ++ch) {
      P[i * C + ch] = P[R * C + ch];
      P[(R + w + i) * C + ch] = P[(R + w - 1) * C + ch];
    }
}

SF_SIMD_CLONES void storeScaled(const float* __restrict v, int n, float scale, u8* __restrict out) {
  for (int i = 0; i < n; ++i) out[i] = toU8(v[i] * scale);
}

struct RowBuffers {
  std::vector<float> a, b, v;
};
tbb::enumerable_thread_specific<RowBuffers>& rowBuffers() {
  static tbb::enumerable_thread_specific<RowBuffers> b;
  return b;
}

// ---------------------------------------------------------------------------------------------
// downsample.frag: a bilinear fetch at each coarse texel's centre (a 2x2 box for even sizes).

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

void downsamplePass(const cv::Mat& c, const cv::Mat& e, cv::Mat& cOut, cv::Mat& eOut) {
  const int sw = c.cols, sh = c.rows;
  const int dw = std::max(1, (sw + 1) / 2), dh = std::max(1, (sh + 1) / 2);
  cOut.create(dh, dw, CV_8UC4);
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

// ---------------------------------------------------------------------------------------------
// blur.frag: the discrete Gaussian exp(-i^2 / 2 sigma^2), i in [-ceil(3 sigma), ceil(3 sigma)],
// normalised, clamp-to-edge, each pair of taps merged into one bilinear fetch at i + w1 / w —
// computed as the shader does, fetch for fetch.

struct BlurKernel {
  std::vector<float> offset;  // per fetch, in texels: 0 (the centre), then +off, -off per pair
  std::vector<float> weight;  // 1 for the centre, w for both fetches of a pair
  float wsum = 1.f;
};

BlurKernel blurKernel(float sigma) {
  BlurKernel k;
  const int radius = static_cast<int>(std::ceil(3.f * sigma));
  const float inv = 1.f / (2.f * sigma * sigma);
  k.offset.push_back(0.f);
  k.weight.push_back(1.f);
  for (int i = 1; i <= radius; i += 2) {
    const float w0 = std::exp(-static_cast<float>(i * i) * inv);
    const float w1 = i + 1 <= radius ? std::exp(-static_cast<float>((i + 1) * (i + 1)) * inv) : 0.f;
    const float w = w0 + w1;
    const float off = static_cast<float>(i) + w1 / w;
    k.offset.push_back(off);
    k.offset.push_back(-off);
    k.weight.push_back(w);
    k.weight.push_back(w);
    k.wsum += 2.f * w;
  }
  return k;
}

struct AxisFetch {
  int i0 = 0, i1 = 0, f8 = 0;  // unorm8 fetch: texels (image order, clamped) and the weight of i1
  int raw = 0;                 // unclamped i0 in GL's order
  float ff = 0.f;              // float fetch: the weight of i1 (same texels)
};

// The fetch of output texel `pos` (image order) at vUv + uDirection * off along an axis of n
// texels, uDirection = 1 / n. `mirrored`: the image order runs opposite to GL's.
AxisFetch axisFetch(int pos, int n, bool mirrored, float off) {
  const int g = mirrored ? n - 1 - pos : pos;
  const float centre = (static_cast<float>(g) + 0.5f) / static_cast<float>(n);
  const float u = off == 0.f ? centre : centre + (1.f / static_cast<float>(n)) * off;
  const float p = u * static_cast<float>(n) - 0.5f;
  AxisFetch f;
  const int fx = static_cast<int>(std::lrint(p * 256.f));
  f.raw = fx >> 8;
  f.f8 = fx & 255;
  const float fl = std::floor(p);
  f.ff = p - fl;
  // The float fetch reads the unorm8 one's texels except just below an integer p, where the
  // rounding moved raw up by one: there the float fetch is (all but) texel raw, as is weight 0.
  if (static_cast<int>(fl) < f.raw) f.ff = 0.f;
  auto img = [&](int i) {
    const int c = std::clamp(i, 0, n - 1);
    return mirrored ? n - 1 - c : c;
  };
  f.i0 = img(f.raw);
  f.i1 = img(f.raw + 1);
  return f;
}

// The horizontal pass over a row: every fetch of output x is texel x + k at weight f8 for nearly
// every x (vectorised over a padded copy of the row); the exceptions (float rounding moved a
// fetch) are recomputed exactly.
struct HFetchPlan {
  int pad = 0;
  std::vector<int> k, f8;          // per fetch: the typical raw - x and weight
  std::vector<float> ff;           // per fetch: the float weight
  std::vector<int> exceptions;     // x whose fetches differ from the typical ones
  std::vector<AxisFetch> fetches;  // per x, per fetch
};

HFetchPlan hFetchPlan(int w, const BlurKernel& kern) {
  HFetchPlan p;
  const std::size_t S = kern.offset.size();
  p.fetches.resize(sz(w) * S);
  for (int x = 0; x < w; ++x)
    for (std::size_t s = 0; s < S; ++s)
      p.fetches[sz(x) * S + s] = axisFetch(x, w, false, kern.offset[s]);
  p.k.resize(S);
  p.f8.resize(S);
  p.ff.resize(S);
  const int xm = w / 2;
  int reach = 0;
  for (std::size_t s = 0; s < S; ++s) {
    const AxisFetch& f = p.fetches[sz(xm) * S + s];
    p.k[s] = f.raw - xm;
    p.f8[s] = f.f8;
    p.ff[s] = f.ff;
    reach = std::max({reach, std::abs(p.k[s]), std::abs(p.k[s] + 1)});
  }
  p.pad = reach + 1;
  for (int x = 0; x < w; ++x)
    for (std::size_t s = 0; s < S; ++s) {
      const AxisFetch& f = p.fetches[sz(x) * S + s];
      if (f.raw - x != p.k[s] || f.f8 != p.f8[s]) {
        p.exceptions.push_back(x);
        break;
      }
    }
  return p;
}

SF_SIMD_CLONES void accumulateLerp8(const float* __restrict a, const float* __restrict b, float f,
                                    float wt, bool first, int n, float* __restrict acc) {
  if (first)
    for (int j = 0; j < n; ++j) acc[j] = lerp8f(a[j], b[j], f);
  else
    for (int j = 0; j < n; ++j) acc[j] += wt * lerp8f(a[j], b[j], f);
}
SF_SIMD_CLONES void accumulatePair8(const float* __restrict ap, const float* __restrict am, int C,
                                    float fp, float fm, float wt, int n, float* __restrict acc) {
  for (int j = 0; j < n; ++j)
    acc[j] += wt * (lerp8f(ap[j], ap[j + C], fp) + lerp8f(am[j], am[j + C], fm));
}
SF_SIMD_CLONES void accumulateLerpF(const float* __restrict a, const float* __restrict b, float f,
                                    float wt, bool first, int n, float* __restrict acc) {
  if (first)
    for (int j = 0; j < n; ++j) acc[j] = a[j] + f * (b[j] - a[j]);
  else
    for (int j = 0; j < n; ++j) acc[j] += wt * (a[j] + f * (b[j] - a[j]));
}
// The vertical pass reads the 8-bit rows as they are.
SF_SIMD_CLONES void accumulateRowsU8(const u8* __restrict a, const u8* __restrict b, float f,
                                     float wt, bool first, int n, float* __restrict acc) {
  if (first)
    for (int j = 0; j < n; ++j)
      acc[j] = lerp8f(static_cast<float>(a[j]), static_cast<float>(b[j]), f);
  else
    for (int j = 0; j < n; ++j)
      acc[j] += wt * lerp8f(static_cast<float>(a[j]), static_cast<float>(b[j]), f);
}

// acc[j] = the shader's sum for the row P (P[0] = texel 0, padded), n = w * C values. eightBit:
// the unorm8 fetches; else the float ones.
void blurRowH(const float* P, int w, int C, bool eightBit, const BlurKernel& kern,
              const HFetchPlan& hp, float* acc) {
  const int n = w * C;
  const std::size_t S = kern.offset.size();
  if (eightBit) {
    accumulateLerp8(P + hp.k[0] * C, P + (hp.k[0] + 1) * C, static_cast<float>(hp.f8[0]), 1.f, true,
                    n, acc);
    for (std::size_t s = 1; s + 1 < S; s += 2)
      accumulatePair8(P + hp.k[s] * C, P + hp.k[s + 1] * C, C, static_cast<float>(hp.f8[s]),
                      static_cast<float>(hp.f8[s + 1]), kern.weight[s], n, acc);
  } else {
    for (std::size_t s = 0; s < S; ++s)
      accumulateLerpF(P + hp.k[s] * C, P + (hp.k[s] + 1) * C, hp.ff[s], kern.weight[s], s == 0, n,
                      acc);
  }
  for (int x : hp.exceptions) {
    const AxisFetch* f = hp.fetches.data() + sz(x) * S;
    for (int ch = 0; ch < C; ++ch) {
      auto at = [&](const AxisFetch& q) {
        const float a = P[q.i0 * C + ch], b = P[q.i1 * C + ch];
        return eightBit ? static_cast<float>(lerp8(static_cast<int>(a), static_cast<int>(b), q.f8))
                        : a + q.ff * (b - a);
      };
      float v = at(f[0]);
      for (std::size_t s = 1; s + 1 < S; s += 2) v += kern.weight[s] * (at(f[s]) + at(f[s + 1]));
      acc[x * C + ch] = v;
    }
  }
}

void blurPass(const cv::Mat& c, const cv::Mat& e, float sigma, bool horizontal, cv::Mat& cOut,
              cv::Mat& eOut) {
  const int w = c.cols, h = c.rows;
  cOut.create(h, w, CV_8UC4);
  eOut.create(h, w, CV_8UC2);
  const BlurKernel kern = blurKernel(sigma);
  const float invSum = 1.f / kern.wsum;
  const bool floatE = e.depth() == CV_32F;
  const std::size_t S = kern.offset.size();
  if (horizontal) {
    const HFetchPlan hp = hFetchPlan(w, kern);
    const int pad = hp.pad;
    tbb::parallel_for(tbb::blocked_range<int>(0, h, 8), [&](const tbb::blocked_range<int>& r) {
      RowBuffers& rb = rowBuffers().local();
      float* A = grow(rb.a, sz(w + 2 * pad) * 4);
      float* V = grow(rb.v, sz(w) * 4);
      for (int y = r.begin(); y < r.end(); ++y) {
        loadColourRow(c, y, A + pad * 4);
        padRow(A, w, 4, pad);
        blurRowH(A + pad * 4, w, 4, true, kern, hp, V);
        storeScaled(V, w * 4, invSum, cOut.ptr<u8>(y));
        loadEmphasisRow(c, e, y, A + pad * 2);
        padRow(A, w, 2, pad);
        blurRowH(A + pad * 2, w, 2, !floatE, kern, hp, V);
        storeScaled(V, w * 2, invSum, eOut.ptr<u8>(y));
      }
    });
    return;
  }
  std::vector<AxisFetch> rows(sz(h) * S);
  for (int y = 0; y < h; ++y)
    for (std::size_t s = 0; s < S; ++s) rows[sz(y) * S + s] = axisFetch(y, h, true, kern.offset[s]);
  tbb::parallel_for(tbb::blocked_range<int>(0, h, 8), [&](const tbb::blocked_range<int>& r) {
    RowBuffers& rb = rowBuffers().local();
    float* A = grow(rb.a, sz(w) * 4);
    float* B = grow(rb.b, sz(w) * 4);
    float* V = grow(rb.v, sz(w) * 4);
    for (int y = r.begin(); y < r.end(); ++y) {
      const AxisFetch* f = rows.data() + sz(y) * S;
      for (int pass = 0; pass < 2; ++pass) {  // colour, emphasis
        const bool eightBit = pass == 0 || !floatE;
        const int n = pass == 0 ? w * 4 : w * 2;
        for (std::size_t s = 0; s < S; ++s) {
          const float wt = kern.weight[s];
          if (eightBit) {
            const cv::Mat& m = pass == 0 ? c : e;
            accumulateRowsU8(m.ptr<u8>(f[s].i0), m.ptr<u8>(f[s].i1), static_cast<float>(f[s].f8),
                             wt, s == 0, n, V);
            continue;
          }
          loadEmphasisRow(c, e, f[s].i0, A);
          loadEmphasisRow(c, e, f[s].i1, B);
          accumulateLerpF(A, B, f[s].ff, wt, s == 0, n, V);
        }
        storeScaled(V, n, invSum, pass == 0 ? cOut.ptr<u8>(y) : eOut.ptr<u8>(y));
      }
    }
  });
}

// ---------------------------------------------------------------------------------------------
// The composite.

// Sampling tables for the B-spline and full-resolution levels: for each output texel, n source
// texels (clamped) and their weights.
struct Taps {
  int n = 1;
  std::vector<int> idx;  // dst * n
  std::vector<float> w;  // dst * n
};

Taps identityTaps(int size, float scale) {
  Taps t;
  t.idx.resize(sz(size));
  t.w.assign(sz(size), scale);
  for (int i = 0; i < size; ++i) t.idx[sz(i)] = i;
  return t;
}

// composite.frag's textureBSpline: the cubic B-spline from 4 bilinear fetches (Sigg & Hadwiger)
// at h0 = floor(p) - 0.5 + w1 / g0 and h1 = floor(p) + 1.5 + w3 / g1 (in uv * size; p = uv * size
// - 0.5), weighted g0 = w0 + w1, g1 = w2 + w3; clamp-to-edge. (Both sides once placed the fetches
// half a texel further along u and v, shifting level 1 by a pixel at 720 lines.) The fetches are
// float bilinears (llvmpipe rounds each to 8 bits; within one step of this). `mirrored`: the axis
// runs opposite to GL's (image rows).
Taps glBsplineTaps(int dst, int src, bool mirrored) {
  Taps t;
  t.n = 4;
  t.idx.resize(sz(dst) * 4);
  t.w.resize(sz(dst) * 4);
  for (int i = 0; i < dst; ++i) {
    const int ig = mirrored ? dst - 1 - i : i;
    const double p = (ig + 0.5) * src / dst - 0.5, fl = std::floor(p), f = p - fl;
    const double f2 = f * f, f3 = f2 * f;
    const double w0 = (1.0 - 3.0 * f + 3.0 * f2 - f3) / 6.0, w1 = (4.0 - 6.0 * f2 + 3.0 * f3) / 6.0;
    const double w2 = (1.0 + 3.0 * f + 3.0 * f2 - 3.0 * f3) / 6.0, w3 = f3 / 6.0;
    const double g[2] = {w0 + w1, w2 + w3};
    const double h[2] = {(w1 / g[0]) - 1.0 + (fl + 0.5), (w3 / g[1]) + 1.0 + (fl + 0.5)};
    for (int k = 0; k < 2; ++k) {
      const double q = h[k] - 0.5, q0 = std::floor(q), a = q - q0;  // the bilinear fetch at h
      const int taps[2] = {static_cast<int>(q0), static_cast<int>(q0) + 1};
      const double w[2] = {g[k] * (1.0 - a), g[k] * a};
      for (int j = 0; j < 2; ++j) {
        const std::size_t o = sz(i) * 4 + sz(2 * k + j);
        const int c = std::clamp(taps[j], 0, src - 1);
        t.idx[o] = mirrored ? src - 1 - c : c;
        t.w[o] = static_cast<float>(w[j]);
      }
    }
  }
  return t;
}

// How the composite reads one level: each level row resampled horizontally to full width, then
// combined vertically per output row. Bilinear levels (below full resolution, not B-spline) are
// llvmpipe's unorm8 bilinear: an 8-bit lerp per level row, one per output row. When the width is
// a multiple of the level's factor F (the usual case), output texel F m + r reads texels
// m + off[r][t] with fixed weights: a vectorisable loop over a copy padded with the edge texels.
struct LevelSampler {
  const cv::Mat* c = nullptr;  // CV_8UC4
  const cv::Mat* e = nullptr;  // CV_8UC2 (read for the most blurred level only)
  int planes = 4;              // 4 colour (+ 2 emphasis for the most blurred level)
  int lw = 0;
  bool fixed8 = false;
  Taps tx, ty;                // !fixed8; the horizontal weights include 1/255
  std::vector<Fixed8Tap> fx;  // fixed8: per output column
  std::vector<Fixed8Tap> fy;  // fixed8: per output row, texels as image rows
  bool phased = false;
  int F = 1, pad = 0;
  std::vector<int> off;     // per phase and tap (fixed8: 2 taps)
  std::vector<float> coef;  // per phase and tap (fixed8: per phase, the weight in 1/256)
};

void preparePhases(LevelSampler& s, int W, int factor) {
  s.phased = false;
  const int lw = s.lw, T = s.fixed8 ? 2 : s.tx.n;
  if (factor < 2 || W != factor * lw || lw < 4) return;
  const int m0 = lw / 2;
  s.F = factor;
  s.off.assign(sz(factor * T), 0);
  s.coef.assign(sz(s.fixed8 ? factor : factor * T), 0.f);
  auto tapAt = [&](int x, int t) {
    return s.fixed8 ? (t == 0 ? s.fx[sz(x)].i0 : s.fx[sz(x)].i1) : s.tx.idx[sz(x * T + t)];
  };
  auto coefAt = [&](int x, int t) {
    return s.fixed8 ? static_cast<float>(s.fx[sz(x)].f) : s.tx.w[sz(x * T + t)];
  };
  int reach = 0;
  for (int r = 0; r < factor; ++r)
    for (int t = 0; t < T; ++t) {
      const int x = factor * m0 + r;
      s.off[sz(r * T + t)] = tapAt(x, t) - m0;
      s.coef[sz(s.fixed8 ? r : r * T + t)] = coefAt(x, t);
      reach = std::max(reach, std::abs(tapAt(x, t) - m0));
    }
  for (int x = 0; x < W; ++x) {
    const int m = x / factor, r = x % factor;
    for (int t = 0; t < T; ++t)
      if (std::clamp(m + s.off[sz(r * T + t)], 0, lw - 1) != tapAt(x, t) ||
          s.coef[sz(s.fixed8 ? r : r * T + t)] != coefAt(x, t))
        return;
  }
  s.pad = reach + 1;
  s.phased = true;
}

template <int F, int T>
SF_KERNEL void resamplePhases(const float* __restrict in, int lw, const int* offs,
                              const float* coefs, float* __restrict out) {
  int o[F * T];
  float c[F * T];
  for (int k = 0; k < F * T; ++k) {
    o[k] = offs[k];
    c[k] = coefs[k];
  }
  for (int m = 0; m < lw; ++m)
    for (int r = 0; r < F; ++r) {
      float v = 0.f;
      for (int t = 0; t < T; ++t) v += c[r * T + t] * in[m + o[r * T + t]];
      out[F * m + r] = v;
    }
}

template <int F>
SF_KERNEL void resamplePhases8(const float* __restrict in, int lw, const int* offs, const float* w8,
                               float* __restrict out) {
  int o[2 * F];
  float w[F];
  for (int k = 0; k < 2 * F; ++k) o[k] = offs[k];
  for (int k = 0; k < F; ++k) w[k] = w8[k];
  for (int m = 0; m < lw; ++m)
    for (int r = 0; r < F; ++r)
      out[F * m + r] = lerp8f(in[m + o[2 * r]], in[m + o[2 * r + 1]], w[r]);
}

SF_SIMD_CLONES void resampleCubic2(const float* __restrict in, int lw, const int* off,
                                   const float* cf, float* __restrict out) {
  resamplePhases<2, 4>(in, lw, off, cf, out);
}
SF_SIMD_CLONES void resampleCubic4(const float* __restrict in, int lw, const int* off,
                                   const float* cf, float* __restrict out) {
  resamplePhases<4, 4>(in, lw, off, cf, out);
}
SF_SIMD_CLONES void resampleLinear2(const float* __restrict in, int lw, const int* off,
                                    const float* cf, float* __restrict out) {
  resamplePhases8<2>(in, lw, off, cf, out);
}
SF_SIMD_CLONES void resampleLinear4(const float* __restrict in, int lw, const int* off,
                                    const float* cf, float* __restrict out) {
  resamplePhases8<4>(in, lw, off, cf, out);
}

// Deinterleaves a row of n texels of C 8-bit channels into C float planes of `stride`.
template <int C>
SF_KERNEL void deinterleave(const u8* __restrict in, int n, std::size_t stride,
                            float* __restrict out) {
  for (int x = 0; x < n; ++x)
    for (int p = 0; p < C; ++p) out[sz(p) * stride + sz(x)] = static_cast<float>(in[x * C + p]);
}
SF_SIMD_CLONES void deinterleave4(const u8* __restrict in, int n, std::size_t stride,
                                  float* __restrict out) {
  deinterleave<4>(in, n, stride, out);
}
SF_SIMD_CLONES void deinterleave2(const u8* __restrict in, int n, std::size_t stride,
                                  float* __restrict out) {
  deinterleave<2>(in, n, stride, out);
}

// Horizontally resamples one level row (interleaved u8, C channels) into C planes of W floats.
void resampleRowH(const u8* in, int C, const LevelSampler& s, int W, std::vector<float>& tmp,
                  float* out) {
  const int lw = s.lw, pad = s.phased ? s.pad : 0;
  const std::size_t stride = sz(lw + 2 * pad);
  float* planes = grow(tmp, stride * sz(C));
  if (C == 4)
    deinterleave4(in, lw, stride, planes + pad);
  else
    deinterleave2(in, lw, stride, planes + pad);
  for (int p = 0; p < C; ++p) {
    float* row = planes + sz(p) * stride + sz(pad);
    for (int i = 1; i <= pad; ++i) {
      row[-i] = row[0];
      row[lw - 1 + i] = row[lw - 1];
    }
    float* o = out + sz(p) * sz(W);
    if (s.phased) {
      const int* off = s.off.data();
      const float* cf = s.coef.data();
      if (s.fixed8) {
        if (s.F == 2)
          resampleLinear2(row, lw, off, cf, o);
        else
          resampleLinear4(row, lw, off, cf, o);
      } else if (s.F == 2) {
        resampleCubic2(row, lw, off, cf, o);
      } else {
        resampleCubic4(row, lw, off, cf, o);
      }
      continue;
    }
    if (s.fixed8) {
      for (int x = 0; x < W; ++x) {
        const Fixed8Tap& t = s.fx[sz(x)];
        o[x] = lerp8f(row[t.i0], row[t.i1], static_cast<float>(t.f));
      }
      continue;
    }
    const int* idx = s.tx.idx.data();
    const float* w = s.tx.w.data();
    if (s.tx.n == 1) {
      for (int x = 0; x < W; ++x) o[x] = w[x] * row[idx[x]];
    } else {
      for (int x = 0; x < W; ++x)
        o[x] = w[4 * x] * row[idx[4 * x]] + w[4 * x + 1] * row[idx[4 * x + 1]] +
               w[4 * x + 2] * row[idx[4 * x + 2]] + w[4 * x + 3] * row[idx[4 * x + 3]];
    }
  }
}

SF_SIMD_CLONES void verticalLerp8(const float* __restrict a, const float* __restrict b, float w,
                                  std::size_t n, float* __restrict out) {
  for (std::size_t j = 0; j < n; ++j) out[j] = lerp8f(a[j], b[j], w) * kU8ToFloat;
}
SF_SIMD_CLONES void verticalTaps4(const float* __restrict a, const float* __restrict b,
                                  const float* __restrict c, const float* __restrict d,
                                  const float* w, std::size_t n, float* __restrict out) {
  const float wa = w[0], wb = w[1], wc = w[2], wd = w[3];
  for (std::size_t j = 0; j < n; ++j) out[j] = wa * a[j] + wb * b[j] + wc * c[j] + wd * d[j];
}

inline float luminance(float r, float g, float b) {
  return r * 0.2126f + g * 0.7152f + b * 0.0722f;
}

// The sharp row as 4 planes in [0, 1].
SF_SIMD_CLONES void sharpPlanes(const u8* __restrict p, int W, float* __restrict c0) {
  for (int x = 0; x < W; ++x) {
    c0[x] = static_cast<float>(p[4 * x]) * kU8ToFloat;
    c0[x + W] = static_cast<float>(p[4 * x + 1]) * kU8ToFloat;
    c0[x + 2 * W] = static_cast<float>(p[4 * x + 2]) * kU8ToFloat;
    c0[x + 3 * W] = static_cast<float>(p[4 * x + 3]) * kU8ToFloat;
  }
}

SF_SIMD_CLONES void lumaRow(const u8* __restrict p, int W, float* __restrict l) {
  for (int x = 0; x < W; ++x)
    l[x] = luminance(static_cast<float>(p[4 * x]) * kU8ToFloat,
                     static_cast<float>(p[4 * x + 1]) * kU8ToFloat,
                     static_cast<float>(p[4 * x + 2]) * kU8ToFloat);
}

// FXAA's early exit per pixel: 1 where it filters. Ln / Ls: the rows above / below (GL's +y is
// the row above here), padded by one texel.
SF_SIMD_CLONES void fxaaEdges(const float* __restrict Ln, const float* __restrict Lc,
                              const float* __restrict Ls, int W, u8* __restrict edge) {
  for (int x = 0; x < W; ++x) {
    const float lNW = Ln[x - 1], lNE = Ln[x + 1], lSW = Ls[x - 1], lSE = Ls[x + 1], lM = Lc[x];
    const float lMin = std::min(lM, std::min(std::min(lNW, lNE), std::min(lSW, lSE)));
    const float lMax = std::max(lM, std::max(std::max(lNW, lNE), std::max(lSW, lSE)));
    edge[x] = lMax - lMin < std::max(0.03f, lMax * 0.1f) ? 0 : 1;
  }
}

// FXAA's fetch of the sharp image (RGBA8) at uv in GL's orientation, llvmpipe's unorm8 bilinear.
inline void fetchSharp(const cv::Mat& c, float u, float v, float out[4]) {
  const int W = c.cols, H = c.rows;
  const int fx = static_cast<int>(std::lrint((u * static_cast<float>(W) - 0.5f) * 256.f));
  const int fy = static_cast<int>(std::lrint((v * static_cast<float>(H) - 0.5f) * 256.f));
  const int ix = fx >> 8, iy = fy >> 8, wx = fx & 255, wy = fy & 255;
  const int x0 = std::clamp(ix, 0, W - 1), x1 = std::clamp(ix + 1, 0, W - 1);
  const u8* r0 = c.ptr<u8>(H - 1 - std::clamp(iy, 0, H - 1));  // GL row iy
  const u8* r1 = c.ptr<u8>(H - 1 - std::clamp(iy + 1, 0, H - 1));
  for (int ch = 0; ch < 4; ++ch) {
    const int h0 = lerp8(r0[x0 * 4 + ch], r0[x1 * 4 + ch], wx),
              h1 = lerp8(r1[x0 * 4 + ch], r1[x1 * 4 + ch], wx);
    out[ch] = static_cast<float>(lerp8(h0, h1, wy)) * kU8ToFloat;
  }
}

// composite.frag's fxaa() for the flagged pixels of image row y, into the planes c0.
void fxaaRow(const cv::Mat& sharp, int y, const float* Ln, const float* Lc, const float* Ls,
             const u8* edge, float* c0) {
  const int W = sharp.cols, H = sharp.rows;
  const float texelW = 1.f / static_cast<float>(W), texelH = 1.f / static_cast<float>(H);
  const float v = (static_cast<float>(H - 1 - y) + 0.5f) * texelH;
  for (int x = 0; x < W; ++x) {
    if (!edge[x]) continue;
    const float lNW = Ln[x - 1], lNE = Ln[x + 1], lSW = Ls[x - 1], lSE = Ls[x + 1], lM = Lc[x];
    const float lMin = std::min(lM, std::min(std::min(lNW, lNE), std::min(lSW, lSE)));
    const float lMax = std::max(lM, std::max(std::max(lNW, lNE), std::max(lSW, lSE)));
    float dx = -((lNW + lNE) - (lSW + lSE));
    float dy = (lNW + lSW) - (lNE + lSE);
    const float reduce = std::max((lNW + lNE + lSW + lSE) * 0.03125f, 1.f / 128.f);
    const float rcpMin = 1.f / (std::min(std::abs(dx), std::abs(dy)) + reduce);
    dx = std::clamp(dx * rcpMin, -8.f, 8.f) * texelW;
    dy = std::clamp(dy * rcpMin, -8.f, 8.f) * texelH;
    const float u = (static_cast<float>(x) + 0.5f) * texelW;
    float s1[4], s2[4], s3[4], s4[4], a[4], b[4];
    fetchSharp(sharp, u + dx * (1.f / 3.f - 0.5f), v + dy * (1.f / 3.f - 0.5f), s1);
    fetchSharp(sharp, u + dx * (2.f / 3.f - 0.5f), v + dy * (2.f / 3.f - 0.5f), s2);
    fetchSharp(sharp, u - dx * 0.5f, v - dy * 0.5f, s3);
    fetchSharp(sharp, u + dx * 0.5f, v + dy * 0.5f, s4);
    for (int ch = 0; ch < 4; ++ch) {
      a[ch] = 0.5f * (s1[ch] + s2[ch]);
      b[ch] = a[ch] * 0.5f + 0.25f * (s3[ch] + s4[ch]);
    }
    const float lB = luminance(b[0], b[1], b[2]);
    const float* pick = (lB < lMin || lB > lMax) ? a : b;
    for (int ch = 0; ch < 4; ++ch) c0[x + ch * W] = pick[ch];
  }
}

struct ShadeParams {
  TransferCoeffs blur, desat, fade;
  float bg[3] = {0, 0, 0};
  float weakest = 0.f;
  float paperOpacity = 0.f;
};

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

struct BandScratch {
  std::vector<float> hb[kBlurLevels + 1];  // per level: the band's level rows, resampled to W
  std::vector<float> vb[kBlurLevels + 1];  // per level: this output row, `planes` planes of W
  std::vector<float> c0, luma, e0, e3, tmp;
  std::vector<u8> edge, planes;
};

}  // namespace

// ---------------------------------------------------------------------------------------------

struct ColourComposite::Impl {
  // Pyramid targets, as the GL pass's: downsample and scratch per factor 2^i, one per level.
  cv::Mat downC[3], downE[3], scratchC[3], scratchE[3], levelC[kBlurLevels + 1],
      levelE[kBlurLevels + 1];
  // Frame geometry, for one size.
  int W = 0, H = 0;
  BlurLevelPlan plan;
  LevelSampler sampler[kBlurLevels + 1];
  // Paper: the texture of one kind, and its filtered value per pixel for one (size, kind, scale).
  style::PaperTexture texKind{};
  bool texValid = false;
  cv::Mat paperTex;
  std::optional<style::PaperTexture> gKind;
  float gScale = 0.f;
  int gW = 0, gH = 0;
  cv::Mat paperG;  // CV_32F in [0, 1]
  tbb::enumerable_thread_specific<BandScratch> scratch;

  void prepareGeometry(int w, int h);
  const cv::Mat* paperFor(const style::Style& st, int w, int h);
  void buildLevels(const cv::Mat& sharp, const cv::Mat& emphasis);
  void compositeBand(int y0, int y1, const cv::Mat& sharp, const cv::Mat& emphasis, bool blurs,
                     bool fxaa, const ShadeParams& P, const cv::Mat* paper, cv::Mat& out);
};

void ColourComposite::Impl::prepareGeometry(int w, int h) {
  if (w == W && h == H) return;
  W = w;
  H = h;
  plan = planBlurLevels(h);
  for (int k = 1; k <= kBlurLevels; ++k) {
    const int f = plan.level[k].factor;
    const int lw = std::max(1, (w + f - 1) / f), lh = std::max(1, (h + f - 1) / f);
    LevelSampler& s = sampler[k];
    s.planes = k == kBlurLevels ? 6 : 4;
    s.lw = lw;
    s.fixed8 = !plan.level[k].cubic && f > 1;
    if (s.fixed8) {
      s.fx.resize(sz(w));
      for (int x = 0; x < w; ++x) s.fx[sz(x)] = fixed8Tap(x, w, lw);
      s.fy.resize(sz(h));
      for (int y = 0; y < h; ++y) s.fy[sz(y)] = fixed8TapMirrored(y, h, lh);
    } else {
      if (plan.level[k].cubic) {
        s.tx = glBsplineTaps(w, lw, false);
        s.ty = glBsplineTaps(h, lh, true);
      } else {  // full resolution: the texel centres fall on texels
        s.tx = identityTaps(w, 1.f);
        s.ty = identityTaps(h, 1.f);
      }
      for (float& v : s.tx.w) v *= kU8ToFloat;  // 1/255 goes into the horizontal weights
    }
    preparePhases(s, w, f);
  }
}

const cv::Mat* ColourComposite::Impl::paperFor(const style::Style& st, int w, int h) {
  if (!texValid || texKind != st.paperTexture) {
    paperTex = colour::makePaperTexture(st.paperTexture, 512);
    texKind = st.paperTexture;
    texValid = true;
    gKind.reset();
  }
  if (paperTex.empty()) return nullptr;
  if (gKind == st.paperTexture && gScale == st.paperScale && gW == w && gH == h) return &paperG;
  // composite.frag: texture(uPaper, gl_FragCoord.xy * uPaperScale), GL_REPEAT, GL_LINEAR, R8:
  // llvmpipe's unorm8 bilinear with the texel indices wrapped. GL row j is row h - 1 - j here;
  // the texture's row r is paperTex row r (uploaded as is).
  const float inv = 1.f / paperTilePx(h, st.paperScale);
  const int tw = paperTex.cols, th = paperTex.rows;
  paperG.create(h, w, CV_32F);
  auto wrapTap = [](float uv, int size) {
    const int fx = static_cast<int>(std::lrint((uv * static_cast<float>(size) - 0.5f) * 256.f));
    const int i = fx >> 8;
    auto wrap = [size](int k) { return ((k % size) + size) % size; };
    return Fixed8Tap{wrap(i), wrap(i + 1), fx & 255};
  };
  std::vector<Fixed8Tap> cx(sz(w));
  for (int x = 0; x < w; ++x) cx[sz(x)] = wrapTap((static_cast<float>(x) + 0.5f) * inv, tw);
  tbb::parallel_for(tbb::blocked_range<int>(0, h, 16), [&](const tbb::blocked_range<int>& r) {
    for (int y = r.begin(); y < r.end(); ++y) {
      const Fixed8Tap ty = wrapTap((static_cast<float>(h - 1 - y) + 0.5f) * inv, th);
      const u8* t0 = paperTex.ptr<u8>(ty.i0);
      const u8* t1 = paperTex.ptr<u8>(ty.i1);
      float* o = paperG.ptr<float>(y);
      for (int x = 0; x < w; ++x) {
        const Fixed8Tap& t = cx[sz(x)];
        const int h0 = lerp8(t0[t.i0], t0[t.i1], t.f), h1 = lerp8(t1[t.i0], t1[t.i1], t.f);
        o[x] = static_cast<float>(lerp8(h0, h1, ty.f)) * kU8ToFloat;
      }
    }
  });
  gKind = st.paperTexture;
  gScale = st.paperScale;
  gW = w;
  gH = h;
  return &paperG;
}

// GL's stage 2, pass for pass: the running source is downsampled and blurred into the targets of
// the plan; each level reads the running source as it stands after its passes.
void ColourComposite::Impl::buildLevels(const cv::Mat& sharp, const cv::Mat& emphasis) {
  auto log2i = [](int factor) { return factor == 4 ? 2 : factor == 2 ? 1 : 0; };
  const cv::Mat* srcC = &sharp;
  const cv::Mat* srcE = &emphasis;
  int srcFactor = 1;
  for (int k = 1; k <= kBlurLevels; ++k) {
    const BlurLevel& L = plan.level[k];
    for (int d = 0; d < L.downsamples; ++d) {
      const int i = log2i(srcFactor * 2);
      downsamplePass(*srcC, *srcE, downC[i], downE[i]);
      srcC = &downC[i];
      srcE = &downE[i];
      srcFactor *= 2;
    }
    if (L.sigmaTexels > 0.f) {
      const int i = log2i(L.factor);
      blurPass(*srcC, *srcE, L.sigmaTexels, true, scratchC[i], scratchE[i]);
      blurPass(scratchC[i], scratchE[i], L.sigmaTexels, false, levelC[k], levelE[k]);
      srcC = &levelC[k];
      srcE = &levelE[k];
    }
    sampler[k].c = srcC;
    sampler[k].e = srcE;
  }
}

// GL's stage 3 for the output rows [y0, y1).
void ColourComposite::Impl::compositeBand(int y0, int y1, const cv::Mat& sharp,
                                          const cv::Mat& emphasis, bool blurs, bool fxaa,
                                          const ShadeParams& P, const cv::Mat* paper,
                                          cv::Mat& out) {
  BandScratch& S = scratch.local();
  const int w = sharp.cols, h = sharp.rows;
  const std::size_t n = sz(w);
  // The level rows this band reads, resampled horizontally to full width.
  int rlo[kBlurLevels + 1] = {};
  if (blurs) {
    for (int k = 1; k <= kBlurLevels; ++k) {
      const LevelSampler& s = sampler[k];
      int lo = 1 << 30, hi = -1;
      for (int y = y0; y < y1; ++y) {
        if (s.fixed8) {
          const Fixed8Tap& t = s.fy[sz(y)];
          lo = std::min({lo, t.i0, t.i1});
          hi = std::max({hi, t.i0, t.i1});
        } else {
          for (int t = 0; t < s.ty.n; ++t) {
            lo = std::min(lo, s.ty.idx[sz(y * s.ty.n + t)]);
            hi = std::max(hi, s.ty.idx[sz(y * s.ty.n + t)]);
          }
        }
      }
      rlo[k] = lo;
      const std::size_t rowFloats = sz(s.planes) * n;
      float* hb = grow(S.hb[k], rowFloats * sz(hi - lo + 1));
      grow(S.vb[k], rowFloats);
      for (int r = lo; r <= hi; ++r) {
        float* dst = hb + rowFloats * sz(r - lo);
        resampleRowH(s.c->ptr<u8>(r), 4, s, w, S.tmp, dst);
        if (s.planes == 6) resampleRowH(s.e->ptr<u8>(r), 2, s, w, S.tmp, dst + 4 * n);
      }
    }
  }
  // FXAA's luma rows y0 - 1 .. y1 (clamped), each padded by one texel at both ends.
  const std::size_t lstride = n + 2;
  float* luma = nullptr;
  if (fxaa) {
    luma = grow(S.luma, lstride * sz(y1 - y0 + 2));
    for (int r = y0 - 1; r <= y1; ++r) {
      float* l = luma + lstride * sz(r - (y0 - 1)) + 1;
      lumaRow(sharp.ptr<u8>(std::clamp(r, 0, h - 1)), w, l);
      l[-1] = l[0];
      l[w] = l[w - 1];
    }
  }
  float* c0 = grow(S.c0, 4 * n);
  float* e0buf = grow(S.e0, n);
  float* e3buf = grow(S.e3, 2 * n);
  u8* edge = grow(S.edge, n);
  u8* planes = grow(S.planes, 3 * n);
  const bool e2 = emphasis.type() == CV_32FC2;

  for (int y = y0; y < y1; ++y) {
    // c0: the sharp texel, or FXAA.
    const u8* sp = sharp.ptr<u8>(y);
    sharpPlanes(sp, w, c0);
    if (fxaa) {
      const float* Ln = luma + lstride * sz(y - y0) + 1;  // row y - 1
      const float* Lc = Ln + lstride;
      const float* Ls = Lc + lstride;
      fxaaEdges(Ln, Lc, Ls, w, edge);
      fxaaRow(sharp, y, Ln, Lc, Ls, edge, c0);
    }
    // E * coverage here, and the emphasis Ebg reads (the sharp one when nothing blurs).
    const float* e0 = e0buf;
    const float* e3 = e3buf;
    if (e2) {
      const float* ep = emphasis.ptr<float>(y);
      for (int x = 0; x < w; ++x) e0buf[x] = ep[2 * x];
      if (!blurs)
        for (int x = 0; x < w; ++x) e3buf[x + w] = ep[2 * x + 1];
    } else {
      e0 = emphasis.ptr<float>(y);
      if (!blurs)
        for (int x = 0; x < w; ++x) e3buf[x + w] = static_cast<float>(sp[4 * x + 3]) * kU8ToFloat;
    }
    if (!blurs) std::copy(e0, e0 + w, e3buf);
    // The levels at this row.
    const float* L[kBlurLevels + 1] = {};
    if (blurs) {
      for (int k = 1; k <= kBlurLevels; ++k) {
        const LevelSampler& s = sampler[k];
        const std::size_t rowFloats = sz(s.planes) * n;
        const float* hb = S.hb[k].data();
        auto row = [&](int r) { return hb + rowFloats * sz(r - rlo[k]); };
        float* v = S.vb[k].data();
        if (s.fixed8) {
          const Fixed8Tap& t = s.fy[sz(y)];
          verticalLerp8(row(t.i0), row(t.i1), static_cast<float>(t.f), rowFloats, v);
          L[k] = v;
        } else if (s.ty.n == 1) {
          L[k] = row(s.ty.idx[sz(y)]);
        } else {
          const int* ri = s.ty.idx.data() + sz(y) * 4;
          verticalTaps4(row(ri[0]), row(ri[1]), row(ri[2]), row(ri[3]), s.ty.w.data() + sz(y) * 4,
                        rowFloats, v);
          L[k] = v;
        }
      }
      e3 = L[kBlurLevels] + 4 * n;
    }
    const float* pg = paper ? paper->ptr<float>(y) : nullptr;
    u8* pb = planes;
    u8* pgn = planes + n;
    u8* pr = planes + 2 * n;
    if (blurs) {
      if (paper)
        shadeBlurPaper(w, P, c0, L[1], L[2], L[3], e3, e0, pg, pb, pgn, pr);
      else
        shadeBlur(w, P, c0, L[1], L[2], L[3], e3, e0, pg, pb, pgn, pr);
    } else {
      if (paper)
        shadePaper(w, P, c0, nullptr, nullptr, nullptr, e3, e0, pg, pb, pgn, pr);
      else
        shadePlain(w, P, c0, nullptr, nullptr, nullptr, e3, e0, pg, pb, pgn, pr);
    }
    interleaveBGR(pb, pgn, pr, w, out.ptr<u8>(y));
  }
}

ColourComposite::ColourComposite() : impl_(std::make_unique<Impl>()) {}
ColourComposite::~ColourComposite() = default;

void ColourComposite::run(const cv::Mat& sharp, const cv::Mat& emphasis, const style::Style& st,
                          const CompositeOptions& o, cv::Mat& out) {
  SF_CHECK(!sharp.empty());
  SF_CHECK(sharp.type() == CV_8UC4);
  SF_CHECK(emphasis.type() == CV_32FC1 || emphasis.type() == CV_32FC2);
  SF_CHECK(sharp.size() == emphasis.size());
  const auto t0 = std::chrono::steady_clock::now();
  Impl& I = *impl_;
  const int W = sharp.cols, H = sharp.rows;
  I.prepareGeometry(W, H);
  const bool blurs = styleBlurs(st.blur);
  if (blurs) I.buildLevels(sharp, emphasis);
  const auto t1 = std::chrono::steady_clock::now();

  const cv::Mat* paper = I.paperFor(st, W, H);
  ShadeParams P;
  P.blur = blurLevelCoeffs(st.blur);
  P.desat = transferCoeffs(st.desaturation);
  P.fade = transferCoeffs(st.fade);
  P.bg[0] = st.background.r;
  P.bg[1] = st.background.g;
  P.bg[2] = st.background.b;
  P.weakest = std::min(st.e0, st.e1);
  P.paperOpacity = st.paperOpacity;
  out.create(H, W, CV_8UC3);
  constexpr int kBand = 24;
  const int bands = (H + kBand - 1) / kBand;
  tbb::parallel_for(
      tbb::blocked_range<int>(0, bands, 1),
      [&](const tbb::blocked_range<int>& br) {
        for (int b = br.begin(); b < br.end(); ++b)
          I.compositeBand(b * kBand, std::min(H, (b + 1) * kBand), sharp, emphasis, blurs, o.fxaa,
                          P, paper, out);
      },
      tbb::simple_partitioner());
  const auto t2 = std::chrono::steady_clock::now();
  timings_.levelsMs = msBetween(t0, t1);
  timings_.compositeMs = msBetween(t1, t2);
  timings_.totalMs = msBetween(t0, t2);
}

namespace detail {
void downsample(const cv::Mat& colour, const cv::Mat& emphasis, cv::Mat& colourOut,
                cv::Mat& emphasisOut) {
  downsamplePass(colour, emphasis, colourOut, emphasisOut);
}
void blur(const cv::Mat& colour, const cv::Mat& emphasis, float sigma, bool horizontal,
          cv::Mat& colourOut, cv::Mat& emphasisOut) {
  blurPass(colour, emphasis, sigma, horizontal, colourOut, emphasisOut);
}
}  // namespace detail

}  // namespace sf::colour
