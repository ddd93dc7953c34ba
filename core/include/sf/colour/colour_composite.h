// Cole et al. 2006, §3.2: the colour pass's blur pyramid and composite on the CPU — the
// production twin of the GL passes "2. blur pyramid" and "3. composite" of
// gl/src/backend_gl.cpp (gl/shaders/downsample.frag, blur.frag, composite.frag), for
// software GL, where those passes cost several times more. The same algorithm, fetch for fetch:
//   - the pyramid of sf/colour/blur_levels.h: 2x downsamples (a bilinear fetch at the coarse
//     texel's centre: a 2x2 box for even sizes), separable Gaussians (blur.frag's pairs of taps
//     merged into bilinear fetches, radius ceil(3 sigma)), clamp-to-edge, each pass written to
//     8 bits as GL's RGBA8 / RG8 targets (the sharp E, GL's RG16F, is filtered in float);
//   - the composite per pixel: FXAA on the sharp image (optional), E from the sharp E and the
//     most blurred level's emphasis, the hat-weighted blend of the levels (composite.frag's
//     B-spline as written, half a texel off the textbook one, for the level flagged cubic;
//     bilinear otherwise), un-premultiply, desaturation D(E), fade F(E), background, paper
//     (GL's tile, repeat and filtering), 8-bit output with GL's rounding — the per-pixel maths
//     in composite.frag's own words (sf/colour/composite_math.h, which both compile);
//   - GL is bottom-up, the images here top-first: every position is computed in GL's
//     orientation, so FXAA's diagonals and direction and the paper grain are GL's exactly;
//   - fetches from 8-bit textures are Mesa llvmpipe's unorm8 bilinear (8.8 fixed-point
//     coordinates, 8-bit lerps): on software GL this output equals GL's to within one 8-bit
//     step and is mostly identical (tests/gl/cpu_composite_test.cpp); a GPU filters with more
//     precision and differs from either by less than a step per fetch.
// 1280x720 with blur, FXAA and paper: 6-8 ms on 2 cores (AVX2; ~12 ms with SSE2 only).
//
// Unlike sf/colour/colour_effects.h (the full-resolution reference that checks the maths), this
// builds the levels at the resolutions the GL pass uses.
#pragma once

#include <memory>

#include <opencv2/core.hpp>

#include "sf/style/style.h"

namespace sf::colour {

struct CompositeOptions {
  bool fxaa = true;  // FXAA on the sharp level (the GL pass does it when msaa == 1)
  // The caller promises that `sharp` equals the last run()'s (a focus change with the camera
  // fixed changes the emphasis alone): the colour levels of the blur pyramid are kept and only its
  // emphasis levels and the composite are computed. The output is the full run's, byte for byte.
  // Without colour levels of this size from before (the first run, a change of size, a run
  // without blur since a run that did not promise it), the run is a full one. FXAA's output is
  // kept the same way (up to kKeptFxaaBytes, 16 bytes a pixel: every run with FXAA writes it, a
  // full one too, ~5 % of a 720p composite) and not computed again.
  bool sameColour = false;
};

// The most memory a ColourComposite keeps FXAA's output in: 48 MB, 3 million pixels (1080p's
// 2 million fit); a larger frame computes FXAA in every run.
constexpr double kKeptFxaaBytes = 48e6;

struct CompositeTimings {
  double levelsMs = 0;     // the blur pyramid (GL's stage 2)
  double compositeMs = 0;  // the composite, paper included (GL's stage 3)
  double totalMs = 0;
  bool colourLevelsKept = false;  // the pyramid's colour levels were the last run's
  bool fxaaKept = false;          // the sharp level after FXAA was the last run's
};

// Reusable: keeps its level buffers, per-size tables, row scratch and the paper texture (and its
// filtered grain per size) between frames; a frame of an unchanged size allocates only a few
// small tables. One run() at a time per instance; it runs on oneTBB (bands of rows).
class ColourComposite {
 public:
  ColourComposite();
  ~ColourComposite();
  ColourComposite(const ColourComposite&) = delete;
  ColourComposite& operator=(const ColourComposite&) = delete;

  // sharp: CV_8UC4 RGBA premultiplied by coverage (alpha = coverage * 255), top row first.
  // emphasis: CV_32F E * coverage (coverage is then sharp's alpha / 255), or CV_32FC2
  //   (E * coverage, coverage) as GL's RG16F emphasis target holds it. Same size as sharp.
  // out: CV_8UC3 BGR, top row first (reallocated only when its size or type differ).
  void run(const cv::Mat& sharp, const cv::Mat& emphasis, const style::Style& st,
           const CompositeOptions& o, cv::Mat& out);
  cv::Mat run(const cv::Mat& sharp, const cv::Mat& emphasis, const style::Style& st,
              const CompositeOptions& o = {}) {
    cv::Mat out;
    run(sharp, emphasis, st, o, out);
    return out;
  }

  // Stage times of the last run().
  const CompositeTimings& timings() const { return timings_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  CompositeTimings timings_;
};

namespace detail {
// The single passes (exposed for tests against GL's downsample.frag / blur.frag). colour: CV_8UC4
// RGBA; emphasis: CV_8UC2, CV_32FC2, or CV_32F with coverage = colour alpha / 255. The outputs
// are CV_8UC4 + CV_8UC2 (GL's RGBA8 + RG8 targets).
// 2x downsample: a bilinear fetch at each coarse texel's centre; size ceil(w / 2) x ceil(h / 2).
void downsample(const cv::Mat& colour, const cv::Mat& emphasis, cv::Mat& colourOut,
                cv::Mat& emphasisOut);
// One direction of the separable Gaussian (sigma in texels), same size.
void blur(const cv::Mat& colour, const cv::Mat& emphasis, float sigma, bool horizontal,
          cv::Mat& colourOut, cv::Mat& emphasisOut);
}  // namespace detail

}  // namespace sf::colour
