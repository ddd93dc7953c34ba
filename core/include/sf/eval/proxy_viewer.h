// A saliency model as a stand-in viewer (beyond the papers; ../shared/docs/DESIGN.md,
// "Evaluation"): where no eye tracker exists, a fixation-predicting model's density P (its map
// normalised to sum 1) gives E_s = Σ_x E(x) P(x), the emphasis a predicted viewer looks at — the
// analogue of Cole et al.'s E_f (§4.1). It is a prediction, never gaze. Judge with a model other
// than the one that built an importance map (a composition from BMS saliency is judged with the
// spectral residual).
#pragma once

#include <opencv2/core.hpp>

#include "sf/base/result.h"
#include "sf/importance/saliency.h"

namespace sf::eval {

// The predicted fixation density of an 8-bit BGR image: the model's map without the subject
// stretch (a density, not a mask), with its centre prior, normalised to sum 1. CV_32F.
Result<cv::Mat> predictedFixationDensity(const cv::Mat& image, importance::SaliencyModel model);

// E_s of `image` under `emphasis` (CV_32F, the image's size).
Result<double> proxyEmphasis(const cv::Mat& image, const cv::Mat& emphasis, importance::SaliencyModel model);

// One picture against its control under one E (a composition against its photo, under the
// importance map that made it): each one's density, made once, and its E_s.
struct ProxyPair {
  cv::Mat imageDensity, controlDensity;
  double imageEs = 0, controlEs = 0;
};
// Errors: the control or E not of the image's size, a blank picture (naming which).
Result<ProxyPair> proxyPair(const cv::Mat& image, const cv::Mat& control, const cv::Mat& emphasis,
                            importance::SaliencyModel model);

}  // namespace sf::eval
