// The importance sources a user names (Chen et al., §IV) — "saliency[:bms|spectral]",
// "radial:X0,Y0,X1,Y1" (also linear:, symmetric:), "strokes:FILE", "map:FILE" — parsed once into
// typed specs, and one frame's importance map made from a list of them: each source at the
// frame's size, combined in order, then refined against the frame.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/base/result.h"
#include "sf/importance/gradients.h"
#include "sf/importance/map_io.h"
#include "sf/importance/refine.h"
#include "sf/importance/saliency.h"

namespace sf::importance {

enum class SourceKind { Saliency, Gradient, Strokes, Map };

struct ImportanceSpec {
  std::string text;  // as given; errors start "--importance <text>: "
  SourceKind kind = SourceKind::Saliency;
  SaliencyModel saliency = SaliencyModel::BooleanMap;  // Saliency
  GradientText gradient;                               // Gradient
  std::string file;                                    // Strokes, Map (read for each frame)
};

// "kind:arg", the kind case-insensitive. Everything that does not need the image is checked
// here: the kind, the saliency model, a gradient's numbers.
Result<ImportanceSpec> parseImportanceSpec(const std::string& text);
Result<std::vector<ImportanceSpec>> parseImportanceSpecs(const std::vector<std::string>& texts);

// What making a frame's map needs besides the specs and the frame.
struct ImportanceContext {
  std::vector<std::string> styleNames;  // a strokes file may name its styles
  std::vector<float> levels;            // E_i of each style: a stroke's value (eq. 7)
  float centrePrior = 0.3f;             // saliency's centre prior weight, in [0, 1]
  CombineOp combine = CombineOp::Multiply;
  RefineKind refine = RefineKind::None;
};

// One source's map for `image` (8-bit BGR): CV_32F in [0, 1], the image's size.
Result<cv::Mat> importanceOf(const ImportanceSpec& spec, const cv::Mat& image, const ImportanceContext& c);
// Every source's map, combined left to right with c.combine, then refined (errors of the
// refinement start "--refine: "). At least one spec.
Result<cv::Mat> frameImportance(const std::vector<ImportanceSpec>& specs, const cv::Mat& image,
                                const ImportanceContext& c);

}  // namespace sf::importance
