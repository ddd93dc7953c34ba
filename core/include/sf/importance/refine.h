// Chen et al., §IV.A: refining an automatic importance map against the image — cross-bilateral
// filtering (eq. 2) and averaging within mean-shift segments (eq. 3).
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "sf/base/result.h"

namespace sf::importance {

enum class RefineKind { None, CrossBilateral, Segments };
Result<RefineKind> parseRefine(const std::string& name);  // "none", "cbf", "segments"

struct RefineOptions {
  // Eq. 2: spatial and range sigmas (range in 8-bit colour levels, Euclidean in BGR).
  float sigmaSpatialPx = 6.f;
  float sigmaRange = 20.f;
  // Eq. 3: mean-shift spatial window and colour window (cv::pyrMeanShiftFiltering).
  float meanShiftSpatialPx = 8.f;
  float meanShiftColour = 16.f;
  int minSegmentPx = 40;  // smaller segments join their neighbour (at working size)
  // Both run at most at this width (the map is upsampled afterwards; 0 = full size).
  int workingWidthPx = 640;
};

// Eq. 2: I^c(x) = sum_y G_s(|x - y|) G_r(|C(x) - C(y)|) I(y) / K^c(x).
Result<cv::Mat> refineCrossBilateral(const cv::Mat& importance, const cv::Mat& image,
                                     const RefineOptions& o = {});
// Eq. 3: I^s(x) = mean of I over the pixels with x's segment label.
Result<cv::Mat> refineSegments(const cv::Mat& importance, const cv::Mat& image,
                               const RefineOptions& o = {});
// The mean-shift labels themselves (CV_32S), for tests and figures.
Result<cv::Mat> meanShiftLabels(const cv::Mat& image, const RefineOptions& o, int* count = nullptr);

Result<cv::Mat> refine(RefineKind kind, const cv::Mat& importance, const cv::Mat& image,
                       const RefineOptions& o = {});

}  // namespace sf::importance
