// One declaration per parameter. A ParamTable<T> describes every tunable field of an options
// struct T — key, type, default, range, unit, help — and from it come JSON load/save (with
// located errors and "did you mean"), `--set key=value`, UI sliders and `params` docs.
//
// Fields are declared once, with an X-macro that also generates the struct itself; see
// sf/style/style.h for the pattern:
//     #define MY_PARAMS(X) X(float, radiusPx, "blur.radius_px", 2.f, 0, 8, "px", "help ...")
//
// Types: float, int, bool, glm::vec3 (a colour, 0..1 per channel), std::string (for strings
// `lo` is a '|'-separated list of allowed choices, or "" for free text), and sf::Transfer, a
// four-number transfer function of emphasis that expands to four keys.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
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

enum class ParamType { Float, Int, Bool, Colour, String };
const char* paramTypeName(ParamType t);

// What a change to a parameter makes a live renderer (sf/frame/live_renderer.h) redo. Each value
// redoes its own stage and every stage after it; nothing before it.
enum class Invalidates : std::uint8_t {
  Emphasis,       // E and what follows it: the composite, priority buffer, density and strokes
                  // (focus.*, every effect's transfer function, colours, paper)
  Shading,        // the lit colour and what follows; not the visibility buffer (light.*,
                  // shading.flat, colour.quantize)
  LineSelection,  // the line samples and the item buffer; not the colour pass (which kinds of
                  // line, sample spacing)
  SceneColours,   // the per-component colours (colour.source, colour.palette, colour.variation)
  FeatureLines,   // the scene's feature lines, extracted again (lines.crease_angle_deg)
};

struct ParamInfo {
  std::string key;    // dotted, e.g. "desaturation.at_lo"
  ParamType type = ParamType::Float;
  double lo = 0, hi = 0;             // numeric range (inclusive)
  std::vector<std::string> choices;  // String: allowed values (empty = any)
  std::string unit;
  std::string help;
  nlohmann::json defaultValue;
  Invalidates invalidates = Invalidates::Emphasis;
};

template <class T>
class ParamTable {
 public:
  using Access = std::variant<std::function<float&(T&)>, std::function<int&(T&)>,
                              std::function<bool&(T&)>, std::function<glm::vec3&(T&)>,
                              std::function<std::string&(T&)>>;
  struct Entry {
    ParamInfo info;
    Access access;
  };

  // --- declaration (one overload per type) ---
  void add(float T::*m, const char* key, float def, double lo, double hi, const char* unit,
           const char* help) {
    push(key, ParamType::Float, def, lo, hi, unit, help, std::function<float&(T&)>([m](T& t) -> float& { return t.*m; }));
  }
  void add(int T::*m, const char* key, int def, double lo, double hi, const char* unit,
           const char* help) {
    push(key, ParamType::Int, def, lo, hi, unit, help, std::function<int&(T&)>([m](T& t) -> int& { return t.*m; }));
  }
  void add(bool T::*m, const char* key, bool def, double, double, const char* unit,
           const char* help) {
    push(key, ParamType::Bool, def, 0, 1, unit, help, std::function<bool&(T&)>([m](T& t) -> bool& { return t.*m; }));
  }
  void add(glm::vec3 T::*m, const char* key, glm::vec3 def, double, double, const char* unit,
           const char* help) {
    push(key, ParamType::Colour, nlohmann::json::array({def.r, def.g, def.b}), 0, 1, unit, help,
         std::function<glm::vec3&(T&)>([m](T& t) -> glm::vec3& { return t.*m; }));
  }
  void add(std::string T::*m, const char* key, const char* def, const char* choices, int,
           const char* unit, const char* help) {
    Entry e;
    e.info = ParamInfo{key, ParamType::String, 0, 0, {}, unit, help, std::string(def)};
    std::string c(choices ? choices : "");
    std::size_t start = 0;
    while (!c.empty() && start <= c.size()) {
      std::size_t p = c.find('|', start);
      e.info.choices.push_back(c.substr(start, p == std::string::npos ? std::string::npos : p - start));
      if (p == std::string::npos) break;
      start = p + 1;
    }
    e.access = std::function<std::string&(T&)>([m](T& t) -> std::string& { return t.*m; });
    entries_.push_back(std::move(e));
  }
  // A transfer function expands to <key>.lo, <key>.hi, <key>.at_lo, <key>.at_hi; lo/hi (the
  // range) apply to the two outputs, the breakpoints live in [0, 1].
  void add(Transfer T::*m, const char* key, Transfer def, double lo, double hi, const char* unit,
           const char* help) {
    std::string k(key), h(help);
    auto f = [m](float Transfer::*c) {
      return std::function<float&(T&)>([m, c](T& t) -> float& { return (t.*m).*c; });
    };
    push(k + ".lo", ParamType::Float, def.lo, 0, 1, "E", h + " — emphasis at or below which the output is at_lo", f(&Transfer::lo));
    push(k + ".hi", ParamType::Float, def.hi, 0, 1, "E", h + " — emphasis at or above which the output is at_hi", f(&Transfer::hi));
    push(k + ".at_lo", ParamType::Float, def.atLo, lo, hi, unit, h + " — output at weak emphasis", f(&Transfer::atLo));
    push(k + ".at_hi", ParamType::Float, def.atHi, lo, hi, unit, h + " — output at strong emphasis", f(&Transfer::atHi));
  }

  // --- use ---
  const std::vector<Entry>& entries() const { return entries_; }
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
    T& m = const_cast<T&>(t);  // accessors are shared by get and set; get does not modify
    return std::visit(
        [&](auto& fn) -> nlohmann::json {
          auto& v = fn(m);
          using V = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<V, glm::vec3>) return nlohmann::json::array({v.r, v.g, v.b});
          else return v;
        },
        e.access);
  }

  // Sets one value with type and range checks. The error text names only the problem; callers
  // add the location (file:line or flag).
  Status set(T& t, const Entry& e, const nlohmann::json& value) const;

  // `--set key=value`: the value is read as JSON when it parses (numbers, true/false, [r,g,b]),
  // "r,g,b" and "#rrggbb" are colours, anything else is a string.
  Status setFromString(T& t, const std::string& key, const std::string& value) const;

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
  template <class D, class A>
  void push(std::string key, ParamType type, D def, double lo, double hi, const char* unit,
            std::string help, A access) {
    Entry e;
    e.info = ParamInfo{std::move(key), type, lo, hi, {}, unit ? unit : "", std::move(help), nlohmann::json(def)};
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
}  // namespace detail

template <class T>
Status ParamTable<T>::set(T& t, const Entry& e, const nlohmann::json& value) const {
  nlohmann::json v;
  SF_TRY(detail::checkAndConvert(e.info, value, v));
  std::visit(
      [&](auto& fn) {
        auto& dst = fn(t);
        using V = std::decay_t<decltype(dst)>;
        if constexpr (std::is_same_v<V, glm::vec3>) dst = glm::vec3(v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
        else dst = v.get<V>();
      },
      e.access);
  return okStatus();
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
