// Cole et al. 2006, §3.2: how the CPU composite reads the blur levels — composite.frag's level
// fetches: textureBSpline (the cubic B-spline from 4 bilinear fetches) for the level flagged cubic,
// texture() (llvmpipe's unorm8 bilinear) for the other levels below full resolution, the texels
// themselves at full resolution. Each level row is resampled horizontally to full width once per
// band of output rows, then combined vertically per output row.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "composite_kernels.h"

namespace sf::colour::kernels {

namespace {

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

}  // namespace

void prepareLevelSampler(LevelSampler& s, const BlurLevel& L, bool mostBlurred, int w, int h) {
  const int f = L.factor;
  const int lw = std::max(1, (w + f - 1) / f), lh = std::max(1, (h + f - 1) / f);
  s.planes = mostBlurred ? 6 : 4;
  s.lw = lw;
  s.fixed8 = !L.cubic && f > 1;
  if (s.fixed8) {
    s.fx.resize(sz(w));
    for (int x = 0; x < w; ++x) s.fx[sz(x)] = fixed8Tap(x, w, lw);
    s.fy.resize(sz(h));
    for (int y = 0; y < h; ++y) s.fy[sz(y)] = fixed8TapMirrored(y, h, lh);
  } else {
    if (L.cubic) {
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

void levelRowRange(const LevelSampler& s, int y0, int y1, int& lo, int& hi) {
  lo = 1 << 30;
  hi = -1;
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

const float* levelRowAt(const LevelSampler& s, const float* hb, int rlo, int y,
                        std::size_t rowFloats, float* v) {
  auto row = [&](int r) { return hb + rowFloats * sz(r - rlo); };
  if (s.fixed8) {
    const Fixed8Tap& t = s.fy[sz(y)];
    verticalLerp8(row(t.i0), row(t.i1), static_cast<float>(t.f), rowFloats, v);
    return v;
  }
  if (s.ty.n == 1) return row(s.ty.idx[sz(y)]);
  const int* ri = s.ty.idx.data() + sz(y) * 4;
  verticalTaps4(row(ri[0]), row(ri[1]), row(ri[2]), row(ri[3]), s.ty.w.data() + sz(y) * 4,
                rowFloats, v);
  return v;
}

}  // namespace sf::colour::kernels
