// One declaration per parameter. A ParamTable<T> describes every tunable field of an options
// struct T — key, type, default, range, unit, help, and the metadata a UI needs (group, slider
// range and scale, what a change invalidates) — and from it come JSON load/save (with located
// errors and "did you mean"), `--set key=value`, interpolation between two settings, UI sliders
// and `params` docs (sf/base/params_doc.h).
//
// Fields are declared once, with an X-macro that also generates the struct itself; see
// sf/style/style.h for the pattern:
//     #define MY_PARAMS(X) X(float, radiusPx, "blur.radius_px", 2.f, 0, 8, "px",
//                                kBlur.soft(0, 4), "help ...")
//
// Types: float, int, bool, glm::vec3 (a colour, 0..1 per channel), std::string (for strings
// `lo` is a '|'-separated list of allowed choices, or "" for free text), enums (see
// enumChoices below; JSON, `--set` and get use the names), and sf::Transfer, a four-number
// transfer function of emphasis that expands to four keys.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "sf/base/result.h"

namespace sf {

// Cole et al. 2006, §3.2: each effect has its own four-parameter transfer function of emphasis E:
// value = atLo for E <= lo, atHi for E >= hi, linear in between.
struct Transfer {
  float lo = 0.f;    // breakpoint on E
  float hi = 1.f;    // breakpoint on E
  float atLo = 0.f;  // output at weak emphasis
  float atHi = 0.f;  // output at strong emphasis
  Transfer() = default;
  Transfer(float lo_, float hi_, float atLo_, float atHi_) : lo(lo_), hi(hi_), atLo(atLo_), atHi(atHi_) {}
  float operator()(float E) const {
    if (hi <= lo) return E >= hi ? atHi : atLo;
    float t = (E - lo) / (hi - lo);
    t = t < 0.f ? 0.f : (t > 1.f ? 1.f : t);
    return atLo + t * (atHi - atLo);
  }
  bool isConstant() const { return atLo == atHi; }
  bool operator==(const Transfer&) const = default;
};

enum class ParamType { Float, Int, Bool, Colour, String, Enum };
const char* paramTypeName(ParamType t);

// How a slider maps its position to the value: evenly, or evenly in log(value) (for widths and
// radii that span orders of magnitude; the soft range then starts above 0).
enum class ParamScale : std::uint8_t { Linear, Log };

// What a change to a parameter makes a live renderer (sf/frame/renderer.h) redo. Each value
// redoes its own stage and every stage after it; nothing before it.
enum class Invalidates : std::uint8_t {
  Emphasis,       // E and what follows it: the composite, priority buffer, density and strokes
                  // (focus.*, every effect's transfer function, colours, paper)
  Shading,        // the lit colour and what follows; not the visibility buffer (light.*,
                  // shading.normals, colour.quantize)
  LineSelection,  // the line samples and the item buffer; not the colour pass (which kinds of
                  // line, sample spacing)
  SceneColours,   // the per-component colours (colour.source, colour.palette, colour.variation)
  FeatureLines,   // the scene's feature lines, extracted again (lines.crease_angle_deg, lines.mesh_defects)
};
// "emphasis", "shading", "line selection", "scene colours", "feature lines".
const char* invalidatesName(Invalidates i);

// The metadata of one declaration beyond its type and hard range, written as a group constant
// refined per parameter:  kLines.soft(0.5, 4).log().redoes(Invalidates::LineSelection).
// Without soft(), the slider spans the hard range.
struct ParamMeta {
  const char* group = "";  // UI section ("Focus", "Lines", ...)
  Invalidates invalidates = Invalidates::Emphasis;
  ParamScale scale = ParamScale::Linear;
  bool hasSoft = false;
  double softLo = 0, softHi = 0;

  constexpr ParamMeta soft(double lo, double hi) const {
    ParamMeta m = *this;
    m.hasSoft = true;
    m.softLo = lo;
    m.softHi = hi;
    return m;
  }
  constexpr ParamMeta log() const {
    ParamMeta m = *this;
    m.scale = ParamScale::Log;
    return m;
  }
  constexpr ParamMeta redoes(Invalidates i) const {
    ParamMeta m = *this;
    m.invalidates = i;
    return m;
  }
};

struct ParamInfo {
  std::string key;    // dotted, e.g. "desaturation.at_lo"
  ParamType type = ParamType::Float;
  double lo = 0, hi = 0;             // hard range (inclusive): values outside are refused
  std::vector<std::string> choices;  // String: allowed values (empty = any); Enum: the names in
                                     // enum order
  std::string unit;
  std::string help;
  nlohmann::json defaultValue;
  std::string group;                 // UI section
  double softLo = 0, softHi = 0;     // slider range, inside [lo, hi]
  ParamScale scale = ParamScale::Linear;
  Invalidates invalidates = Invalidates::Emphasis;
};

// Enum-valued parameters: next to each enum, in its namespace, declare the names of its values
// in enum order ('|'-separated), found by argument-dependent lookup:
//     enum class Mode { Fast, Exact };
//     constexpr const char* enumChoices(Mode) { return "fast|exact"; }
template <class E>
const std::vector<std::string>& enumNames();
// The name of `e`; "?" for a value outside the declared names.
template <class E>
const std::string& enumName(E e);
template <class E>
std::optional<E> enumFromName(std::string_view name);

namespace detail {
// Type-independent helpers (params.cpp).
Status checkAndConvert(const ParamInfo& info, const nlohmann::json& in, nlohmann::json& out);
// `--set` text -> JSON; errors for invalid UTF-8 and malformed JSON (nesting limited).
Result<nlohmann::json> parseSetValue(const ParamInfo& info, const std::string& value);
// A value for a message: at most `maxChars` characters, invalid UTF-8 replaced, never throws.
std::string shortDump(const nlohmann::json& j, std::size_t maxChars = 60);
std::string unknownKeyMessage(const std::string& key, const std::vector<std::string>& keys);
int lineOfKey(const std::string& text, const std::string& dottedKey);
// Leaves of nested objects by dotted key, without recursion; nesting past `maxDepth` is an error.
Status flattenJson(const nlohmann::json& j, const std::string& prefix,
                   std::vector<std::pair<std::string, const nlohmann::json*>>& out, int maxDepth = 8);
// "a|b|c" -> {"a", "b", "c"}; "" -> {}.
std::vector<std::string> splitChoices(const char* choices);
// a + t (b - a), clamped to [lo, hi]; t outside [0, 1] extrapolates (then clamps).
inline double lerpInRange(double a, double b, float t, double lo, double hi) {
  return std::clamp(a + static_cast<double>(t) * (b - a), lo, hi);
}
// The same for a whole number: rounded (half away from zero), within the range.
inline int lerpIntInRange(double a, double b, float t, double lo, double hi) {
  return static_cast<int>(std::clamp(std::round(lerpInRange(a, b, t, lo, hi)), std::ceil(lo), std::floor(hi)));
}
// Values that do not interpolate (bools, strings, enums) step: `a` for t < 1, `b` from t = 1.
inline bool stepsToB(float t) { return t >= 1.f; }
}  // namespace detail

template <class E>
const std::vector<std::string>& enumNames() {
  static const std::vector<std::string> names = detail::splitChoices(enumChoices(E{}));
  return names;
}
template <class E>
const std::string& enumName(E e) {
  static const std::string unknown = "?";
  const auto& n = enumNames<E>();
  const auto i = static_cast<std::size_t>(e);
  return i < n.size() ? n[i] : unknown;
}
template <class E>
std::optional<E> enumFromName(std::string_view name) {
  const auto& n = enumNames<E>();
  for (std::size_t i = 0; i < n.size(); ++i)
    if (n[i] == name) return static_cast<E>(i);
  return std::nullopt;
}

// Interpolates one parameter's JSON values (a keyframe's): floats, each colour channel and ints
// (rounded) linearly, clamped to the hard range; bools, strings and enums step (a for t < 1, b
// from t = 1). Both values are checked as set() checks them; the error names which is bad.
Result<nlohmann::json> interpolateParam(const ParamInfo& info, const nlohmann::json& a,
                                        const nlohmann::json& b, float t);

namespace detail {
// A float as JSON in the shortest decimal that reads back as the same float (0.05, not the
// double 0.05000000074505806 it widens to): what saved styles and scenes write.
nlohmann::json floatJson(float v);
}  // namespace detail

template <class T>
class ParamTable {
 public:
  // An enum field, read and written through its index (the position of its name in choices).
  struct EnumField {
    std::function<int(const T&)> get;
    std::function<void(T&, int)> set;
  };
  using Access = std::variant<std::function<float&(T&)>, std::function<int&(T&)>,
                              std::function<bool&(T&)>, std::function<glm::vec3&(T&)>,
                              std::function<std::string&(T&)>, EnumField>;
  struct Entry {
    ParamInfo info;
    Access access;
  };

  // --- declaration (one overload per type) ---
  void add(float T::*m, const char* key, float def, double lo, double hi, const char* unit,
           const ParamMeta& meta, const char* help) {
    push(key, ParamType::Float, def, lo, hi, unit, meta, help, ref(m));
  }
  void add(int T::*m, const char* key, int def, double lo, double hi, const char* unit,
           const ParamMeta& meta, const char* help) {
    push(key, ParamType::Int, def, lo, hi, unit, meta, help, ref(m));
  }
  void add(bool T::*m, const char* key, bool def, double, double, const char* unit,
           const ParamMeta& meta, const char* help) {
    push(key, ParamType::Bool, def, 0, 1, unit, meta, help, ref(m));
  }
  void add(glm::vec3 T::*m, const char* key, glm::vec3 def, double, double, const char* unit,
           const ParamMeta& meta, const char* help) {
    push(key, ParamType::Colour, nlohmann::json::array({def.r, def.g, def.b}), 0, 1, unit, meta, help, ref(m));
  }
  void add(std::string T::*m, const char* key, const char* def, const char* choices, int,
           const char* unit, const ParamMeta& meta, const char* help) {
    push(key, ParamType::String, std::string(def), 0, 0, unit, meta, help, ref(m));
    entries_.back().info.choices = detail::splitChoices(choices);
  }
  // An enum takes its names from enumChoices(E); the range is the index range (for sliders).
  template <class E>
    requires std::is_enum_v<E>
  void add(E T::*m, const char* key, E def, double, double, const char* unit, const ParamMeta& meta,
           const char* help) {
    const auto& names = enumNames<E>();
    EnumField f{[m](const T& t) { return static_cast<int>(t.*m); },
                [m](T& t, int i) { t.*m = static_cast<E>(i); }};
    push(key, ParamType::Enum, enumName(def), 0, static_cast<double>(names.size()) - 1, unit, meta, help, f);
    entries_.back().info.choices = names;
  }
  // A transfer function expands to <key>.lo, <key>.hi, <key>.at_lo, <key>.at_hi; lo/hi (the
  // range) and meta apply to the two outputs; the breakpoints live in [0, 1], slider 0..1, linear.
  void add(Transfer T::*m, const char* key, Transfer def, double lo, double hi, const char* unit,
           const ParamMeta& meta, const char* help) {
    std::string k(key), h(help);
    auto f = [m](float Transfer::*c) {
      return std::function<float&(T&)>([m, c](T& t) -> float& { return (t.*m).*c; });
    };
    ParamMeta bp = meta.soft(0, 1);
    bp.scale = ParamScale::Linear;
    push(k + ".lo", ParamType::Float, def.lo, 0, 1, "E", bp, h + " — emphasis at or below which the output is at_lo", f(&Transfer::lo));
    push(k + ".hi", ParamType::Float, def.hi, 0, 1, "E", bp, h + " — emphasis at or above which the output is at_hi", f(&Transfer::hi));
    push(k + ".at_lo", ParamType::Float, def.atLo, lo, hi, unit, meta, h + " — output at weak emphasis", f(&Transfer::atLo));
    push(k + ".at_hi", ParamType::Float, def.atHi, lo, hi, unit, meta, h + " — output at strong emphasis", f(&Transfer::atHi));
  }

  // --- use ---
  const std::vector<Entry>& entries() const { return entries_; }
  std::vector<ParamInfo> infos() const {
    std::vector<ParamInfo> v;
    for (const auto& e : entries_) v.push_back(e.info);
    return v;
  }
  const Entry* find(const std::string& key) const {
    for (const auto& e : entries_)
      if (e.info.key == key) return &e;
    return nullptr;
  }
  std::vector<std::string> keys() const {
    std::vector<std::string> k;
    for (const auto& e : entries_) k.push_back(e.info.key);
    return k;
  }

  nlohmann::json get(const T& t, const Entry& e) const {
    return std::visit(
        [&](const auto& acc) -> nlohmann::json {
          using A = std::decay_t<decltype(acc)>;
          if constexpr (std::is_same_v<A, EnumField>) {
            return e.info.choices.at(static_cast<std::size_t>(acc.get(t)));
          } else {
            const auto& v = acc(const_cast<T&>(t));  // accessors are shared by get and set
            using V = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<V, glm::vec3>)
              return nlohmann::json::array({detail::floatJson(v.r), detail::floatJson(v.g), detail::floatJson(v.b)});
            else if constexpr (std::is_same_v<V, float>) return detail::floatJson(v);
            else return v;
          }
        },
        e.access);
  }

  // Sets one value with type and range checks. The error text names only the problem; callers
  // add the location (file:line or flag).
  Status set(T& t, const Entry& e, const nlohmann::json& value) const;

  // `--set key=value`: the value is read as JSON when it parses (numbers, true/false, [r,g,b]),
  // "r,g,b" and "#rrggbb" are colours, anything else is a string (an enum's name).
  Status setFromString(T& t, const std::string& key, const std::string& value) const;

  // Every parameter between two settings (a focus pull's keyframes): floats (each component of
  // a transfer function), colour channels and ints (rounded) linearly, clamped to the hard
  // range; bools, strings and enums step: a's value for t < 1, b's from t = 1. t outside [0, 1]
  // extrapolates the numbers (still clamped); a non-finite t counts as 0. Fields that are not
  // parameters are a's.
  T interpolate(const T& a, const T& b, float t) const;

  // Nested JSON object by dotted key ({"desaturation": {"lo": 0.2, ...}, ...}).
  nlohmann::json toJson(const T& t) const {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& e : entries_) j[nlohmann::json::json_pointer(pointerOf(e.info.key))] = get(t, e);
    return j;
  }
  // Reads every leaf of `j` into `t`. `where` is the file name, `text` its contents (used to give
  // line numbers). Unknown keys and bad values are errors naming file, line, key and the nearest
  // valid key.
  Status fromJson(T& t, const nlohmann::json& j, const std::string& where,
                  const std::string& text) const;

  std::string unknownKeyMessage(const std::string& key) const;

 private:
  template <class V>
  static std::function<V&(T&)> ref(V T::*m) {
    return [m](T& t) -> V& { return t.*m; };
  }
  template <class D, class A>
  void push(std::string key, ParamType type, D def, double lo, double hi, const char* unit,
            const ParamMeta& meta, std::string help, A access) {
    Entry e;
    e.info.key = std::move(key);
    e.info.type = type;
    e.info.lo = lo;
    e.info.hi = hi;
    e.info.unit = unit ? unit : "";
    e.info.help = std::move(help);
    e.info.defaultValue = nlohmann::json(def);
    e.info.group = meta.group ? meta.group : "";
    e.info.softLo = meta.hasSoft ? meta.softLo : lo;
    e.info.softHi = meta.hasSoft ? meta.softHi : hi;
    e.info.scale = meta.scale;
    e.info.invalidates = meta.invalidates;
    e.access = std::move(access);
    entries_.push_back(std::move(e));
  }
  static std::string pointerOf(const std::string& dotted) {
    std::string p = "/";
    for (char c : dotted) p += (c == '.') ? '/' : c;
    return p;
  }

  std::vector<Entry> entries_;
};

template <class T>
Status ParamTable<T>::set(T& t, const Entry& e, const nlohmann::json& value) const {
  nlohmann::json v;
  SF_TRY(detail::checkAndConvert(e.info, value, v));
  std::visit(
      [&](const auto& acc) {
        using A = std::decay_t<decltype(acc)>;
        if constexpr (std::is_same_v<A, EnumField>) {
          const auto& c = e.info.choices;
          acc.set(t, static_cast<int>(std::find(c.begin(), c.end(), v.get<std::string>()) - c.begin()));
        } else {
          auto& dst = acc(t);
          using V = std::decay_t<decltype(dst)>;
          if constexpr (std::is_same_v<V, glm::vec3>) dst = glm::vec3(v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
          else dst = v.get<V>();
        }
      },
      e.access);
  return okStatus();
}

template <class T>
T ParamTable<T>::interpolate(const T& a, const T& b, float t) const {
  if (!std::isfinite(t)) t = 0.f;
  const bool toB = detail::stepsToB(t);
  T out = a;
  for (const auto& e : entries_) {
    std::visit(
        [&](const auto& acc) {
          using A = std::decay_t<decltype(acc)>;
          if constexpr (std::is_same_v<A, EnumField>) {
            acc.set(out, acc.get(toB ? b : a));
          } else {
            auto& dst = acc(out);
            const auto& va = acc(const_cast<T&>(a));
            const auto& vb = acc(const_cast<T&>(b));
            using V = std::decay_t<decltype(dst)>;
            const double lo = e.info.lo, hi = e.info.hi;
            if constexpr (std::is_same_v<V, float>) {
              dst = static_cast<float>(detail::lerpInRange(va, vb, t, lo, hi));
            } else if constexpr (std::is_same_v<V, int>) {
              dst = detail::lerpIntInRange(va, vb, t, lo, hi);
            } else if constexpr (std::is_same_v<V, glm::vec3>) {
              for (int c = 0; c < 3; ++c) dst[c] = static_cast<float>(detail::lerpInRange(va[c], vb[c], t, 0, 1));
            } else {
              dst = toB ? vb : va;
            }
          }
        },
        e.access);
  }
  return out;
}

template <class T>
std::string ParamTable<T>::unknownKeyMessage(const std::string& key) const {
  return detail::unknownKeyMessage(key, keys());
}

template <class T>
Status ParamTable<T>::setFromString(T& t, const std::string& key, const std::string& value) const {
  const Entry* e = find(key);
  if (!e) return Error{unknownKeyMessage(key)};
  auto parsed = detail::parseSetValue(e->info, value);
  if (!parsed.ok()) return Error{"\"" + key + "\": " + parsed.error().message};
  Status st = set(t, *e, *parsed);
  if (!st.ok()) return Error{"\"" + key + "\": " + st.error().message};
  return okStatus();
}

template <class T>
Status ParamTable<T>::fromJson(T& t, const nlohmann::json& j, const std::string& where,
                               const std::string& text) const {
  if (!j.is_object()) return Error::at(where, "expected an object of parameters");
  std::vector<std::pair<std::string, const nlohmann::json*>> leaves;
  if (Status st = detail::flattenJson(j, "", leaves); !st.ok()) {
    const std::string key = st.error().message.substr(1, st.error().message.find('"', 1) - 1);
    int line = detail::lineOfKey(text, key);
    return Error::at(line > 0 ? where + ":" + std::to_string(line) : where, st.error().message);
  }
  for (const auto& [key, val] : leaves) {
    int line = detail::lineOfKey(text, key);
    std::string loc = line > 0 ? where + ":" + std::to_string(line) : where;
    const Entry* e = find(key);
    if (!e) return Error::at(loc, unknownKeyMessage(key));
    Status st = set(t, *e, *val);
    if (!st.ok()) return Error::at(loc, "\"" + key + "\": " + st.error().message);
  }
  return okStatus();
}

}  // namespace sf
