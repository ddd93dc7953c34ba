// Chen et al., §V.B, edge-preserving smoothing with a spatially varying kernel, in one pass.
//
// The style is defined as before: a pixel of weight w blends the two kernel levels that
// bracket it, S = (1 - f) B_k0 + f B_k0+1 with w K = k0 + f, where B_k is the bilateral filter
// of diameter d_k = round(k D / K) (the identity below d = 3). Instead of filtering whole tiles
// at every level a tile needs (cv::bilateralFilter three times), each pixel evaluates only its
// own two levels, sharing the taps: the colour weight of a tap is computed once and feeds both
// levels' sums (their spatial weights differ). Pixels of zero weight are not filtered at all.
//
// The filter is cv::bilateralFilter's definition: radius d / 2 (a disc), spatial sigma d / 2,
// colour weight exp(-s^2 / 2 sigma_c^2) with s the L1 distance of the BGR values, reflect-101
// borders at the image's edges. The colour weight uses a polynomial exp (relative error below
// 1e-5), and the sums are float: results differ from cv::bilateralFilter by rounding only.
//
// Taps are the outer loop and a chunk of up to 32 pixels of a row the inner one, so the
// compiler vectorises it; it is compiled for AVX-512 / AVX2 / baseline and picked at run time.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

#include "style_eval.h"

namespace sf::compose::detail {

namespace {

constexpr int kChunk = 32;
constexpr int kBlock = 64;        // blocks of kBlock x kBlock pixels share one planar copy
constexpr int kMaxLevels = 17;

struct Level {
  int radius = 0;                 // 0: the identity
  std::vector<float> sw;          // (2R + 1)^2 spatial weights (0 outside the disc)
};

struct ChunkArgs {
  const float* c[3];              // centre pixels of the chunk in the planes
  int stride;
  int n;                          // pixels in the chunk
  int R;                          // tap window half-size for this chunk
  int rmax2;                      // largest radius^2 among the chunk's levels
  int nLev;
  const float* sw[kMaxLevels];    // spatial tables of the levels to accumulate (full (2Rt+1)^2)
  int swStride;                   // row length of those tables (2 Rt + 1)
  int swCentre;                   // index of the centre tap
  float colourCoeff;              // -0.5 / sigma_c^2
  float* acc;                     // nLev x 4 x kChunk: weight, B, G, R sums
};

// exp(e) for e <= 0 (clamped at -80) as 2^t: t rounded to an integer n by the 1.5 * 2^23 trick
// (no float-to-int conversion, so the loop vectorises), 2^(t - n) by a degree-6 polynomial
// (relative error below 1e-5), 2^n put into the float's exponent.
inline float expNeg(float e) {
  constexpr float kMagic = 12582912.f;
  const float t = std::max(e, -80.f) * 1.44269504f;  // t in [-116, 0]
  const float r = t + kMagic;
  const float f = t - (r - kMagic);                   // in [-0.5, 0.5]
  float p = 1.3534167e-4f;
  p = p * f + 1.3392977e-3f;
  p = p * f + 9.6183968e-3f;
  p = p * f + 5.5503937e-2f;
  p = p * f + 2.4022648e-1f;
  p = p * f + 6.9314718e-1f;
  p = p * f + 1.f;
  const std::int32_t n = std::bit_cast<std::int32_t>(r) - std::bit_cast<std::int32_t>(kMagic);
  return p * std::bit_cast<float>((n + 127) << 23);
}

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
void accumulateChunk(const ChunkArgs& a) {
  const int n = a.n;
  std::fill_n(a.acc, std::max(a.nLev, 2) * 4 * kChunk, 0.f);
  alignas(64) float cw[kChunk];
  const float* __restrict cb = a.c[0];
  const float* __restrict cg = a.c[1];
  const float* __restrict cr = a.c[2];
  const float cc = a.colourCoeff;
  for (int dy = -a.R; dy <= a.R; ++dy) {
    for (int dx = -a.R; dx <= a.R; ++dx) {
      if (dx * dx + dy * dy > a.rmax2) continue;
      const int off = dy * a.stride + dx;
      const float* __restrict nb = cb + off;
      const float* __restrict ng = cg + off;
      const float* __restrict nr = cr + off;
      const int tap = a.swCentre + dy * a.swStride + dx;
      if (a.nLev == 1) {  // one level (a uniform filter, or pixels between the identity and it)
        const float s0 = a.sw[0][tap];
        float* __restrict W0 = a.acc;
        float* __restrict B0 = W0 + kChunk;
        float* __restrict G0 = B0 + kChunk;
        float* __restrict R0 = G0 + kChunk;
        for (int i = 0; i < n; ++i) {
          const float s = std::fabs(nb[i] - cb[i]) + std::fabs(ng[i] - cg[i]) + std::fabs(nr[i] - cr[i]);
          const float w0 = expNeg(s * s * cc) * s0;
          W0[i] += w0;
          B0[i] += w0 * nb[i];
          G0[i] += w0 * ng[i];
          R0[i] += w0 * nr[i];
        }
        continue;
      }
      if (a.nLev == 2) {  // the usual case: one loop computes the colour weight and both sums
        const float s0 = a.sw[0][tap];
        const float s1 = a.nLev == 2 ? a.sw[1][tap] : 0.f;
        float* __restrict W0 = a.acc;
        float* __restrict B0 = W0 + kChunk;
        float* __restrict G0 = B0 + kChunk;
        float* __restrict R0 = G0 + kChunk;
        float* __restrict W1 = R0 + kChunk;
        float* __restrict B1 = W1 + kChunk;
        float* __restrict G1 = B1 + kChunk;
        float* __restrict R1 = G1 + kChunk;
        for (int i = 0; i < n; ++i) {
          const float s = std::fabs(nb[i] - cb[i]) + std::fabs(ng[i] - cg[i]) + std::fabs(nr[i] - cr[i]);
          const float c = expNeg(s * s * cc);
          const float w0 = c * s0, w1 = c * s1;
          W0[i] += w0;
          B0[i] += w0 * nb[i];
          G0[i] += w0 * ng[i];
          R0[i] += w0 * nr[i];
          W1[i] += w1;
          B1[i] += w1 * nb[i];
          G1[i] += w1 * ng[i];
          R1[i] += w1 * nr[i];
        }
        continue;
      }
      for (int i = 0; i < n; ++i) {
        const float s = std::fabs(nb[i] - cb[i]) + std::fabs(ng[i] - cg[i]) + std::fabs(nr[i] - cr[i]);
        cw[i] = expNeg(s * s * cc);
      }
      for (int l = 0; l < a.nLev; ++l) {
        const float sw = a.sw[l][tap];
        if (sw == 0.f) continue;
        float* __restrict W = a.acc + l * 4 * kChunk;
        float* __restrict B = W + kChunk;
        float* __restrict G = B + kChunk;
        float* __restrict Rr = G + kChunk;
        for (int i = 0; i < n; ++i) {
          const float w = cw[i] * sw;
          W[i] += w;
          B[i] += w * nb[i];
          G[i] += w * ng[i];
          Rr[i] += w * nr[i];
        }
      }
    }
  }
}

struct Scratch {
  std::vector<float> planes;      // 3 planes of the padded block
  std::vector<int> colMap;
  std::vector<float> acc;
};
Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

}  // namespace

void bilateralVarying(const cv::Mat& img, const cv::Rect& rect, const BilateralOptions& o, int K,
                      const cv::Mat& weight, int uniformDiameter, cv::Mat& out) {
  CV_Assert(img.type() == CV_8UC3);
  out.create(rect.size(), CV_8UC3);
  // Levels: diameters 0, D/K, ..., D (varying), or the one uniform diameter.
  std::vector<int> diam;
  if (weight.empty()) {
    diam.push_back(uniformDiameter);
  } else {
    CV_Assert(weight.type() == CV_32F && weight.size() == rect.size() && K >= 1 && K < kMaxLevels);
    for (int k = 0; k <= K; ++k)
      diam.push_back(static_cast<int>(std::lround(static_cast<float>(k) / static_cast<float>(K) *
                                                  static_cast<float>(o.diameterPx))));
  }
  const int nl = static_cast<int>(diam.size());
  int R = 0;
  std::vector<Level> lev(static_cast<std::size_t>(nl));
  for (int k = 0; k < nl; ++k) {
    const int d = diam[static_cast<std::size_t>(k)];
    lev[static_cast<std::size_t>(k)].radius = d < 3 ? 0 : d / 2;
    R = std::max(R, lev[static_cast<std::size_t>(k)].radius);
  }
  if (R == 0) {  // every level is the identity
    img(rect).copyTo(out);
    return;
  }
  const int side = 2 * R + 1;
  for (int k = 0; k < nl; ++k) {
    Level& L = lev[static_cast<std::size_t>(k)];
    if (L.radius == 0) continue;
    const double sigma = diam[static_cast<std::size_t>(k)] / 2.0;
    const double coeff = -0.5 / (sigma * sigma);
    L.sw.assign(static_cast<std::size_t>(side * side), 0.f);
    for (int dy = -L.radius; dy <= L.radius; ++dy)
      for (int dx = -L.radius; dx <= L.radius; ++dx) {
        const double r = std::sqrt(static_cast<double>(dx * dx + dy * dy));
        if (r > L.radius) continue;
        L.sw[static_cast<std::size_t>((dy + R) * side + dx + R)] =
            static_cast<float>(std::exp(r * r * coeff));
      }
  }
  const float colourCoeff = static_cast<float>(-0.5 / (static_cast<double>(o.sigmaColor) * o.sigmaColor));

  Scratch& sc = scratch();
  sc.acc.resize(static_cast<std::size_t>(std::max(nl, 2) * 4 * kChunk));
  for (int by = 0; by < rect.height; by += kBlock) {
    const int bh = std::min(kBlock, rect.height - by);
    for (int bx = 0; bx < rect.width; bx += kBlock) {
      const int bw = std::min(kBlock, rect.width - bx);
      // The block's pixels need (k0, k1, f); skip the block if none has weight.
      bool any = weight.empty();
      for (int y = 0; y < bh && !any; ++y) {
        const float* wp = weight.ptr<float>(by + y) + bx;
        for (int x = 0; x < bw; ++x)
          if (wp[x] > 0.f) {
            any = true;
            break;
          }
      }
      if (!any) {
        img(cv::Rect(rect.x + bx, rect.y + by, bw, bh)).copyTo(out(cv::Rect(bx, by, bw, bh)));
        continue;
      }
      // Planar float copy of the block padded by R, reflect-101 at the image's edges.
      const int pw = bw + 2 * R, ph = bh + 2 * R;
      sc.planes.resize(static_cast<std::size_t>(3 * pw * ph));
      sc.colMap.resize(static_cast<std::size_t>(pw));
      for (int x = 0; x < pw; ++x)
        sc.colMap[static_cast<std::size_t>(x)] =
            cv::borderInterpolate(rect.x + bx + x - R, img.cols, cv::BORDER_REFLECT_101);
      float* P0 = sc.planes.data();
      float* P1 = P0 + pw * ph;
      float* P2 = P1 + pw * ph;
      for (int y = 0; y < ph; ++y) {
        const int sy = cv::borderInterpolate(rect.y + by + y - R, img.rows, cv::BORDER_REFLECT_101);
        const uchar* s = img.ptr<uchar>(sy);
        float* q0 = P0 + y * pw;
        float* q1 = P1 + y * pw;
        float* q2 = P2 + y * pw;
        for (int x = 0; x < pw; ++x) {
          const uchar* p = s + 3 * sc.colMap[static_cast<std::size_t>(x)];
          q0[x] = p[0];
          q1[x] = p[1];
          q2[x] = p[2];
        }
      }
      for (int y = 0; y < bh; ++y) {
        const float* wp = weight.empty() ? nullptr : weight.ptr<float>(by + y) + bx;
        const uchar* src = img.ptr<uchar>(rect.y + by + y) + 3 * (rect.x + bx);
        uchar* dst = out.ptr<uchar>(by + y) + 3 * bx;
        for (int x0 = 0; x0 < bw; x0 += kChunk) {
          const int n = std::min(kChunk, bw - x0);
          int k0s[kChunk], k1s[kChunk];
          float fs[kChunk];
          int lo = nl, hi = -1;
          for (int i = 0; i < n; ++i) {
            int k0 = 0, k1 = 0;
            float f = 0.f;
            if (!wp) {
              k0 = k1 = 0;
            } else if (wp[x0 + i] > 0.f) {
              const float t = wp[x0 + i] * static_cast<float>(K);
              k0 = static_cast<int>(t);
              if (k0 >= K) {
                k0 = K;
              } else {
                f = t - static_cast<float>(k0);
              }
              k1 = f > 0.f ? k0 + 1 : k0;
            } else {
              k0 = k1 = -1;  // zero weight: not filtered
            }
            k0s[i] = k0;
            k1s[i] = k1;
            fs[i] = f;
            if (k0 >= 0) {
              lo = std::min(lo, k0);
              hi = std::max(hi, k1);
            }
          }
          // Levels to accumulate: the non-identity ones in [lo, hi].
          ChunkArgs a{};
          int slot[kMaxLevels];
          int rmax = 0;
          for (int k = lo; k <= hi; ++k) {
            slot[k] = -1;
            const Level& L = lev[static_cast<std::size_t>(k)];
            if (L.radius == 0) continue;
            slot[k] = a.nLev;
            a.sw[a.nLev++] = L.sw.data();
            rmax = std::max(rmax, L.radius);
          }
          if (a.nLev > 0) {
            const int off = (y + R) * pw + (x0 + R);
            a.c[0] = P0 + off;
            a.c[1] = P1 + off;
            a.c[2] = P2 + off;
            a.stride = pw;
            a.n = n;
            a.R = rmax;
            a.rmax2 = rmax * rmax;
            a.swStride = side;
            a.swCentre = R * side + R;
            a.colourCoeff = colourCoeff;
            a.acc = sc.acc.data();
            accumulateChunk(a);
          }
          const float* acc = sc.acc.data();
          for (int i = 0; i < n; ++i) {
            const uchar* p = src + 3 * (x0 + i);
            uchar* q = dst + 3 * (x0 + i);
            if (k0s[i] < 0) {
              q[0] = p[0];
              q[1] = p[1];
              q[2] = p[2];
              continue;
            }
            float v[2][3];
            const int ks[2] = {k0s[i], k1s[i]};
            for (int j = 0; j < 2; ++j) {
              const int s = slot[ks[j]];
              if (s < 0) {
                for (int c = 0; c < 3; ++c) v[j][c] = p[c];
              } else {
                const float* A = acc + s * 4 * kChunk;
                const float inv = 1.f / A[i];
                for (int c = 0; c < 3; ++c) v[j][c] = A[(c + 1) * kChunk + i] * inv;
              }
            }
            const float f = fs[i];
            for (int c = 0; c < 3; ++c)
              q[c] = cv::saturate_cast<uchar>(v[0][c] + f * (v[1][c] - v[0][c]));
          }
        }
      }
    }
  }
}

}  // namespace sf::compose::detail
