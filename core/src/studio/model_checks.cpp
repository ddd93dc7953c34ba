// The checks shared by the studio's document and actions (issue 14; beyond the papers): every
// value goes through the parser or table that already owns it (scene file, style table, compose
// tables, levels, importance sources), so the studio accepts exactly what the CLI accepts.
#include "model_checks.h"

#include <algorithm>
#include <cmath>

#include "sf/base/params.h"
#include "sf/base/strings.h"
#include "sf/compose/levels.h"
#include "sf/compose/styles.h"
#include "sf/importance/importance_spec.h"
#include "sf/importance/map_io.h"
#include "sf/importance/refine.h"
#include "sf/style/style.h"

namespace sf::studio::detail {
using nlohmann::json;

namespace {

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

// Floats (and colour channels) as the shortest decimal that reads back as the same float.
json canonical(ParamType type, const json& v) {
  if (type == ParamType::Float) return sf::detail::floatJson(v.get<float>());
  if (type == ParamType::Colour) {
    json c = json::array();
    for (const auto& x : v) c.push_back(sf::detail::floatJson(x.get<float>()));
    return c;
  }
  return v;
}

// Strips the ":1" a one-line scene text gives every message: "set_focus:1: ..." -> "set_focus: ...".
Error relocated(const Error& e, const std::string& what) {
  const std::string line1 = what + ":1: ";
  if (e.message.rfind(line1, 0) == 0) return Error{what + ": " + e.message.substr(line1.size())};
  return e;
}

const std::vector<ParamInfo>& composeParams() {
  static const std::vector<ParamInfo> infos = compose::allStyleParams();
  return infos;
}

const ParamInfo* composeParam(const std::string& key) {
  for (const auto& p : composeParams())
    if (p.key == key) return &p;
  return nullptr;
}

}  // namespace

std::string didYouMean(const std::string& word, const std::vector<std::string>& names) {
  const auto near = nearestWord(word, names);
  return near ? " (did you mean " + quoted(*near) + "?)" : "";
}

Status Args::only(const std::vector<std::string>& allowed) const {
  if (!j_.is_object()) return Error{what_ + ": the arguments must be an object, got " + sf::detail::shortDump(j_)};
  for (auto it = j_.begin(); it != j_.end(); ++it)
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end()) {
      std::string all;
      for (const auto& a : allowed) all += (all.empty() ? "" : ", ") + a;
      return Error{what_ + ": unknown field " + quoted(it.key()) + didYouMean(it.key(), allowed) +
                   (all.empty() ? "; it takes none" : "; it takes " + all)};
    }
  return okStatus();
}

Error Args::error(const std::string& field, const std::string& problem) const {
  return Error{what_ + ": " + field + ": " + problem};
}

Result<const json*> Args::need(const std::string& field) const {
  if (!j_.is_object() || !j_.contains(field)) return Error{what_ + ": missing " + quoted(field)};
  return &j_[field];
}

Result<double> Args::number(const std::string& field, double lo, double hi) const {
  SF_ASSIGN(const json* v, need(field));
  if (!v->is_number()) return error(field, "expected a number, got " + sf::detail::shortDump(*v));
  const double d = v->get<double>();
  if (!std::isfinite(d)) return error(field, "expected a finite number");
  if (!(d >= lo && d <= hi)) return error(field, formatNumber(d) + " is outside " + formatNumber(lo) + " … " + formatNumber(hi));
  return d;
}

Result<std::size_t> Args::index(const std::string& field, std::size_t size) const {
  SF_ASSIGN(const json* v, need(field));
  if (!v->is_number_integer()) return error(field, "expected a whole number, got " + sf::detail::shortDump(*v));
  if (size == 0) return error(field, "there is nothing to index (the list is empty)");
  if (!(*v >= 0) || !(*v < size))
    return error(field, sf::detail::shortDump(*v) + " is outside 0 … " + std::to_string(size - 1));
  return v->get<std::size_t>();
}

Result<std::string> Args::text(const std::string& field) const {
  SF_ASSIGN(const json* v, need(field));
  if (!v->is_string()) return error(field, "expected a string, got " + sf::detail::shortDump(*v));
  std::string s = v->get<std::string>();
  if (s.empty()) return error(field, "is empty");
  if (!isValidUtf8(s) || s.find('\0') != std::string::npos) return error(field, "is not valid UTF-8 text");
  return s;
}

Status knownParamKey(Mode mode, const std::string& key) {
  if (mode == Mode::Scene) {
    const auto& table = style::styleParams();
    if (!table.find(key)) return Error{table.unknownKeyMessage(key)};
    return okStatus();
  }
  if (composeParam(key)) return okStatus();
  std::vector<std::string> keys;
  for (const auto& p : composeParams()) keys.push_back(p.key);
  return Error{sf::detail::unknownKeyMessage(key, keys)};
}

Result<json> checkedStyleValue(const std::string& key, const json& value) {
  const auto& table = style::styleParams();
  const auto* e = table.find(key);
  if (!e) return Error{table.unknownKeyMessage(key)};
  style::Style probe;
  if (Status st = table.set(probe, *e, value); !st.ok()) return Error{key + ": " + st.error().message};
  return canonical(e->info.type, table.get(probe, *e));
}

Result<json> checkedComposeValue(const std::string& key, const json& value) {
  SF_TRY(knownParamKey(Mode::Image, key));
  const ParamInfo* it = composeParam(key);
  compose::StyleSettings probe;
  json out;
  if (Status st = sf::detail::checkAndConvert(*it, value, out); !st.ok()) return Error{key + ": " + st.error().message};
  // Routed through the tables as `--set` is, so that the two can never disagree.
  const std::string text = out.is_string() ? out.get<std::string>() : out.dump();
  if (Status st = compose::setStyleParam(probe, key, text); !st.ok()) return Error{key + ": " + st.error().message};
  return canonical(it->type, out);
}

Result<io::SceneFile> parseSceneFields(const json& fields, const std::string& what) {
  json j = {{"format", "stylefocus-scene"}, {"version", 1}, {"model", "model"}};
  for (auto it = fields.begin(); it != fields.end(); ++it) j[it.key()] = it.value();
  auto s = io::parseSceneFile(j.dump(), what, {});
  if (!s.ok()) return relocated(s.error(), what);
  return s;
}

Status checkSceneStyle(const std::string& name) {
  if (name.find('/') != std::string::npos || name.find(".json") != std::string::npos) return okStatus();
  const auto names = style::builtinStyleNames();
  if (std::find(names.begin(), names.end(), name) != names.end()) return okStatus();
  std::string all;
  for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
  return Error{"unknown style " + quoted(name) + didYouMean(name, names) +
               "; built-in styles: " + all + "; or a .json file"};
}

Result<std::string> composeStyleName(const std::string& name) {
  SF_ASSIGN(compose::StyleKind k, compose::parseStyle(name));
  return std::string(compose::styleName(k));
}

Status checkImageDoc(const ImageDoc& d, const std::string& where) {
  if (d.styles.empty()) return Error::at(where, "styles: at least one style");
  for (std::size_t i = 0; i < d.styles.size(); ++i) {
    auto n = composeStyleName(d.styles[i]);
    if (!n.ok()) return Error::at(where, "styles[" + std::to_string(i) + "]: " + n.error().message);
  }
  if (!d.levels.empty()) SF_TRY(compose::checkLevels(d.levels, d.styles.size(), where + ": levels"));
  for (std::size_t i = 0; i < d.importance.size(); ++i) {
    auto spec = importance::parseImportanceSpec(d.importance[i]);
    if (!spec.ok()) return Error::at(where, "importance[" + std::to_string(i) + "]: " + spec.error().message);
  }
  for (std::size_t i = 0; i < d.strokes.size(); ++i) {
    const auto& s = d.strokes[i];
    const std::string at = "strokes[" + std::to_string(i) + "]: ";
    if (s.points.empty()) return Error::at(where, at + "a stroke needs at least one point");
    if (!(s.radiusPx > 0.f) || !std::isfinite(s.radiusPx)) return Error::at(where, at + "the radius must be above 0");
    if (s.style < 0 || static_cast<std::size_t>(s.style) >= d.styles.size())
      return Error::at(where, at + "style " + std::to_string(s.style) + " is not one of the " +
                                  std::to_string(d.styles.size()) + " styles");
  }
  if (!d.set.is_object()) return Error::at(where, "set: expected an object of compose keys");
  for (auto it = d.set.begin(); it != d.set.end(); ++it) {
    auto v = checkedComposeValue(it.key(), it.value());
    if (!v.ok()) return Error::at(where, "set: " + v.error().message);
  }
  if (auto op = importance::parseCombineOp(d.combine); !op.ok()) return Error::at(where, "combine: " + op.error().message);
  if (auto r = importance::parseRefine(d.refine); !r.ok()) return Error::at(where, "refine: " + r.error().message);
  if (!(d.centrePrior >= 0.f && d.centrePrior <= 1.f)) return Error::at(where, "centre_prior: must lie in [0, 1]");
  return okStatus();
}

Result<std::vector<float>> floatList(const Args& a, const std::string& field, double lo, double hi) {
  SF_ASSIGN(const json* v, a.need(field));
  if (!v->is_array()) return a.error(field, "expected a list of numbers, got " + sf::detail::shortDump(*v));
  std::vector<float> out;
  for (const auto& x : *v) {
    if (!x.is_number() || !std::isfinite(x.get<double>()))
      return a.error(field, "expected finite numbers, got " + sf::detail::shortDump(x));
    const double d = x.get<double>();
    if (!(d >= lo && d <= hi)) return a.error(field, formatNumber(d) + " is outside " + formatNumber(lo) + " … " + formatNumber(hi));
    out.push_back(static_cast<float>(d));
  }
  return out;
}

Result<std::vector<glm::vec2>> pointList(const Args& a, const std::string& field) {
  SF_ASSIGN(const json* v, a.need(field));
  if (!v->is_array() || v->empty()) return a.error(field, "expected a list of points [[x, y], ...]");
  constexpr double kMaxPx = 1e6;
  std::vector<glm::vec2> out;
  for (const auto& p : *v) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      return a.error(field, "each point must be [x, y], got " + sf::detail::shortDump(p));
    const double x = p[0].get<double>(), y = p[1].get<double>();
    if (!std::isfinite(x) || !std::isfinite(y) || std::fabs(x) > kMaxPx || std::fabs(y) > kMaxPx)
      return a.error(field, "each point must hold finite pixel coordinates (at most 1e6 in size)");
    out.emplace_back(static_cast<float>(x), static_cast<float>(y));
  }
  return out;
}

}  // namespace sf::studio::detail
