// Chen et al., §III eq. 1 and §V: C(x) = sum_i W_i(x) S_i(x, I) / sum_i W_i(x), with W_i the hat
// weights of eq. 8 (levels.h) and S_i the spatially varying styles of §V.B (styles.h).
//
// Lazy evaluation: with hat weights at most two styles are non-zero at a pixel, so the image is
// cut into tiles and each tile computes only the styles whose weight is non-zero somewhere in
// it — and, for kernel styles, only the kernel sizes its weights need. Tiles run in parallel
// (oneTBB).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "sf/base/result.h"
#include "sf/compose/levels.h"
#include "sf/compose/styles.h"

namespace sf::compose {

struct ComposeOptions {
  std::vector<StyleKind> styles;  // S_0 (most important) ... S_{N-1}
  std::vector<float> levels;      // E_0 > ... > E_{N-1}; empty = evenly spaced
  StyleSettings settings;
  int tileSizePx = 128;
  // A kernel style is evaluated at kernelSteps + 1 kernel sizes (0, 1/k, ..., 1 of its full
  // size) and each pixel blends the two that bracket its weight (as Cole et al. blend
  // pre-blurred copies).
  int kernelSteps = 3;
};

// The levels a composition uses: options.levels, or evenly spaced ones when that is empty.
std::vector<float> levelsOf(const ComposeOptions& options);

// What the lazy evaluation did (for tests and benchmarks).
struct ComposeReport {
  int tiles = 0;
  std::vector<int> tilesPerStyle;   // tiles in which style i was evaluated
  std::vector<int> kernelEvals;     // kernel-size evaluations per style, over all tiles
};

// The composition. `image` must be 8-bit BGR (1 or 4 channels are converted); `importance`
// CV_32F in [0, 1] with the image's size. Errors name the problem (empty image, size mismatch,
// levels, ...).
Result<cv::Mat> compose(const StyleInput& input, const cv::Mat& importance,
                        const ComposeOptions& options, ComposeReport* report = nullptr);
Result<cv::Mat> compose(const cv::Mat& image, const cv::Mat& importance,
                        const ComposeOptions& options, ComposeReport* report = nullptr);

// One style on its own, S(x) with its kernel driven by `weight` (CV_32F in [0, 1], the image's
// size): the layer that compose() blends (§V.B, Fig. 4's bottom rows).
Result<cv::Mat> renderStyle(StyleKind kind, const StyleInput& input, const cv::Mat& weight,
                            const StyleSettings& settings = {}, int kernelSteps = 3);

// The weight map W_i of style i (eq. 8), for figures and tests.
cv::Mat weightMap(const cv::Mat& importance, const std::vector<float>& levels, std::size_t i);

// The importance map shown as the paper does (Fig. 3, middle column): one colour per style,
// blended with the weights (first style red, last blue).
cv::Mat visualizeLevels(const cv::Mat& importance, const std::vector<float>& levels);

}  // namespace sf::compose
