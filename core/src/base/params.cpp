#include "sf/base/params.h"

#include <cmath>
#include <sstream>

#include "sf/base/strings.h"

namespace sf {

const char* paramTypeName(ParamType t) {
  switch (t) {
    case ParamType::Float: return "float";
    case ParamType::Int: return "int";
    case ParamType::Bool: return "bool";
    case ParamType::Colour: return "colour";
    case ParamType::String: return "string";
  }
  return "?";
}

namespace detail {
namespace {
std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
std::string rangeText(const ParamInfo& i) { return "[" + fmt(i.lo) + ", " + fmt(i.hi) + "]"; }
}  // namespace

Status checkAndConvert(const ParamInfo& info, const nlohmann::json& in, nlohmann::json& out) {
  switch (info.type) {
    case ParamType::Float: {
      if (!in.is_number()) return Error{"expected a number, got " + in.dump()};
      double v = in.get<double>();
      if (!std::isfinite(v) || v < info.lo || v > info.hi)
        return Error{"value " + fmt(v) + " is out of range " + rangeText(info) +
                     (info.unit.empty() ? "" : " " + info.unit)};
      out = static_cast<float>(v);
      return okStatus();
    }
    case ParamType::Int: {
      if (!in.is_number_integer()) return Error{"expected a whole number, got " + in.dump()};
      long v = in.get<long>();
      if (v < info.lo || v > info.hi)
        return Error{"value " + std::to_string(v) + " is out of range " + rangeText(info)};
      out = static_cast<int>(v);
      return okStatus();
    }
    case ParamType::Bool:
      if (!in.is_boolean()) return Error{"expected true or false, got " + in.dump()};
      out = in;
      return okStatus();
    case ParamType::Colour: {
      if (!in.is_array() || in.size() != 3)
        return Error{"expected a colour [r, g, b] with channels in [0, 1], got " + in.dump()};
      for (const auto& c : in) {
        if (!c.is_number()) return Error{"colour channels must be numbers, got " + in.dump()};
        double v = c.get<double>();
        if (!(v >= 0.0 && v <= 1.0))
          return Error{"colour channel " + fmt(v) + " is out of range [0, 1]"};
      }
      out = nlohmann::json::array({in[0].get<float>(), in[1].get<float>(), in[2].get<float>()});
      return okStatus();
    }
    case ParamType::String: {
      if (!in.is_string()) return Error{"expected a string, got " + in.dump()};
      std::string s = in.get<std::string>();
      if (!info.choices.empty()) {
        bool found = false;
        for (const auto& c : info.choices) found = found || c == s;
        if (!found) {
          std::string all;
          for (const auto& c : info.choices) all += (all.empty() ? "" : ", ") + c;
          auto near = nearestWord(s, info.choices);
          return Error{"\"" + s + "\" is not one of: " + all +
                       (near ? " (did you mean \"" + *near + "\"?)" : "")};
        }
      }
      out = s;
      return okStatus();
    }
  }
  return Error{"unsupported parameter type"};
}

nlohmann::json parseSetValue(const ParamInfo& info, const std::string& value) {
  std::string v = trim(value);
  if (info.type == ParamType::String) return v;
  if (info.type == ParamType::Colour) {
    if (v.size() == 7 && v[0] == '#') {
      auto hex = [&](int i) { return std::stoi(v.substr(static_cast<std::size_t>(i), 2), nullptr, 16) / 255.0; };
      try {
        return nlohmann::json::array({hex(1), hex(3), hex(5)});
      } catch (...) {
        return v;
      }
    }
    if (auto nums = parseNumberList(v, 3)) return nlohmann::json(*nums);
  }
  nlohmann::json j = nlohmann::json::parse(v, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return v;  // reported as "expected a number, got \"...\""
  return j;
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

void flattenJson(const nlohmann::json& j, const std::string& prefix,
                 std::vector<std::pair<std::string, const nlohmann::json*>>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) flattenJson(*it, key, out);
    else out.emplace_back(key, &*it);
  }
}

}  // namespace detail
}  // namespace sf
