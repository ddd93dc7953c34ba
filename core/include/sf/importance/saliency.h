// Automatic importance maps (Chen et al., §IV.A) from classic fixation-predicting saliency
// models implemented from their papers (Judd et al.'s learned model, which the paper uses, needs
// the MIT1003 data set and is not reproduced):
//  - Boolean Map Saliency (Zhang & Sclaroff, ICCV 2013, §3): threshold each CIE Lab channel at
//    evenly spaced levels; in every Boolean map (and its complement) the regions not connected
//    to the image border are "surrounded" and attract attention; the attention maps are
//    dilated, L2-normalised and averaged, then smoothed.
//  - Spectral residual (Hou & Zhang, CVPR 2007) through OpenCV's cv::saliency: a fast preview.
// Both get an explicit, adjustable centre prior: S' = S * ((1 - w) + w * G(x)), G an
// anisotropic Gaussian about the image centre.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "sf/base/result.h"

namespace sf::importance {

enum class SaliencyModel { BooleanMap, SpectralResidual };
Result<SaliencyModel> parseSaliencyModel(const std::string& name);  // "bms", "spectral"

struct SaliencyOptions {
  SaliencyModel model = SaliencyModel::BooleanMap;
  int workingWidthPx = 320;   // the image is analysed at this width (BMS: 400-600 in the paper)
  int thresholdStep = 12;     // BMS: distance between thresholds, in 8-bit channel levels (δ)
  int dilationPx = 5;         // BMS: dilation of each attention map (ω), at working width
  float blurFraction = 0.04f; // final Gaussian smoothing, sigma as a fraction of the width
  float centrePrior = 0.3f;   // 0 = none, 1 = saliency fully multiplied by the centre Gaussian
  float centreSigma = 0.35f;  // of the centre Gaussian, as a fraction of width and height
  bool equalize = true;       // stretch the result to span [0, 1]
  float gamma = 0.6f;         // then I^gamma: below 1 lifts the weaker salient regions
};

// I(x) in [0, 1], CV_32F, the image's size. The image is 8-bit BGR (1 or 4 channels converted).
Result<cv::Mat> computeSaliency(const cv::Mat& image, const SaliencyOptions& options = {});

// The centre prior alone: G(x) in [0, 1] (1 at the centre).
cv::Mat centrePriorMap(const cv::Size& size, float sigmaFraction);

}  // namespace sf::importance
