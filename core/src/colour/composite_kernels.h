// Cole et al. 2006, §3.2: the internals shared by the CPU blur pyramid and composite
// (sf/colour/colour_composite.h), one file a kernel:
//   composite_downsample.cpp  downsample.frag: the 2x downsample
//   composite_blur.cpp        blur.frag: one direction of the separable Gaussian
//   composite_levels.cpp      composite.frag's level fetches: B-spline and bilinear upsampling
//   composite_fxaa.cpp        composite.frag's fxaa(): FXAA on the sharp level
//   composite_paper.cpp       composite.frag's uPaper fetch: the paper grain per pixel
//   composite_pixel.cpp       composite.frag's main(): the per-pixel composite
//   colour_composite.cpp      ColourComposite: the pyramid's passes, bands of rows, timings
// Private to core/src/colour.
//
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
//   A cloned function stays file-local (anonymous namespace); the files call each other through
//   plain functions, a row or a pass at a time. The kernel files whose loops select between float
//   results are compiled without trapping maths (core/src/colour/sources.cmake).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <opencv2/core.hpp>
#include <tbb/enumerable_thread_specific.h>

#include "../base/simd_clones.h"
#include "sf/colour/blur_levels.h"

#if defined(__GNUC__)
#define SF_KERNEL inline __attribute__((always_inline))
#else
#define SF_KERNEL inline
#endif

namespace sf::colour::kernels {

using u8 = std::uint8_t;

constexpr float kU8ToFloat = 1.f / 255.f;  // unorm8 -> float, as llvmpipe: x * (1 / 255)

// Round to nearest even for 0 <= v < 2^22 (GL's float -> unorm conversion rounds so).
inline float rne(float v) { return (v + 8388608.f) - 8388608.f; }
// v in 8-bit units.
inline u8 toU8(float v) {
  return static_cast<u8>(static_cast<int>(rne(std::min(std::max(v, 0.f), 255.f))));
}

inline std::size_t sz(int v) { return static_cast<std::size_t>(v); }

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
inline Fixed8Tap fixed8Tap(int i, int dst, int src) {
  const float u = (static_cast<float>(i) + 0.5f) / static_cast<float>(dst);
  const int fx = static_cast<int>(std::lrint((u * static_cast<float>(src) - 0.5f) * 256.f));
  const int i0 = fx >> 8;  // floor
  return {std::clamp(i0, 0, src - 1), std::clamp(i0 + 1, 0, src - 1), fx & 255};
}
// The same along an image axis that runs opposite to GL's (rows): texels in image order.
inline Fixed8Tap fixed8TapMirrored(int i, int dst, int src) {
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
// Row loaders of the pyramid's passes: a layer's row as floats in 8-bit units (0..255), channels
// interleaved.

inline void loadColourRow(const cv::Mat& c, int y, float* out) {
  const u8* p = c.ptr<u8>(y);
  const int n = c.cols * 4;
  for (int i = 0; i < n; ++i) out[i] = static_cast<float>(p[i]);
}

// (E * coverage, coverage) pairs from CV_8UC2, CV_32FC2, or CV_32F with coverage = alpha.
// `unit`: the value of 1/255 (1: 8-bit units; 1/255: floats in [0, 1]).
inline void loadEmphasisRow(const cv::Mat& c, const cv::Mat& e, int y, float* out,
                            float unit = 1.f) {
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

// Per-thread rows of the pyramid's passes.
struct RowBuffers {
  std::vector<float> a, b, v;
};
inline tbb::enumerable_thread_specific<RowBuffers>& rowBuffers() {
  static tbb::enumerable_thread_specific<RowBuffers> b;
  return b;
}

// ---------------------------------------------------------------------------------------------
// The pyramid's passes: colour c (CV_8UC4) and emphasis e (CV_8UC2, CV_32FC2, or CV_32F with
// coverage from c's alpha) into cOut (CV_8UC4) and eOut (CV_8UC2). colour = false: the emphasis
// alone (cOut is left as it is; c is read for its alpha when e is CV_32F).

// composite_downsample.cpp: downsample.frag, a bilinear fetch at each coarse texel's centre (a
// 2x2 box for even sizes); size ceil(w / 2) x ceil(h / 2).
void downsamplePass(const cv::Mat& c, const cv::Mat& e, cv::Mat& cOut, cv::Mat& eOut,
                    bool colour = true);

// composite_blur.cpp: blur.frag, one direction of the separable Gaussian (sigma in texels).
void blurPass(const cv::Mat& c, const cv::Mat& e, float sigma, bool horizontal, cv::Mat& cOut,
              cv::Mat& eOut, bool colour = true);

// ---------------------------------------------------------------------------------------------
// composite_levels.cpp: how the composite reads the blur levels.

// Sampling tables for the B-spline and full-resolution levels: for each output texel, n source
// texels (clamped) and their weights.
struct Taps {
  int n = 1;
  std::vector<int> idx;  // dst * n
  std::vector<float> w;  // dst * n
};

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

// The tables of level L (the most blurred one also yields its emphasis) for a w x h output.
void prepareLevelSampler(LevelSampler& s, const BlurLevel& L, bool mostBlurred, int w, int h);
// The level rows [lo, hi] that output rows [y0, y1) read.
void levelRowRange(const LevelSampler& s, int y0, int y1, int& lo, int& hi);
// Horizontally resamples one level row (interleaved u8, C channels) into C planes of W floats.
void resampleRowH(const u8* in, int C, const LevelSampler& s, int W, std::vector<float>& tmp,
                  float* out);
// The level at output row y, `rowFloats` floats in [0, 1] (planes of W), from the level rows
// resampled by resampleRowH (level row r at hb + (r - rlo) * rowFloats); v: room for the result,
// which is returned (or a row of hb that holds it as is).
const float* levelRowAt(const LevelSampler& s, const float* hb, int rlo, int y,
                        std::size_t rowFloats, float* v);

// ---------------------------------------------------------------------------------------------
// composite_fxaa.cpp: composite.frag's fxaa().

// FXAA's luma of a sharp RGBA8 row of W texels into l[0, W), the edge texels repeated at l[-1]
// and l[W].
void fxaaLumaRow(const u8* rgba, int W, float* l);
// FXAA for image row y of the sharp image into the planes c0 (which hold the sharp texels): Ln,
// Lc, Ls are the luma rows y - 1, y, y + 1 (clamped; GL's +y is the row above here); edge: room
// for W flags.
void fxaaRow(const cv::Mat& sharp, int y, const float* Ln, const float* Lc, const float* Ls,
             u8* edge, float* c0);

// ---------------------------------------------------------------------------------------------
// composite_paper.cpp: composite.frag's texture(uPaper, gl_FragCoord.xy * uPaperScale) per pixel
// (GL_REPEAT, GL_LINEAR, R8), for an image of w x h and a tile of 1 / inv px.
class PaperGrain {
 public:
  PaperGrain(const cv::Mat& texture, int w, int h, float inv);
  // Image row y: w values in [0, 1].
  void row(int y, float* out) const;

 private:
  const cv::Mat& tex_;
  int h_ = 0;
  float inv_ = 0.f;
  std::vector<Fixed8Tap> cx_;  // per column
};

// ---------------------------------------------------------------------------------------------
// composite_pixel.cpp: composite.frag's main() after the level fetches.

struct ShadeParams {
  glm::vec4 blur{0.f}, desat{0.f}, fade{0.f};  // composite_math.h's transferFn coefficients
  glm::vec3 background{0.f};
  float weakest = 0.f;
  float paperOpacity = 0.f;
};

// The sharp RGBA8 row as 4 planes of W floats in [0, 1].
void sharpRowPlanes(const u8* rgba, int W, float* c0);
// One output row: c0 the sharp level (4 planes), L[1..3] the blurred levels (4 planes; read when
// `blurs`), e3 the most blurred level's (E * coverage, coverage) planes, e0 the sharp E *
// coverage, paper the grain (or nullptr); planes: room for 3 W bytes; out: W BGR texels.
void compositeRow(int W, const ShadeParams& P, bool blurs, const float* c0,
                  const float* const L[kBlurLevels + 1], const float* e3, const float* e0,
                  const float* paper, u8* planes, u8* out);

}  // namespace sf::colour::kernels
