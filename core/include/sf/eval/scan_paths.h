// Pictures of where viewers looked (Cole et al. 2006, Fig. 7: "tracked eye-movements follow the
// emphasis"): each viewer's fixation path drawn over its stimulus, and a predicted fixation
// density (sf/eval/proxy_viewer.h) as a heat map over it.
#pragma once

#include <span>

#include <opencv2/core.hpp>

#include "sf/eval/fixations.h"

namespace sf::eval {

// The stimulus (8-bit BGR) washed toward white by a third, so that the marks read, then per path
// (one colour per path, in order) its saccades as lines and its fixations as discs whose area
// follows the time each counts for in E_f (a duration, or the time to the next fixation). Points
// off the picture are not drawn.
cv::Mat drawScanPaths(const cv::Mat& stimulus, std::span<const FixationPath> paths);

// The stimulus with a density (CV_32F, its size, any positive scale) over it as a heat map (the
// turbo colour map, blue to red, 65 % opaque at the peak); nothing is drawn where the density is
// below a tenth of its peak.
cv::Mat drawDensity(const cv::Mat& stimulus, const cv::Mat& density);

}  // namespace sf::eval
