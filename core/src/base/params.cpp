#include "sf/base/params.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cctype>
#include <cmath>

#include "sf/base/json_input.h"
#include "sf/base/strings.h"

namespace sf {

const char* paramTypeName(ParamType t) {
  switch (t) {
    case ParamType::Float: return "float";
    case ParamType::Int: return "int";
    case ParamType::Bool: return "bool";
    case ParamType::Colour: return "colour";
    case ParamType::String: return "string";
    case ParamType::Enum: return "enum";
  }
  return "?";
}

const char* invalidatesName(Invalidates i) {
  switch (i) {
    case Invalidates::Emphasis: return "emphasis";
    case Invalidates::Shading: return "shading";
    case Invalidates::LineSelection: return "line selection";
    case Invalidates::SceneColours: return "scene colours";
    case Invalidates::FeatureLines: return "feature lines";
  }
  return "?";
}

namespace detail {
nlohmann::json floatJson(float v) {
  if (!std::isfinite(v)) return v;
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // the shortest text that round-trips
  if (r.ec != std::errc()) return v;
  return std::strtod(std::string(buf, r.ptr).c_str(), nullptr);
}
}  // namespace detail

namespace detail {
namespace {
std::string rangeText(const ParamInfo& i) { return "[" + formatNumber(i.lo) + ", " + formatNumber(i.hi) + "]"; }
}  // namespace

std::string shortDump(const nlohmann::json& j, std::size_t maxChars) {
  std::string s;
  try {
    // Invalid UTF-8 in a string is shown replaced rather than thrown about.
    s = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  } catch (const std::exception&) {
    s = "(unprintable value)";
  }
  if (s.size() > maxChars) s = s.substr(0, maxChars) + "...";
  return s;
}

Status checkAndConvert(const ParamInfo& info, const nlohmann::json& in, nlohmann::json& out) {
  switch (info.type) {
    case ParamType::Float: {
      if (!in.is_number()) return Error{"expected a number, got " + shortDump(in)};
      double v = in.get<double>();
      if (!std::isfinite(v)) return Error{"expected a finite number, got " + formatNumber(v)};
      if (!(v >= info.lo && v <= info.hi))
        return Error{"value " + formatNumber(v) + " is out of range " + rangeText(info) +
                     (info.unit.empty() ? "" : " " + info.unit)};
      out = static_cast<float>(v);
      return okStatus();
    }
    case ParamType::Int: {
      if (!in.is_number_integer()) return Error{"expected a whole number, got " + shortDump(in)};
      // Checked as a double first: a huge (unsigned) integer must not wrap into range.
      const double d = in.get<double>();
      if (!(d >= info.lo && d <= info.hi))
        return Error{"value " + shortDump(in) + " is out of range " + rangeText(info)};
      out = static_cast<int>(in.get<long long>());
      return okStatus();
    }
    case ParamType::Bool:
      if (!in.is_boolean()) return Error{"expected true or false, got " + shortDump(in)};
      out = in;
      return okStatus();
    case ParamType::Colour: {
      if (!in.is_array() || in.size() != 3)
        return Error{"expected a colour [r, g, b] with channels in [0, 1], got " + shortDump(in)};
      for (const auto& c : in) {
        if (!c.is_number()) return Error{"colour channels must be numbers, got " + shortDump(in)};
        double v = c.get<double>();
        if (!std::isfinite(v)) return Error{"colour channels must be finite numbers in [0, 1]"};
        if (!(v >= 0.0 && v <= 1.0))
          return Error{"colour channel " + formatNumber(v) + " is out of range [0, 1]"};
      }
      out = nlohmann::json::array({in[0].get<float>(), in[1].get<float>(), in[2].get<float>()});
      return okStatus();
    }
    case ParamType::String:
    case ParamType::Enum: {
      if (!in.is_string()) return Error{"expected a string, got " + shortDump(in)};
      std::string s = in.get<std::string>();
      if (!isValidUtf8(s)) return Error{"the value is not valid UTF-8"};
      if (!info.choices.empty()) {
        bool found = false;
        for (const auto& c : info.choices) found = found || c == s;
        if (!found) {
          std::string all;
          for (const auto& c : info.choices) all += (all.empty() ? "" : ", ") + c;
          auto near = nearestWord(s, info.choices);
          return Error{shortDump(in) + " is not one of: " + all +
                       (near ? " (did you mean \"" + *near + "\"?)" : "")};
        }
      }
      out = s;
      return okStatus();
    }
  }
  return Error{"unsupported parameter type"};
}

Result<nlohmann::json> parseSetValue(const ParamInfo& info, const std::string& value) {
  if (!isValidUtf8(value)) return Error{"the value is not valid UTF-8"};
  std::string v = trim(value);
  if (info.type == ParamType::String || info.type == ParamType::Enum) return nlohmann::json(v);
  if (info.type == ParamType::Colour) {
    if (v.size() == 7 && v[0] == '#') {
      auto hexDigit = [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; };
      if (std::all_of(v.begin() + 1, v.end(), hexDigit)) {
        auto hex = [&](std::size_t i) { return std::stoi(v.substr(i, 2), nullptr, 16) / 255.0; };
        return nlohmann::json::array({hex(1), hex(3), hex(5)});
      }
      return Error{"\"" + v + "\" is not a colour #rrggbb"};
    }
    if (auto nums = parseNumberList(v, 3)) return nlohmann::json(*nums);  // non-finite: refused by set
  }
  // Anything JSON-shaped is read as JSON (nesting limited, errors reported); anything else is a
  // word, reported as "expected a number, got \"...\"".
  const bool looksJson = !v.empty() && (v[0] == '[' || v[0] == '{' || v[0] == '"');
  if (looksJson) {
    auto j = parseJsonText(v, "");
    if (!j.ok()) return Error{"the value is not valid JSON (" + j.error().message + ")"};
    return std::move(j).value();
  }
  // Numbers in strtod's syntax ("1e999", "nan", "inf"): a non-finite one is refused here.
  if (auto d = parseDouble(v); d && !std::isfinite(*d)) return Error{"expected a finite number, got " + v};
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(v, nullptr, /*allow_exceptions=*/false);
  } catch (const std::exception&) {
    return Error{"\"" + v + "\" is not a value this key takes"};
  }
  if (j.is_discarded()) return nlohmann::json(v);
  return j;
}

std::vector<std::string> splitChoices(const char* choices) {
  if (!choices || !*choices) return {};
  return split(choices, '|');
}

std::string unknownKeyMessage(const std::string& key, const std::vector<std::string>& keys) {
  auto near = nearestWord(key, keys);
  return "unknown key \"" + key + "\"" + (near ? " (did you mean \"" + *near + "\"?)" : "");
}

int lineOfKey(const std::string& text, const std::string& dottedKey) {
  if (text.empty()) return 0;
  std::size_t pos = 0;
  for (const auto& part : split(dottedKey, '.')) {
    std::size_t p = text.find("\"" + part + "\"", pos);
    if (p == std::string::npos) return 0;
    pos = p + part.size() + 2;
  }
  int line = 1;
  for (std::size_t i = 0; i < pos && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

Status flattenJson(const nlohmann::json& j, const std::string& prefix,
                   std::vector<std::pair<std::string, const nlohmann::json*>>& out, int maxDepth) {
  // Iterative (no recursion on the input's nesting), and bounded: parameters nest a few levels.
  struct Frame {
    const nlohmann::json* obj;
    std::string prefix;
    int depth;
  };
  std::vector<Frame> stack{{&j, prefix, 1}};
  std::vector<std::pair<std::string, const nlohmann::json*>> found;
  while (!stack.empty()) {
    Frame f = std::move(stack.back());
    stack.pop_back();
    if (f.depth > maxDepth)
      return Error{"\"" + f.prefix + "\": parameters nest at most " + std::to_string(maxDepth) + " levels"};
    // Children are pushed in reverse so that leaves come out in document order.
    std::vector<Frame> children;
    for (auto it = f.obj->begin(); it != f.obj->end(); ++it) {
      std::string key = f.prefix.empty() ? it.key() : f.prefix + "." + it.key();
      if (it->is_object()) {
        children.push_back({&*it, std::move(key), f.depth + 1});
      } else {
        out.emplace_back(std::move(key), &*it);
      }
    }
    for (auto c = children.rbegin(); c != children.rend(); ++c) stack.push_back(std::move(*c));
  }
  return okStatus();
}

}  // namespace detail

Result<nlohmann::json> interpolateParam(const ParamInfo& info, const nlohmann::json& a,
                                        const nlohmann::json& b, float t) {
  nlohmann::json va, vb;
  if (Status st = detail::checkAndConvert(info, a, va); !st.ok()) return Error{"from-value: " + st.error().message};
  if (Status st = detail::checkAndConvert(info, b, vb); !st.ok()) return Error{"to-value: " + st.error().message};
  if (!std::isfinite(t)) t = 0.f;
  auto lerp = [&](const nlohmann::json& x, const nlohmann::json& y, double lo, double hi) {
    return static_cast<float>(detail::lerpInRange(x.get<double>(), y.get<double>(), t, lo, hi));
  };
  switch (info.type) {
    case ParamType::Float: return nlohmann::json(lerp(va, vb, info.lo, info.hi));
    case ParamType::Int:
      return nlohmann::json(detail::lerpIntInRange(va.get<double>(), vb.get<double>(), t, info.lo, info.hi));
    case ParamType::Colour: {
      nlohmann::json c = nlohmann::json::array();
      for (std::size_t k = 0; k < 3; ++k) c.push_back(lerp(va[k], vb[k], 0, 1));
      return c;
    }
    case ParamType::Bool:
    case ParamType::String:
    case ParamType::Enum: return detail::stepsToB(t) ? vb : va;
  }
  return Error{"unsupported parameter type"};
}

}  // namespace sf
