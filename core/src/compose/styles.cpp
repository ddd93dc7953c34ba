// Chen et al., §V.B: the styles' names and parameter tables (the evaluation is in
// style_eval.cpp).
#include "sf/compose/styles.h"

#include "sf/base/strings.h"

namespace sf::compose {

namespace {
struct NameOf {
  StyleKind kind;
  const char* name;
};
constexpr NameOf kNames[] = {
    {StyleKind::Original, "original"},   {StyleKind::Desaturate, "desaturate"},
    {StyleKind::Enhance, "enhance"},     {StyleKind::Smooth, "smooth"},
    {StyleKind::Bilateral, "bilateral"}, {StyleKind::Lines, "lines"},
    {StyleKind::Quantize, "quantize"},
};
constexpr NameOf kAliases[] = {
    {StyleKind::Desaturate, "desaturated"}, {StyleKind::Smooth, "gaussian"},
    {StyleKind::Smooth, "blur"},            {StyleKind::Lines, "dog"},
    {StyleKind::Lines, "xdog"},             {StyleKind::Quantize, "toon"},
    {StyleKind::Enhance, "unsharp"},        {StyleKind::Original, "colour"},
};

#define SF_PARAM_ADD_(type, name, key, def, lo, hi, unit, meta, help) \
  t.add(&Self::name, key, def, lo, hi, unit, meta, help);
#define SF_DEFINE_TABLE_(fn, Opts, LIST) \
  const ParamTable<Opts>& fn() {         \
    static const ParamTable<Opts> table = [] { \
      using Self = Opts;                 \
      ParamTable<Opts> t;                \
      LIST(SF_PARAM_ADD_)                \
      return t;                          \
    }();                                 \
    return table;                        \
  }
}  // namespace

SF_DEFINE_TABLE_(desaturateParams, DesaturateOptions, SF_DESATURATE_PARAMS)
SF_DEFINE_TABLE_(enhanceParams, EnhanceOptions, SF_ENHANCE_PARAMS)
SF_DEFINE_TABLE_(smoothParams, SmoothOptions, SF_SMOOTH_PARAMS)
SF_DEFINE_TABLE_(bilateralParams, BilateralOptions, SF_BILATERAL_PARAMS)
SF_DEFINE_TABLE_(linesParams, LinesOptions, SF_LINES_PARAMS)
SF_DEFINE_TABLE_(quantizeParams, QuantizeOptions, SF_QUANTIZE_PARAMS)
SF_DEFINE_TABLE_(compositionParams, CompositionOptions, SF_COMPOSITION_PARAMS)
#undef SF_DEFINE_TABLE_
#undef SF_PARAM_ADD_

const char* styleName(StyleKind k) {
  for (const auto& n : kNames)
    if (n.kind == k) return n.name;
  return "?";
}

std::vector<std::string> styleNames() {
  std::vector<std::string> v;
  for (const auto& n : kNames) v.emplace_back(n.name);
  return v;
}

std::vector<std::string> styleNames(const std::vector<StyleKind>& kinds) {
  std::vector<std::string> v;
  for (auto k : kinds) v.emplace_back(styleName(k));
  return v;
}

void preferGeometryLines(StyleSettings& settings, const StyleInput& input) {
  if ((!input.normals.empty() || !input.depth.empty()) && settings.lines.source == "image")
    settings.lines.source = "both";
}

Result<StyleKind> parseStyle(const std::string& name) {
  std::string s = toLower(trim(name));
  for (const auto& n : kNames)
    if (s == n.name) return n.kind;
  for (const auto& n : kAliases)
    if (s == n.name) return n.kind;
  std::string all;
  for (const auto& n : kNames) all += (all.empty() ? "" : ", ") + std::string(n.name);
  auto near = nearestWord(s, styleNames());
  return Error{"unknown style \"" + name + "\"" + (near ? " (did you mean \"" + *near + "\"?)" : "") +
               "; styles are: " + all};
}

Result<std::vector<StyleKind>> parseStyleList(const std::string& text, const std::string& where) {
  std::vector<StyleKind> kinds;
  for (const auto& part : split(text, ',')) {
    if (trim(part).empty()) return Error::at(where, "empty style name in \"" + text + "\"");
    auto k = parseStyle(part);
    if (!k) return Error::at(where, k.error().message);
    kinds.push_back(*k);
  }
  if (kinds.empty()) return Error::at(where, "no styles given");
  return kinds;
}

namespace {
template <class Opts>
void collectKeys(const ParamTable<Opts>& t, std::vector<std::string>& keys) {
  for (const auto& e : t.entries()) keys.push_back(e.info.key);
}
std::vector<std::string> allKeys() {
  std::vector<std::string> k;
  collectKeys(desaturateParams(), k);
  collectKeys(enhanceParams(), k);
  collectKeys(smoothParams(), k);
  collectKeys(bilateralParams(), k);
  collectKeys(linesParams(), k);
  collectKeys(quantizeParams(), k);
  collectKeys(compositionParams(), k);
  return k;
}
}  // namespace

Status setStyleParam(StyleSettings& s, const std::string& key, const std::string& value) {
  const std::string prefix = key.substr(0, key.find('.'));
  auto route = [&](const auto& table, auto& opts) -> Status {
    if (!table.find(key)) return Error{detail::unknownKeyMessage(key, allKeys())};
    return table.setFromString(opts, key, value);
  };
  if (prefix == "desaturate") return route(desaturateParams(), s.desaturate);
  if (prefix == "enhance") return route(enhanceParams(), s.enhance);
  if (prefix == "smooth") return route(smoothParams(), s.smooth);
  if (prefix == "bilateral") return route(bilateralParams(), s.bilateral);
  if (prefix == "lines") return route(linesParams(), s.lines);
  if (prefix == "quantize") return route(quantizeParams(), s.quantize);
  if (prefix == "compose") return route(compositionParams(), s.compose);
  return Error{detail::unknownKeyMessage(key, allKeys())};
}

Status setStyleParam(StyleSettings& s, const std::string& assignment) {
  if (!isValidUtf8(assignment)) {
    const auto eq = assignment.find('=');
    const std::string key = assignment.substr(0, eq);
    if (eq == std::string::npos || !isValidUtf8(key)) return Error{"the key is not valid UTF-8"};
    return Error{"\"" + trim(key) + "\": the value is not valid UTF-8"};
  }
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    return Error{"expected key=value, got \"" + assignment + "\""};
  return setStyleParam(s, trim(assignment.substr(0, eq)), assignment.substr(eq + 1));
}

std::vector<ParamInfo> allStyleParams() {
  std::vector<ParamInfo> v;
  auto add = [&](const auto& t) {
    for (const auto& e : t.entries()) v.push_back(e.info);
  };
  add(desaturateParams());
  add(enhanceParams());
  add(smoothParams());
  add(bilateralParams());
  add(linesParams());
  add(quantizeParams());
  add(compositionParams());
  return v;
}

nlohmann::json styleSettingsToJson(const StyleSettings& s) {
  nlohmann::json j = desaturateParams().toJson(s.desaturate);
  j.update(enhanceParams().toJson(s.enhance));
  j.update(smoothParams().toJson(s.smooth));
  j.update(bilateralParams().toJson(s.bilateral));
  j.update(linesParams().toJson(s.lines));
  j.update(quantizeParams().toJson(s.quantize));
  j.update(compositionParams().toJson(s.compose));
  return j;
}

}  // namespace sf::compose
