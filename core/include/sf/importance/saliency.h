// Automatic importance maps (Chen et al., §IV.A) from classic fixation-predicting saliency
// models implemented from their papers (Judd et al.'s learned model, which the paper uses, needs
// the MIT1003 data set and is not reproduced):
//  - Boolean Map Saliency (Zhang & Sclaroff, ICCV 2013, §3; whitened colour channels as in their
//    TPAMI 2016 version): threshold each whitened CIE Lab channel at evenly spaced levels; in
//    every Boolean map (and its complement) the surrounded regions attract attention; the
//    attention maps are dilated, averaged and smoothed. Beyond the paper, for a map of subjects
//    rather than of fixations: surroundedness is soft (a region keeps exp(-BndCon²/2σ²) of its
//    weight, BndCon its boundary connectivity, Zhu et al., CVPR 2014), so a subject that the frame
//    cuts is kept; regions under about 1 % of the frame are damped and a map counts by how much of
//    it is one region, in place of BMS's L2 normalisation (which favours small regions).
//  - Spectral residual (Hou & Zhang, CVPR 2007) through OpenCV's cv::saliency: a fast preview.
// Both get an explicit, mild centre prior, S' = S * ((1 - w) + w * G(x)), G an anisotropic
// Gaussian about the image centre, and are then stretched to the subject (beyond the paper): the
// mean of the map's Otsu background goes to 0 and that of its Otsu foreground to 1.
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
  float borderSigma = 1.f;    // soft surroundedness: σ of exp(-BndCon²/2σ²) (Zhu et al.: 1);
                              // 0 = BMS's hard rule (a region touching the border is dropped)
  float blurFraction = 0.04f; // final Gaussian smoothing, sigma as a fraction of the width
  float centrePrior = 0.3f;   // 0 = none, 1 = saliency fully multiplied by the centre Gaussian
  float centreSigma = 0.35f;  // of the centre Gaussian, as a fraction of width and height
  bool equalize = true;       // stretch: the Otsu background's mean to 0, the foreground's to 1
  float gamma = 1.f;          // then I^gamma: below 1 lifts the weaker salient regions
};

// I(x) in [0, 1], CV_32F, the image's size. The image is 8-bit BGR (1 or 4 channels converted).
Result<cv::Mat> computeSaliency(const cv::Mat& image, const SaliencyOptions& options = {});

// The centre prior alone: G(x) in [0, 1] (1 at the centre).
cv::Mat centrePriorMap(const cv::Size& size, float sigmaFraction);

}  // namespace sf::importance
