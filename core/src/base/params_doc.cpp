#include "sf/base/params_doc.h"

#include <algorithm>
#include <charconv>
#include <sstream>

namespace sf {

std::string shortestFloat(float v) {
  char buf[64];
  // Without a format, to_chars writes the shortest text that round-trips (C++17).
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return r.ec == std::errc() ? std::string(buf, r.ptr) : std::string("?");
}

std::string paramValueText(const ParamInfo& info, const nlohmann::json& v) {
  switch (info.type) {
    case ParamType::Float:
      if (v.is_number()) return shortestFloat(v.get<float>());
      break;
    case ParamType::Colour:
      if (v.is_array() && v.size() == 3 && v[0].is_number() && v[1].is_number() && v[2].is_number())
        return "[" + shortestFloat(v[0].get<float>()) + ", " + shortestFloat(v[1].get<float>()) + ", " +
               shortestFloat(v[2].get<float>()) + "]";
      break;
    default: break;
  }
  return detail::shortDump(v);
}

namespace {

std::string rangeText(const ParamInfo& i) {
  switch (i.type) {
    case ParamType::Float:
    case ParamType::Int:
      return shortestFloat(static_cast<float>(i.lo)) + " … " + shortestFloat(static_cast<float>(i.hi));
    case ParamType::Bool: return "true / false";
    case ParamType::Colour: return "[r, g, b] in 0 … 1";
    case ParamType::String:
    case ParamType::Enum: {
      if (i.choices.empty()) return "any text";
      std::string s;
      for (const auto& c : i.choices) s += (s.empty() ? "" : " / ") + c;
      return s;
    }
  }
  return "";
}

// The slider's range; only numbers have one.
std::string sliderText(const ParamInfo& i) {
  if (i.type != ParamType::Float && i.type != ParamType::Int) return "";
  return shortestFloat(static_cast<float>(i.softLo)) + " … " + shortestFloat(static_cast<float>(i.softHi)) +
         (i.scale == ParamScale::Log ? " (log)" : "");
}

// A Markdown table cell: '|' would end it.
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

template <class F>
void forEachGroup(const std::vector<ParamInfo>& params, F&& onGroup) {
  std::vector<std::string> groups;
  for (const auto& p : params)
    if (std::find(groups.begin(), groups.end(), p.group) == groups.end()) groups.push_back(p.group);
  for (const auto& g : groups) {
    std::vector<const ParamInfo*> in;
    for (const auto& p : params)
      if (p.group == g) in.push_back(&p);
    onGroup(g, in);
  }
}

}  // namespace

std::string paramsMarkdown(const std::vector<ParamInfo>& params, const ParamDocOptions& o) {
  std::ostringstream s;
  const std::string heading(static_cast<std::size_t>(std::max(o.headingLevel, 1)), '#');
  bool first = true;
  forEachGroup(params, [&](const std::string& group, const std::vector<const ParamInfo*>& in) {
    s << (first ? "" : "\n") << heading << ' ' << (group.empty() ? "Other" : group) << "\n\n";
    first = false;
    s << "| key | type | default | range | slider | unit |" << (o.invalidates ? " redoes |" : "")
      << " meaning |\n|---|---|---|---|---|---|" << (o.invalidates ? "---|" : "") << "---|\n";
    for (const ParamInfo* p : in) {
      s << "| `" << p->key << "` | " << paramTypeName(p->type) << " | `"
        << cell(paramValueText(*p, p->defaultValue)) << "` | " << cell(rangeText(*p)) << " | "
        << sliderText(*p) << " | " << cell(p->unit) << " | ";
      if (o.invalidates) s << invalidatesName(p->invalidates) << " | ";
      s << cell(p->help) << " |\n";
    }
  });
  return s.str();
}

std::string paramsText(const std::vector<ParamInfo>& params, const ParamDocOptions& o) {
  std::ostringstream s;
  bool first = true;
  forEachGroup(params, [&](const std::string& group, const std::vector<const ParamInfo*>& in) {
    s << (first ? "" : "\n") << (group.empty() ? "Other" : group) << ":\n";
    first = false;
    for (const ParamInfo* p : in) {
      s << "  " << p->key << "  (" << paramTypeName(p->type) << ", default "
        << paramValueText(*p, p->defaultValue) << ", " << rangeText(*p) << (p->unit.empty() ? "" : " " + p->unit);
      if (const std::string slider = sliderText(*p); !slider.empty()) s << ", slider " << slider;
      if (o.invalidates) s << ", redoes " << invalidatesName(p->invalidates);
      s << ")\n      " << p->help << "\n";
    }
  });
  return s.str();
}

}  // namespace sf
