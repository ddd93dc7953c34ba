// Cole et al. 2006, §3.2: FXAA on the sharp level of the CPU composite — composite.frag's fxaa()
// (after Lottes 2009, the 'console' variant): the luma of the four diagonal neighbours flags the
// pixels on an edge, and those blend the sharp image along the edge's direction (llvmpipe's
// unorm8 bilinear fetches), all in GL's orientation.
#include <algorithm>
#include <cmath>

#include "composite_kernels.h"
#include "sf/colour/composite_math.h"

namespace sf::colour::kernels {

namespace {

SF_SIMD_CLONES void lumaRow(const u8* __restrict p, int W, float* __restrict l) {
  for (int x = 0; x < W; ++x)
    l[x] = glsl::luminance(glm::vec3(static_cast<float>(p[4 * x]) * kU8ToFloat,
                                     static_cast<float>(p[4 * x + 1]) * kU8ToFloat,
                                     static_cast<float>(p[4 * x + 2]) * kU8ToFloat));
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
void fxaaFlagged(const cv::Mat& sharp, int y, const float* Ln, const float* Lc, const float* Ls,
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
    const float lB = glsl::luminance(glm::vec3(b[0], b[1], b[2]));
    const float* pick = (lB < lMin || lB > lMax) ? a : b;
    for (int ch = 0; ch < 4; ++ch) c0[x + ch * W] = pick[ch];
  }
}

}  // namespace

void fxaaLumaRow(const u8* rgba, int W, float* l) {
  lumaRow(rgba, W, l);
  l[-1] = l[0];
  l[W] = l[W - 1];
}

void fxaaRow(const cv::Mat& sharp, int y, const float* Ln, const float* Lc, const float* Ls,
             u8* edge, float* c0) {
  fxaaEdges(Ln, Lc, Ls, sharp.cols, edge);
  fxaaFlagged(sharp, y, Ln, Lc, Ls, edge, c0);
}

}  // namespace sf::colour::kernels
