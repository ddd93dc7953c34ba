// Chen et al., §IV.B: radial, linear and symmetrical gradients (eqs. 4-6) and the stroke
// interpolation of eq. 7 (distance to each style's nearest circle).
#include "sf/importance/gradients.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "sf/base/atomic_file.h"
#include "sf/base/json_input.h"
#include "sf/base/strings.h"

namespace sf::importance {

namespace {
constexpr double kMaxGradientCoordinate = 1e7;  // pixels: far beyond any image, squares stay finite
inline float clamp01(float v) { return v < 0.f ? 0.f : (v > 1.f ? 1.f : v); }
}  // namespace

Result<cv::Mat> makeGradient(const GradientSpec& g, const cv::Size& size) {
  if (size.width <= 0 || size.height <= 0) return Error{"cannot make a gradient for an empty image"};
  if (!std::isfinite(g.begin.x) || !std::isfinite(g.begin.y) || !std::isfinite(g.end.x) || !std::isfinite(g.end.y))
    return Error{"the gradient's points must be finite"};
  const cv::Point2f d = g.end - g.begin;
  const float len2 = d.dot(d);
  if (!(len2 > 0.f)) return Error{"the gradient's two points coincide"};
  const float len = std::sqrt(len2);
  cv::Mat I(size, CV_32F);
  for (int y = 0; y < size.height; ++y) {
    float* p = I.ptr<float>(y);
    for (int x = 0; x < size.width; ++x) {
      const cv::Point2f v(static_cast<float>(x) - g.begin.x, static_cast<float>(y) - g.begin.y);
      switch (g.kind) {
        case GradientKind::Radial:  // eq. 4
          p[x] = 1.f - clamp01(std::sqrt(v.dot(v)) / len);
          break;
        case GradientKind::Linear:  // eq. 5
          p[x] = 1.f - clamp01(v.dot(d) / len2);
          break;
        case GradientKind::Symmetric:  // eq. 6
          p[x] = std::fabs(1.f - 2.f * clamp01(v.dot(d) / len2));
          break;
      }
    }
  }
  return I;
}

Result<GradientText> parseGradientText(const std::string& text) {
  auto colon = text.find(':');
  if (colon == std::string::npos)
    return Error{"expected radial:X0,Y0,X1,Y1 (or linear:, symmetric:)"};
  std::string kind = toLower(text.substr(0, colon));
  GradientText g;
  if (kind == "radial") g.kind = GradientKind::Radial;
  else if (kind == "linear") g.kind = GradientKind::Linear;
  else if (kind == "symmetric" || kind == "symmetrical") g.kind = GradientKind::Symmetric;
  else return Error{"unknown gradient \"" + kind + "\" (radial, linear or symmetric)"};
  auto nums = parseNumberList(text.substr(colon + 1), 4);
  if (!nums) return Error{"expected four numbers X0,Y0,X1,Y1"};
  const auto& v = *nums;
  if (!allFinite(v)) return Error{"the coordinates must be finite numbers"};
  if (std::any_of(v.begin(), v.end(), [](double a) { return std::fabs(a) > kMaxGradientCoordinate; }))
    return Error{"the coordinates must lie within +-1e7 pixels"};
  g.fractions = std::all_of(v.begin(), v.end(), [](double a) { return a >= 0 && a <= 1; });
  g.begin = {static_cast<float>(v[0]), static_cast<float>(v[1])};
  g.end = {static_cast<float>(v[2]), static_cast<float>(v[3])};
  if (g.begin == g.end) return Error{"the two points coincide"};
  return g;
}

Result<GradientSpec> placeGradient(const GradientText& t, const cv::Size& size) {
  // Fractions of the image's extent; a one-pixel-wide image still spans one pixel, so that the
  // two points stay apart on it.
  const float sx = t.fractions ? static_cast<float>(std::max(1, size.width - 1)) : 1.f;
  const float sy = t.fractions ? static_cast<float>(std::max(1, size.height - 1)) : 1.f;
  GradientSpec g;
  g.kind = t.kind;
  g.begin = {t.begin.x * sx, t.begin.y * sy};
  g.end = {t.end.x * sx, t.end.y * sy};
  if (g.begin == g.end) return Error{"the two points coincide"};
  return g;
}

Result<GradientSpec> parseGradient(const std::string& text, const cv::Size& size) {
  SF_ASSIGN(GradientText t, parseGradientText(text));
  return placeGradient(t, size);
}

Result<cv::Mat> makeStrokeMap(const std::vector<Stroke>& strokes, const std::vector<float>& levels,
                              const cv::Size& size) {
  if (size.width <= 0 || size.height <= 0) return Error{"cannot make strokes for an empty image"};
  // The styles that have strokes, with their circles.
  std::vector<int> styles;
  std::vector<std::vector<Circle>> circles;
  for (const auto& s : strokes) {
    if (s.style < 0 || static_cast<std::size_t>(s.style) >= levels.size())
      return Error{"a stroke names style " + std::to_string(s.style) + " but there are " +
                   std::to_string(levels.size()) + " styles"};
    auto it = std::find(styles.begin(), styles.end(), s.style);
    std::size_t j = static_cast<std::size_t>(it - styles.begin());
    if (it == styles.end()) {
      styles.push_back(s.style);
      circles.emplace_back();
    }
    for (const auto& c : s.circles) circles[j].push_back(c);
  }
  if (styles.empty()) return Error{"no strokes given"};
  const std::size_t m = styles.size();
  cv::Mat I(size, CV_32F);
  std::vector<double> D(m);
  for (int y = 0; y < size.height; ++y) {
    float* p = I.ptr<float>(y);
    for (int x = 0; x < size.width; ++x) {
      std::size_t inside = m;
      for (std::size_t j = 0; j < m; ++j) {
        double best = std::numeric_limits<double>::infinity();
        for (const auto& c : circles[j]) {
          const double dx = x - c.centre.x, dy = y - c.centre.y;
          best = std::min(best, std::sqrt(dx * dx + dy * dy) - c.radius);
        }
        D[j] = std::max(0.0, best);
        if (D[j] == 0.0 && inside == m) inside = j;
      }
      if (inside < m) {  // inside a circle: that style's level (the other products vanish)
        p[x] = levels[static_cast<std::size_t>(styles[inside])];
        continue;
      }
      // Eq. 7, divided through by prod_j D_j: weight_i = 1 / D_i (same ratio, no overflow).
      double num = 0, den = 0;
      for (std::size_t i = 0; i < m; ++i) {
        const double w = 1.0 / D[i];
        num += w * levels[static_cast<std::size_t>(styles[i])];
        den += w;
      }
      p[x] = static_cast<float>(num / den);
    }
  }
  return I;
}

Result<std::vector<Stroke>> parseStrokes(const std::string& text, const std::string& where,
                                         const std::vector<std::string>& styleNames,
                                         const cv::Size& size) {
  SF_ASSIGN(nlohmann::json j, parseJsonText(text, where));
  if (!j.is_object() || !j.contains("strokes") || !j["strokes"].is_array())
    return Error::at(where, "expected {\"strokes\": [{\"style\": ..., \"circles\": [[x, y, r], ...]}]}");
  // Line of the k-th stroke's text, for messages: the k-th "style" key after "strokes".
  auto locOf = [&](std::size_t k) {
    std::size_t p = text.find("\"strokes\"");
    for (std::size_t i = 0; i <= k && p != std::string::npos; ++i) p = text.find("\"style\"", p + 1);
    if (p == std::string::npos) return where + ": stroke " + std::to_string(k);
    int line = 1;
    for (std::size_t i = 0; i < p; ++i) line += text[i] == '\n';
    return where + ":" + std::to_string(line) + ": stroke " + std::to_string(k);
  };
  std::vector<Stroke> out;
  const auto& arr = j["strokes"];
  // Every number must be finite (1e999 reads as infinity) and within +-1e7 pixels.
  for (std::size_t k = 0; k < arr.size(); ++k) {
    const auto& s = arr[k];
    if (s.is_object() && s.contains("circles") && s["circles"].is_array())
      for (const auto& c : s["circles"])
        if (c.is_array())
          for (const auto& v : c)
            if (v.is_number() && !(std::isfinite(v.get<double>()) && std::fabs(v.get<double>()) <= kMaxGradientCoordinate))
              return Error{locOf(k) + ": circle numbers must be finite (within +-1e7 pixels)"};
  }
  // Fractions when every coordinate and radius lies in [0, 1].
  bool fractions = true;
  for (const auto& s : arr)
    if (s.is_object() && s.contains("circles") && s["circles"].is_array())
      for (const auto& c : s["circles"])
        if (c.is_array())
          for (const auto& v : c) fractions = fractions && v.is_number() && v.get<double>() >= 0 && v.get<double>() <= 1;
  const float sx = fractions ? static_cast<float>(std::max(1, size.width - 1)) : 1.f;
  const float sy = fractions ? static_cast<float>(std::max(1, size.height - 1)) : 1.f;
  const float sr = fractions ? std::sqrt(sx * sx + sy * sy) : 1.f;
  for (std::size_t k = 0; k < arr.size(); ++k) {
    const auto& s = arr[k];
    const std::string at = locOf(k);
    if (!s.is_object() || !s.contains("style") || !s.contains("circles") || !s["circles"].is_array())
      return Error{at + ": needs \"style\" and \"circles\""};
    Stroke st;
    if (s["style"].is_number_integer()) {
      // Compared as a JSON number: a huge index must not wrap into range.
      if (!(s["style"] >= 0) || !(s["style"] < styleNames.size()))
        return Error{at + ": style index " + s["style"].dump() + " is out of range (" +
                     std::to_string(styleNames.size()) + " styles)"};
      st.style = s["style"].get<int>();
    } else if (s["style"].is_string()) {
      auto name = s["style"].get<std::string>();
      auto it = std::find(styleNames.begin(), styleNames.end(), name);
      if (it == styleNames.end()) {
        std::string all;
        for (const auto& nm : styleNames) all += (all.empty() ? "" : ", ") + nm;
        return Error{at + ": style \"" + name + "\" is not among the styles used (" + all + ")"};
      }
      st.style = static_cast<int>(it - styleNames.begin());
    } else {
      return Error{at + ": \"style\" must be a style name or index"};
    }
    for (const auto& c : s["circles"]) {
      if (!c.is_array() || c.size() != 3 || !c[0].is_number() || !c[1].is_number() || !c[2].is_number())
        return Error{at + ": each circle is [x, y, radius]"};
      Circle ci;
      ci.centre = {c[0].get<float>() * sx, c[1].get<float>() * sy};
      ci.radius = c[2].get<float>() * sr;
      if (ci.radius < 0) return Error{at + ": a radius is negative"};
      st.circles.push_back(ci);
    }
    if (st.circles.empty()) return Error{at + ": has no circles"};
    out.push_back(std::move(st));
  }
  if (out.empty()) return Error::at(where, "no strokes");
  return out;
}

Result<std::vector<Stroke>> loadStrokes(const std::string& path,
                                        const std::vector<std::string>& styleNames,
                                        const cv::Size& size) {
  SF_ASSIGN(std::string text, readFileText(path));
  return parseStrokes(text, path, styleNames, size);
}

}  // namespace sf::importance
