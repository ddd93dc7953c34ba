#include "sf/focus/focus.h"

#include <algorithm>
#include <cmath>

#include "sf/base/check.h"
#include "sf/base/strings.h"

namespace sf::focus {

const char* focusModelName(FocusModel m) {
  switch (m) {
    case FocusModel::Segmentation: return "segment";
    case FocusModel::FocalPlane: return "plane";
    case FocusModel::Point2D: return "2d";
    case FocusModel::Point3D: return "3d";
  }
  return "?";
}

Focus focusOrCentre(const std::optional<Focus>& given, const scene::Scene& s) {
  if (given) return *given;
  Focus f;
  f.model = FocusModel::Point3D;
  f.point = s.bounds.centre();
  return f;
}

Result<FocusFrame> makeFocusFrame(const Focus& f, const scene::Scene& s, const scene::Camera& cam,
                                  int width, int height) {
  if (!std::isfinite(f.point.x) || !std::isfinite(f.point.y) || !std::isfinite(f.point.z) ||
      !std::isfinite(f.point2d.x) || !std::isfinite(f.point2d.y))
    return Error{"focus: the focus point must be finite"};
  for (const auto& rule : f.segments)
    if (!(rule.value >= 0.f && rule.value <= 1.f))
      return Error{"focus: the value of \"" + rule.pattern + "\" must be a finite number in [0, 1]"};
  if (!(f.segmentDefault >= 0.f && f.segmentDefault <= 1.f))
    return Error{"focus: the default value must be a finite number in [0, 1]"};
  FocusFrame ff;
  ff.model = f.model;
  ff.point = f.point;
  ff.pointPx = glm::vec2(f.point2d.x * static_cast<float>(width), f.point2d.y * static_cast<float>(height));
  ff.viewDir = cam.viewDir();
  ff.modelDiameter = std::max(s.diameter(), 1e-6f);
  ff.imageDiameterPx = std::sqrt(static_cast<float>(width) * static_cast<float>(width) +
                                 static_cast<float>(height) * static_cast<float>(height));
  if (f.model == FocusModel::Segmentation) {
    ff.componentFocus.assign(s.components.size(), f.segmentDefault);
    std::vector<bool> assigned(s.components.size(), false);
    for (const auto& rule : f.segments) {
      bool any = false;
      for (std::size_t i = 0; i < s.components.size(); ++i) {
        const auto& c = s.components[i];
        if (globMatch(rule.pattern, c.name) || globMatch(rule.pattern, c.meshName) ||
            globMatch(rule.pattern, c.materialName)) {
          any = true;
          if (!assigned[i]) ff.componentFocus[i] = rule.value;  // first matching rule wins
          assigned[i] = true;
        }
      }
      if (!any && rule.pattern != "*") {
        std::vector<std::string> names;
        for (const auto& c : s.components) names.push_back(c.name);
        auto near = nearestWord(rule.pattern, names);
        return Error{"focus: no component matches \"" + rule.pattern + "\"" +
                     (near ? " (did you mean \"" + *near + "\"?)" : "") +
                     "; `stylefocus info MODEL` lists the components"};
      }
    }
  }
  return ff;
}

float focusValue(const FocusFrame& ff, const glm::vec3& p, const glm::vec2& pixel,
                 std::uint32_t component) {
  switch (ff.model) {
    case FocusModel::Segmentation:
      return component < ff.componentFocus.size() ? 1.f - ff.componentFocus[component] : 1.f;
    case FocusModel::FocalPlane: return std::abs(glm::dot(p - ff.point, ff.viewDir)) / ff.modelDiameter;
    case FocusModel::Point2D: return glm::length(pixel - ff.pointPx) / ff.imageDiameterPx;
    case FocusModel::Point3D: return glm::length(p - ff.point) / ff.modelDiameter;
  }
  return 0.f;
}

float transferT(float f, const EmphasisParams& e) {
  if (e.d1 <= e.d0) return f <= e.d0 ? 0.f : 1.f;
  return std::clamp((f - e.d0) / (e.d1 - e.d0), 0.f, 1.f);
}

float emphasis(float f, const EmphasisParams& e) {
  float T = transferT(f, e);
  return (1.f - T) * e.e0 + T * e.e1;
}

std::vector<float> crossFadeFocusValues(const std::vector<float>& from, const std::vector<float>& to, float u,
                                        const EmphasisParams& e) {
  SF_CHECK_EQ(from.size(), to.size());
  if (u <= 0.f) return from;
  if (u >= 1.f) return to;
  std::vector<float> out(from.size());
  const bool invertible = e.d1 > e.d0 && e.e0 != e.e1;
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (!invertible) {
      out[i] = from[i] + u * (to[i] - from[i]);
      continue;
    }
    // f(p) = 1 − f_i for a component (sf/focus/focus.h), and E(f) = e0 + T(f) (e1 − e0).
    const float ea = emphasis(1.f - from[i], e), eb = emphasis(1.f - to[i], e);
    if (ea == eb) {  // the same emphasis all the way
      out[i] = from[i] + u * (to[i] - from[i]);
      continue;
    }
    const float T = std::clamp((ea + u * (eb - ea) - e.e0) / (e.e1 - e.e0), 0.f, 1.f);
    out[i] = std::clamp(1.f - (e.d0 + T * (e.d1 - e.d0)), 0.f, 1.f);
  }
  return out;
}

namespace {
// Coordinates of focus points: finite, and small enough that squared distances stay finite in
// float arithmetic.
constexpr double kMaxCoordinate = 1e18;
bool coordinatesOk(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x) && std::fabs(x) <= kMaxCoordinate; });
}
}  // namespace

Result<Focus> parseFocus(const std::string& text) {
  auto colon = text.find(':');
  if (colon == std::string::npos)
    return Error{"--focus \"" + text + "\": expected 3d:X,Y,Z | 2d:U,V | plane:X,Y,Z | segment:PATTERN=F,..."};
  std::string kind = toLower(text.substr(0, colon)), rest = text.substr(colon + 1);
  Focus f;
  if (kind == "3d" || kind == "plane") {
    auto v = parseNumberList(rest, 3);
    if (!v) return Error{"--focus " + kind + ": expected three numbers X,Y,Z, got \"" + rest + "\""};
    if (!coordinatesOk(*v))
      return Error{"--focus " + text + ": the coordinates must be finite numbers (at most 1e18 in size)"};
    f.model = kind == "3d" ? FocusModel::Point3D : FocusModel::FocalPlane;
    f.point = glm::vec3((*v)[0], (*v)[1], (*v)[2]);
    return f;
  }
  if (kind == "2d") {
    auto v = parseNumberList(rest, 2);
    if (!v) return Error{"--focus 2d: expected U,V (fractions of the image from the top left), got \"" + rest + "\""};
    if (!allFinite(*v)) return Error{"--focus " + text + ": U and V must be finite numbers in [0, 1]"};
    if (!((*v)[0] >= 0 && (*v)[0] <= 1 && (*v)[1] >= 0 && (*v)[1] <= 1))
      return Error{"--focus 2d: U and V must lie in [0, 1], got \"" + rest + "\""};
    f.model = FocusModel::Point2D;
    f.point2d = glm::vec2((*v)[0], (*v)[1]);
    return f;
  }
  if (kind == "segment") {
    f.model = FocusModel::Segmentation;
    for (const auto& part : split(rest, ',')) {
      auto eq = part.rfind('=');
      std::string pat = trim(part.substr(0, eq));
      std::optional<double> val = eq == std::string::npos ? std::optional<double>(1.0) : parseDouble(part.substr(eq + 1));
      if (val && !std::isfinite(*val))
        return Error{"--focus segment: \"" + part + "\": the focus value must be a finite number in [0, 1]"};
      if (pat.empty() || !val || !(*val >= 0 && *val <= 1))
        return Error{"--focus segment: \"" + part + "\" should be PATTERN=F with F in [0, 1]"};
      if (pat == "*") f.segmentDefault = static_cast<float>(*val);
      else f.segments.push_back({pat, static_cast<float>(*val)});
    }
    if (f.segments.empty()) return Error{"--focus segment: name at least one component pattern"};
    return f;
  }
  return Error{"--focus: unknown focus model \"" + kind + "\" (use 3d, 2d, plane or segment)"};
}

std::string focusToString(const Focus& f) {
  char buf[160];
  switch (f.model) {
    case FocusModel::Point3D:
    case FocusModel::FocalPlane:
      std::snprintf(buf, sizeof buf, "%s:%g,%g,%g", focusModelName(f.model), f.point.x, f.point.y, f.point.z);
      return buf;
    case FocusModel::Point2D:
      std::snprintf(buf, sizeof buf, "2d:%g,%g", f.point2d.x, f.point2d.y);
      return buf;
    case FocusModel::Segmentation: {
      std::string s = "segment:";
      for (std::size_t i = 0; i < f.segments.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%g", f.segments[i].value);
        s += (i ? "," : "") + f.segments[i].pattern + "=" + buf;
      }
      std::snprintf(buf, sizeof buf, "%g", f.segmentDefault);
      return s + ",*=" + buf;
    }
  }
  return "";
}

}  // namespace sf::focus
