// Internal: one style evaluated on one tile at one kernel size (Chen et al., §V.B).
#pragma once

#include <opencv2/core.hpp>

#include "sf/compose/styles.h"

namespace sf::compose::detail {

// Whole-image inputs computed once per composition.
struct Guides {
  cv::Mat grey;      // CV_32F in [0, 1]: luminance, for lines from the image
  cv::Mat geometry;  // CV_32FC4 in [0, 1]: normals * 0.5 + 0.5 and normalised depth, or empty
};
Result<Guides> makeGuides(const StyleInput& in, const StyleSettings& s, bool needLines);

// The fraction of the image's CIE Lab chroma the style keeps: 1 - amount for desaturate, 1 for
// the others (enhance sharpens L* only, quantize bands L*, the smoothing styles average colours).
float chromaKept(StyleKind k, const StyleSettings& s);
// Does the style's colour come from the image? Lines on plain paper (paper_mix 0) draw the
// user's ink and paper colours only.
bool takesImageColour(StyleKind k, const StyleSettings& s);
// An 8-bit BGR image with its CIE Lab chroma scaled by `keep` (L* kept; `bgr` itself when
// keep >= 1, the grey of equal luminance when keep <= 0).
cv::Mat scaleChroma(const cv::Mat& bgr, float keep);

// Does the style have a kernel that scales with the weight? (Desaturation and the original
// are per pixel; §V.B: "it's a pixel-wise conversion".)
bool hasKernel(StyleKind k);

// Kernel radius at full weight (how far a tile must read beyond its edges).
int paddingPx(StyleKind k, const StyleSettings& s);

// The style at kernel scale `scale` in [0, 1] (1 = full size from the options, 0 = no kernel)
// on `rect`; returns an 8-bit BGR image of rect's size. Reads up to paddingPx() beyond rect.
cv::Mat evalStyle(StyleKind k, const StyleInput& in, const Guides& g, const StyleSettings& s,
                  const cv::Rect& rect, float scale);

// The bilateral style on `rect` in one pass (bilateral.cpp). With `weight` (CV_32F, rect's
// size) each pixel blends the two of the K + 1 kernel levels that bracket its weight, and a
// pixel of zero weight is left as it is; with `weight` empty every pixel gets the one filter of
// diameter `uniformDiameter`. Writes an 8-bit BGR image of rect's size to `out`.
void bilateralVarying(const cv::Mat& img, const cv::Rect& rect, const BilateralOptions& o, int K,
                      const cv::Mat& weight, int uniformDiameter, cv::Mat& out);

}  // namespace sf::compose::detail
