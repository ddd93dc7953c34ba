// Cole et al. 2006, §3.2: one direction of the blur pyramid's separable Gaussian on the CPU —
// gl/shaders/blur.frag: the discrete Gaussian exp(-i^2 / 2 sigma^2), i in [-ceil(3 sigma),
// ceil(3 sigma)], normalised, clamp-to-edge, each pair of taps merged into one bilinear fetch at
// i + w1 / w — computed as the shader does, fetch for fetch.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "composite_kernels.h"

namespace sf::colour::kernels {

namespace {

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

}  // namespace

void blurPass(const cv::Mat& c, const cv::Mat& e, float sigma, bool horizontal, cv::Mat& cOut,
              cv::Mat& eOut, bool colour) {
  const int w = c.cols, h = c.rows;
  if (colour) cOut.create(h, w, CV_8UC4);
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
        if (colour) {
          loadColourRow(c, y, A + pad * 4);
          padRow(A, w, 4, pad);
          blurRowH(A + pad * 4, w, 4, true, kern, hp, V);
          storeScaled(V, w * 4, invSum, cOut.ptr<u8>(y));
        }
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
      for (int pass = colour ? 0 : 1; pass < 2; ++pass) {  // colour, emphasis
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

}  // namespace sf::colour::kernels
