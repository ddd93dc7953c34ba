#include "sf/importance/importance_spec.h"

#include "sf/base/strings.h"

namespace sf::importance {

namespace {
std::string whereOf(const std::string& text) { return "--importance " + text; }
}  // namespace

Result<ImportanceSpec> parseImportanceSpec(const std::string& text) {
  const auto colon = text.find(':');
  const std::string kind = toLower(text.substr(0, colon));
  const std::string arg = colon == std::string::npos ? std::string() : text.substr(colon + 1);
  ImportanceSpec s;
  s.text = text;
  if (kind == "saliency") {
    s.kind = SourceKind::Saliency;
    auto model = parseSaliencyModel(arg);
    if (!model) return Error::at(whereOf(text), model.error().message);
    s.saliency = *model;
  } else if (kind == "radial" || kind == "linear" || kind == "symmetric" || kind == "symmetrical") {
    s.kind = SourceKind::Gradient;
    auto g = parseGradientText(text);
    if (!g) return Error::at(whereOf(text), g.error().message);
    s.gradient = *g;
  } else if (kind == "strokes" || kind == "map") {
    s.kind = kind == "strokes" ? SourceKind::Strokes : SourceKind::Map;
    s.file = arg;
  } else {
    return Error::at(whereOf(text), "unknown importance \"" + kind +
                                        "\" (saliency, radial:, linear:, symmetric:, strokes:FILE, map:FILE)");
  }
  return s;
}

Result<std::vector<ImportanceSpec>> parseImportanceSpecs(const std::vector<std::string>& texts) {
  std::vector<ImportanceSpec> specs;
  for (const auto& t : texts) {
    SF_ASSIGN(auto s, parseImportanceSpec(t));
    specs.push_back(std::move(s));
  }
  return specs;
}

Result<cv::Mat> importanceOf(const ImportanceSpec& s, const cv::Mat& image, const ImportanceContext& c) {
  switch (s.kind) {
    case SourceKind::Saliency: {
      SaliencyOptions o;
      o.model = s.saliency;
      o.centrePrior = c.centrePrior;
      auto r = computeSaliency(image, o);
      if (!r) return Error::at(whereOf(s.text), r.error().message);
      return r;
    }
    case SourceKind::Gradient: {
      auto g = placeGradient(s.gradient, image.size());
      if (!g) return Error::at(whereOf(s.text), g.error().message);
      return makeGradient(*g, image.size());
    }
    case SourceKind::Strokes: {
      SF_ASSIGN(auto strokes, loadStrokes(s.file, c.styleNames, image.size()));
      return makeStrokeMap(strokes, c.levels, image.size());
    }
    case SourceKind::Map:
      return loadImportanceMap(s.file, image.size());
  }
  return Error::at(whereOf(s.text), "internal: an importance kind without a maker");
}

Result<cv::Mat> frameImportance(const std::vector<ImportanceSpec>& specs, const cv::Mat& image,
                                const ImportanceContext& c) {
  if (specs.empty()) return Error{"--importance: no importance source given"};
  cv::Mat I;
  for (const auto& s : specs) {
    SF_ASSIGN(cv::Mat m, importanceOf(s, image, c));
    if (I.empty()) I = m;
    else {
      SF_ASSIGN(I, combineMaps(I, m, c.combine));
    }
  }
  if (c.refine != RefineKind::None) {
    auto r = refine(c.refine, I, image);
    if (!r) return Error::at("--refine", r.error().message);
    I = *r;
  }
  return I;
}

}  // namespace sf::importance
