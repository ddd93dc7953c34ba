// Cole et al. 2006, §3.2: ColourComposite, the colour pass's blur pyramid and composite on the
// CPU — GL's stage 2 pass for pass (the downsamples and blurs of sf/colour/blur_levels.h's plan
// into the same targets) and stage 3 in bands of rows on oneTBB, with the per-size tables, the
// paper texture and its grain kept between frames. The kernels are in the files that
// composite_kernels.h lists.
#include "sf/colour/colour_composite.h"

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "composite_kernels.h"
#include "sf/base/check.h"
#include "sf/colour/blur_levels.h"
#include "sf/colour/paper.h"

namespace sf::colour {

using kernels::LevelSampler;
using kernels::ShadeParams;
using kernels::grow;
using kernels::sz;
using kernels::u8;

namespace {

double msBetween(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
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
  // downC, scratchC and levelC hold the colour levels of the last run's sharp image, this size.
  bool colourLevels = false;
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
  // The sharp level after FXAA (c0's 4 planes per row, W x H), kept for runs that promise the
  // same sharp image (a focus change, the camera fixed): FXAA reads only the sharp colour.
  static constexpr std::size_t kFxaaBytesPerPixel = 4 * sizeof(float);
  std::vector<float> fxaaC0;
  bool fxaaC0Valid = false;  // holds the last run's sharp image at this size
  tbb::enumerable_thread_specific<BandScratch> scratch;

  void prepareGeometry(int w, int h);
  const cv::Mat* paperFor(const style::Style& st, int w, int h);
  void buildLevels(const cv::Mat& sharp, const cv::Mat& emphasis, bool colour);
  // fxaa: None, Compute (c0 with FXAA, kept in fxaaC0 when `keep`), Kept (c0 read from fxaaC0).
  enum class Fxaa { None, Compute, Kept };
  void compositeBand(int y0, int y1, const cv::Mat& sharp, const cv::Mat& emphasis, bool blurs,
                     Fxaa fxaa, bool keep, const ShadeParams& P, const cv::Mat* paper, cv::Mat& out);
};

void ColourComposite::Impl::prepareGeometry(int w, int h) {
  if (w == W && h == H) return;
  W = w;
  H = h;
  colourLevels = false;
  fxaaC0Valid = false;
  plan = planBlurLevels(h);
  for (int k = 1; k <= kBlurLevels; ++k)
    kernels::prepareLevelSampler(sampler[k], plan.level[k], k == kBlurLevels, w, h);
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
  const kernels::PaperGrain grain(paperTex, w, h, inv);
  paperG.create(h, w, CV_32F);
  tbb::parallel_for(tbb::blocked_range<int>(0, h, 16), [&](const tbb::blocked_range<int>& r) {
    for (int y = r.begin(); y < r.end(); ++y) grain.row(y, paperG.ptr<float>(y));
  });
  gKind = st.paperTexture;
  gScale = st.paperScale;
  gW = w;
  gH = h;
  return &paperG;
}

// GL's stage 2, pass for pass: the running source is downsampled and blurred into the targets of
// the plan; each level reads the running source as it stands after its passes. colour = false:
// the emphasis passes alone (the colour targets hold the same sharp image's levels).
void ColourComposite::Impl::buildLevels(const cv::Mat& sharp, const cv::Mat& emphasis,
                                        bool colour) {
  auto log2i = [](int factor) { return factor == 4 ? 2 : factor == 2 ? 1 : 0; };
  const cv::Mat* srcC = &sharp;
  const cv::Mat* srcE = &emphasis;
  int srcFactor = 1;
  for (int k = 1; k <= kBlurLevels; ++k) {
    const BlurLevel& L = plan.level[k];
    for (int d = 0; d < L.downsamples; ++d) {
      const int i = log2i(srcFactor * 2);
      kernels::downsamplePass(*srcC, *srcE, downC[i], downE[i], colour);
      srcC = &downC[i];
      srcE = &downE[i];
      srcFactor *= 2;
    }
    if (L.sigmaTexels > 0.f) {
      const int i = log2i(L.factor);
      kernels::blurPass(*srcC, *srcE, L.sigmaTexels, true, scratchC[i], scratchE[i], colour);
      kernels::blurPass(scratchC[i], scratchE[i], L.sigmaTexels, false, levelC[k], levelE[k],
                        colour);
      srcC = &levelC[k];
      srcE = &levelE[k];
    }
    sampler[k].c = srcC;
    sampler[k].e = srcE;
  }
}

// GL's stage 3 for the output rows [y0, y1).
void ColourComposite::Impl::compositeBand(int y0, int y1, const cv::Mat& sharp,
                                          const cv::Mat& emphasis, bool blurs, Fxaa fxaa, bool keep,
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
      int lo = 0, hi = -1;
      kernels::levelRowRange(s, y0, y1, lo, hi);
      rlo[k] = lo;
      const std::size_t rowFloats = sz(s.planes) * n;
      float* hb = grow(S.hb[k], rowFloats * sz(hi - lo + 1));
      grow(S.vb[k], rowFloats);
      for (int r = lo; r <= hi; ++r) {
        float* dst = hb + rowFloats * sz(r - lo);
        kernels::resampleRowH(s.c->ptr<u8>(r), 4, s, w, S.tmp, dst);
        if (s.planes == 6) kernels::resampleRowH(s.e->ptr<u8>(r), 2, s, w, S.tmp, dst + 4 * n);
      }
    }
  }
  // FXAA's luma rows y0 - 1 .. y1 (clamped), each padded by one texel at both ends.
  const std::size_t lstride = n + 2;
  float* luma = nullptr;
  if (fxaa == Fxaa::Compute) {
    luma = grow(S.luma, lstride * sz(y1 - y0 + 2));
    for (int r = y0 - 1; r <= y1; ++r)
      kernels::fxaaLumaRow(sharp.ptr<u8>(std::clamp(r, 0, h - 1)), w,
                           luma + lstride * sz(r - (y0 - 1)) + 1);
  }
  float* c0 = grow(S.c0, 4 * n);
  float* e0buf = grow(S.e0, n);
  float* e3buf = grow(S.e3, 2 * n);
  u8* edge = grow(S.edge, n);
  u8* planes = grow(S.planes, 3 * n);
  const bool e2 = emphasis.type() == CV_32FC2;

  for (int y = y0; y < y1; ++y) {
    // c0: the sharp texel, or FXAA (computed, and kept for the next run; or the kept row).
    const u8* sp = sharp.ptr<u8>(y);
    const float* c0row = c0;
    if (fxaa == Fxaa::Kept) {
      c0row = fxaaC0.data() + 4 * n * sz(y);
    } else {
      float* dst = keep ? fxaaC0.data() + 4 * n * sz(y) : c0;
      kernels::sharpRowPlanes(sp, w, dst);
      if (fxaa == Fxaa::Compute) {
        const float* Ln = luma + lstride * sz(y - y0) + 1;  // row y - 1
        const float* Lc = Ln + lstride;
        const float* Ls = Lc + lstride;
        kernels::fxaaRow(sharp, y, Ln, Lc, Ls, edge, dst);
      }
      c0row = dst;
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
        for (int x = 0; x < w; ++x)
          e3buf[x + w] = static_cast<float>(sp[4 * x + 3]) * kernels::kU8ToFloat;
    }
    if (!blurs) std::copy(e0, e0 + w, e3buf);
    // The levels at this row.
    const float* L[kBlurLevels + 1] = {};
    if (blurs) {
      for (int k = 1; k <= kBlurLevels; ++k) {
        const LevelSampler& s = sampler[k];
        L[k] = kernels::levelRowAt(s, S.hb[k].data(), rlo[k], y, sz(s.planes) * n,
                                   S.vb[k].data());
      }
      e3 = L[kBlurLevels] + 4 * n;
    }
    kernels::compositeRow(w, P, blurs, c0row, L, e3, e0, paper ? paper->ptr<float>(y) : nullptr,
                          planes, out.ptr<u8>(y));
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
  if (!o.sameColour) I.colourLevels = false;  // levels of another sharp image
  I.prepareGeometry(W, H);                    // (a new size drops them too)
  const bool blurs = styleBlurs(st.blur);
  const bool keepColour = blurs && I.colourLevels;
  if (blurs) {
    I.buildLevels(sharp, emphasis, !keepColour);
    I.colourLevels = true;
  }
  const auto t1 = std::chrono::steady_clock::now();

  const cv::Mat* paper = I.paperFor(st, W, H);
  ShadeParams P;
  P.blur = blurLevelCoeffs(st.blur).vec();
  P.desat = transferCoeffs(st.desaturation).vec();
  P.fade = transferCoeffs(st.fade).vec();
  P.background = st.background;
  P.weakest = std::min(st.e0, st.e1);
  P.paperOpacity = st.paperOpacity;
  // FXAA's output kept for the next run of the same sharp image, up to kKeptFxaaBytes.
  using Fxaa = Impl::Fxaa;
  const bool keepFxaa = o.fxaa && static_cast<double>(Impl::kFxaaBytesPerPixel) * W * H <= kKeptFxaaBytes;
  const Fxaa fxaa = !o.fxaa                                     ? Fxaa::None
                    : keepFxaa && o.sameColour && I.fxaaC0Valid ? Fxaa::Kept
                                                                : Fxaa::Compute;
  const bool keep = keepFxaa && fxaa == Fxaa::Compute;
  if (keep) I.fxaaC0.resize(4 * sz(W) * sz(H));
  if (!keepFxaa) std::vector<float>().swap(I.fxaaC0);
  out.create(H, W, CV_8UC3);
  constexpr int kBand = 24;
  const int bands = (H + kBand - 1) / kBand;
  tbb::parallel_for(
      tbb::blocked_range<int>(0, bands, 1),
      [&](const tbb::blocked_range<int>& br) {
        for (int b = br.begin(); b < br.end(); ++b)
          I.compositeBand(b * kBand, std::min(H, (b + 1) * kBand), sharp, emphasis, blurs, fxaa,
                          keep, P, paper, out);
      },
      tbb::simple_partitioner());
  I.fxaaC0Valid = keepFxaa;
  const auto t2 = std::chrono::steady_clock::now();
  timings_.fxaaKept = fxaa == Fxaa::Kept;
  timings_.levelsMs = msBetween(t0, t1);
  timings_.compositeMs = msBetween(t1, t2);
  timings_.totalMs = msBetween(t0, t2);
  timings_.colourLevelsKept = keepColour;
}

namespace detail {
void downsample(const cv::Mat& colour, const cv::Mat& emphasis, cv::Mat& colourOut,
                cv::Mat& emphasisOut) {
  kernels::downsamplePass(colour, emphasis, colourOut, emphasisOut);
}
void blur(const cv::Mat& colour, const cv::Mat& emphasis, float sigma, bool horizontal,
          cv::Mat& colourOut, cv::Mat& emphasisOut) {
  kernels::blurPass(colour, emphasis, sigma, horizontal, colourOut, emphasisOut);
}
}  // namespace detail

}  // namespace sf::colour
