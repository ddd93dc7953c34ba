// The emphasis bands of Cole et al. 2006, Figure 2, over a frame: where E is at the focus's value
// e0 (f <= d0), in the transition (d0 < f < d1) and at the far value e1 (f >= d1). The studio
// tints its viewport with them while d0 or d1 is dragged (issue 14); the worker draws the tint,
// so the UI thread only shows it.
#pragma once

#include <opencv2/core.hpp>

namespace sf::studio {

enum class EmphasisBand { Focus, Transition, Far };

// The band of one emphasis value, for the transfer from e0 (at the focus) to e1 (beyond d1), in
// either order; values within 1e-3 of (e1 - e0) of an end count as that end.
EmphasisBand bandOf(float emphasis, float e0, float e1);

// The tint of each band (BGR): green at the focus, amber in the transition, blue beyond d1.
cv::Vec3b bandColour(EmphasisBand b);

// bgr (CV_8UC3) blended 60/40 with its bands' colours, as BGRA (CV_8UC4, alpha 255). Without an
// emphasis of bgr's size (CV_32FC1), bgr itself as BGRA.
cv::Mat tintByEmphasisBands(const cv::Mat& bgr, const cv::Mat& emphasis, float e0, float e1);

}  // namespace sf::studio
