// The focus object of scene files and keyframes (Cole et al. 2006 §3.1's focus models), read and
// written once: see sf/io/focus_json.h.
#include "sf/io/focus_json.h"

#include <algorithm>
#include <cmath>

#include "sf/base/json_input.h"
#include "sf/base/params.h"
#include "sf/base/strings.h"
#include "sf/io/view_text.h"

namespace sf::io {
using nlohmann::json;

namespace {

Result<glm::vec3> pointOf(const json& f, const std::string& m, const FocusFieldError& error) {
  if (!f.contains("point")) return error("", "focus \"" + m + "\" needs \"point\": [x, y, z]");
  const json& p = f["point"];
  if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
    return error("point", "\"focus.point\" must be [x, y, z]");
  for (const auto& v : p)
    if (!isFiniteNumber(v) || std::fabs(v.get<double>()) > static_cast<double>(kMaxCoordinate))
      return error("point", "\"focus.point\" must hold finite numbers (at most 1e18 in size)");
  return glm::vec3(p[0].get<float>(), p[1].get<float>(), p[2].get<float>());
}

// A focus value f_i: a number in [0, 1].
Result<float> valueOf(const json& v, const std::string& field, const std::string& name, const FocusFieldError& error) {
  if (!v.is_number()) return error(field, "\"" + name + "\" must be a number, got " + jsonKind(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) return error(field, "\"" + name + "\" must be a finite number");
  if (!(d >= 0 && d <= 1)) return error(field, "\"" + name + "\" = " + formatNumber(d) + " is out of range [0, 1]");
  return static_cast<float>(d);
}

}  // namespace

Result<focus::Focus> focusFromJson(const json& f, const FocusFieldError& error) {
  if (!f.is_object() || !f.contains("model") || !f["model"].is_string())
    return error("", "\"focus\" needs a \"model\": 3d, 2d, plane or segment");
  const std::vector<std::string> allowed = {"model", "point", "values", "default"};
  for (auto it = f.begin(); it != f.end(); ++it)
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end())
      return error(it.key(), detail::unknownKeyMessage("focus." + it.key(),
                                                       {"focus.model", "focus.point", "focus.values", "focus.default"}));
  const std::string m = f["model"].get<std::string>();
  focus::Focus fo;
  if (m == "3d" || m == "plane") {
    fo.model = m == "3d" ? focus::FocusModel::Point3D : focus::FocusModel::FocalPlane;
    SF_ASSIGN(fo.point, pointOf(f, m, error));
  } else if (m == "2d") {
    fo.model = focus::FocusModel::Point2D;
    const json& p = f.value("point", json());
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      return error("point", "focus \"2d\" needs \"point\": [u, v] in [0, 1]");
    if (!isFiniteNumber(p[0]) || !isFiniteNumber(p[1]))
      return error("point", "focus \"2d\" point must hold finite numbers in [0, 1]");
    const double u = p[0].get<double>(), v = p[1].get<double>();
    if (!(u >= 0 && u <= 1 && v >= 0 && v <= 1)) return error("point", "focus \"2d\" point must lie in [0, 1]");
    fo.point2d = glm::vec2(static_cast<float>(u), static_cast<float>(v));
  } else if (m == "segment") {
    fo.model = focus::FocusModel::Segmentation;
    const json& v = f.value("values", json());
    if (!v.is_array() || v.empty())
      return error("", "focus \"segment\" needs \"values\": [{\"pattern\": ..., \"value\": ...}]");
    for (const auto& r : v) {
      if (!r.is_object() || !r.contains("pattern") || !r["pattern"].is_string())
        return error("values", "each focus value needs a \"pattern\" string");
      for (auto it = r.begin(); it != r.end(); ++it)
        if (it.key() != "pattern" && it.key() != "value")
          return error("values", "unknown key \"" + it.key() + "\" in a focus value (\"pattern\", \"value\")");
      SF_ASSIGN(float val, valueOf(r.value("value", json(1.0)), "values", "focus.values", error));
      fo.segments.push_back({r["pattern"].get<std::string>(), val});
    }
    if (f.contains("default")) { SF_ASSIGN(fo.segmentDefault, valueOf(f["default"], "default", "focus.default", error)); }
  } else {
    return error("model", "unknown focus model \"" + m + "\" (3d, 2d, plane or segment)");
  }
  return fo;
}

json focusToJson(const focus::Focus& f) {
  json fj;
  fj["model"] = focus::focusModelName(f.model);
  switch (f.model) {
    case focus::FocusModel::Point3D:
    case focus::FocusModel::FocalPlane: fj["point"] = json::array({f.point.x, f.point.y, f.point.z}); break;
    case focus::FocusModel::Point2D: fj["point"] = {f.point2d.x, f.point2d.y}; break;
    case focus::FocusModel::Segmentation:
      fj["values"] = json::array();
      for (const auto& r : f.segments) fj["values"].push_back({{"pattern", r.pattern}, {"value", r.value}});
      fj["default"] = f.segmentDefault;
      break;
  }
  return fj;
}

}  // namespace sf::io
