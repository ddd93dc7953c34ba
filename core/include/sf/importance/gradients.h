// Chen et al., §IV.B: importance maps made by the user — radial, linear and symmetrical
// gradients from a line segment x_B -> x_E (eqs. 4-6), and strokes of circles, each tagged with
// a style, interpolated by eq. 7.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/base/result.h"

namespace sf::importance {

enum class GradientKind { Radial, Linear, Symmetric };

// Two points in pixels (x right, y down; pixel centres at integer coordinates).
struct GradientSpec {
  GradientKind kind = GradientKind::Radial;
  cv::Point2f begin;  // x_B
  cv::Point2f end;    // x_E
};

// Eq. 4: I = 1 - c(|x - x_B| / |x_E - x_B|); eq. 5: I = 1 - c(t); eq. 6: I = |1 - 2 c(t)|, with
// t = (x - x_B).(x_E - x_B) / |x_E - x_B|^2 and c clamping to [0, 1]. CV_32F, `size`.
Result<cv::Mat> makeGradient(const GradientSpec& spec, const cv::Size& size);

// "radial:X0,Y0,X1,Y1" (also linear:, symmetric:) as written, before it meets an image: the two
// points are pixels, or fractions of the width and height when all four numbers lie in [0, 1].
struct GradientText {
  GradientKind kind = GradientKind::Radial;
  cv::Point2f begin, end;  // as written
  bool fractions = false;  // all four in [0, 1]
};
// Checks the kind, the count, finiteness and range of the numbers and that the points differ.
Result<GradientText> parseGradientText(const std::string& text);
// The points in pixels on an image of `size` (so "radial:0.5,0.5,1,1" is centred).
Result<GradientSpec> placeGradient(const GradientText& g, const cv::Size& size);
// parseGradientText, then placeGradient.
Result<GradientSpec> parseGradient(const std::string& text, const cv::Size& size);

// Strokes (eq. 7): each circle belongs to a style; D(x, j) is the distance from x to the nearest
// circle of style j (distance to the centre minus the radius, 0 inside), and
//   I(x) = sum_i E_i prod_{j != i} D(x, j) / sum_i prod_{j != i} D(x, j)
// over the styles that have strokes. Inside a circle of style i, I = E_i exactly.
struct Circle {
  cv::Point2f centre;
  float radius = 0.f;
};
struct Stroke {
  int style = 0;  // index into the style list (whose level E_i it takes)
  std::vector<Circle> circles;
};
Result<cv::Mat> makeStrokeMap(const std::vector<Stroke>& strokes, const std::vector<float>& levels,
                              const cv::Size& size);

// A strokes file:
//   {"strokes": [{"style": "lines" | 2, "circles": [[x, y, r], ...]}, ...]}
// `style` is an index into `styleNames` or one of its names (the first match). Coordinates in
// pixels, or — when every number lies in [0, 1] — fractions of width and height (radii of the
// image diagonal).
Result<std::vector<Stroke>> loadStrokes(const std::string& path,
                                        const std::vector<std::string>& styleNames,
                                        const cv::Size& size);
Result<std::vector<Stroke>> parseStrokes(const std::string& jsonText, const std::string& where,
                                         const std::vector<std::string>& styleNames,
                                         const cv::Size& size);

}  // namespace sf::importance
