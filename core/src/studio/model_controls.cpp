// The studio's controls from the parameter tables (issue 14; beyond the papers): each
// ParamInfo becomes one widget description — kind, soft range, label, printf format with the
// unit, a tooltip with the help, the hard range and what a change redoes — so no parameter is
// declared a second time for the UI.
#include "sf/studio/controls.h"

#include <algorithm>
#include <cmath>

#include "sf/base/params_doc.h"
#include "sf/base/strings.h"
#include "sf/style/style.h"

namespace sf::studio {

namespace {

std::string readable(std::string s) {
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

// The key's last part; a transfer function's parts (lo, hi, at_lo, at_hi) keep its name.
std::string labelOf(const std::string& key) {
  const auto parts = split(key, '.');
  if (parts.empty()) return key;
  const std::string& last = parts.back();
  const bool transferPart = last == "lo" || last == "hi" || last == "at_lo" || last == "at_hi";
  if (transferPart && parts.size() >= 2) return readable(parts[parts.size() - 2] + " " + last);
  return readable(last);
}

std::string number(double v) { return shortestFloat(static_cast<float>(v)); }

// Decimals enough for a hundredth of the slider's span; on a log slider, also two significant
// digits at its low end (0.05 … 1 shows 0.050, not 0.05 and 0.1 alike).
int decimalsFor(double lo, double hi, bool log) {
  const double span = std::fabs(hi - lo);
  if (!(span > 0)) return 2;
  int d = static_cast<int>(std::ceil(-std::log10(span / 100.0)));
  if (log && lo > 0) d = std::max(d, static_cast<int>(std::ceil(-std::log10(lo))) + 1);
  return std::clamp(d, 0, 4);
}

std::string escapedUnit(const std::string& unit) {
  std::string out;
  for (char c : unit) out += c == '%' ? std::string("%%") : std::string(1, c);
  return unit.empty() ? "" : " " + out;
}

std::string hardRangeText(const ParamInfo& p) {
  const std::string unit = p.unit.empty() ? "" : " " + p.unit;
  switch (p.type) {
    case ParamType::Float:
    case ParamType::Int: return "range " + number(p.lo) + " … " + number(p.hi) + unit;
    case ParamType::Colour: return "each channel 0 … 1";
    case ParamType::Enum:
    case ParamType::String: {
      if (p.choices.empty()) return "any text";
      std::string all;
      for (const auto& c : p.choices) all += (all.empty() ? "" : ", ") + c;
      return "one of " + all;
    }
    case ParamType::Bool: return "on or off";
  }
  return "";
}

// The live renderer reads only the scene style's parameters; the compose tables' say nothing.
bool liveRendererParam(const std::string& key) { return style::styleParams().find(key) != nullptr; }

}  // namespace

Control controlFor(const ParamInfo& p) {
  Control c;
  c.key = p.key;
  c.label = labelOf(p.key);
  c.group = p.group.empty() ? "Other" : p.group;
  c.unit = p.unit;
  c.hardLo = p.lo;
  c.hardHi = p.hi;
  c.lo = std::clamp(p.softLo, p.lo, p.hi);
  c.hi = std::clamp(p.softHi, p.lo, p.hi);
  c.defaultValue = p.defaultValue;
  c.choices = p.choices;
  c.invalidates = p.invalidates;
  switch (p.type) {
    case ParamType::Float:
      // A log slider needs a range above 0; a table that gave none gets a linear one.
      c.kind = p.scale == ParamScale::Log && c.lo > 0 && c.hi > c.lo ? ControlKind::LogSlider : ControlKind::Slider;
      c.format = "%." + std::to_string(decimalsFor(c.lo, c.hi, c.kind == ControlKind::LogSlider)) + "f" + escapedUnit(p.unit);
      break;
    case ParamType::Int:
      c.kind = ControlKind::IntSlider;
      c.format = "%d" + escapedUnit(p.unit);
      break;
    case ParamType::Bool:
      c.kind = ControlKind::Checkbox;
      c.lo = c.hardLo = 0;
      c.hi = c.hardHi = 1;
      break;
    case ParamType::Colour:
      c.kind = ControlKind::Colour;
      c.lo = c.hardLo = 0;
      c.hi = c.hardHi = 1;
      c.format = "%.3f";
      break;
    case ParamType::Enum:
      c.kind = ControlKind::Combo;
      c.lo = c.hardLo = 0;
      c.hi = c.hardHi = p.choices.empty() ? 0 : static_cast<double>(p.choices.size() - 1);
      break;
    case ParamType::String:
      c.kind = p.choices.empty() ? ControlKind::Text : ControlKind::Combo;
      c.lo = c.hardLo = 0;
      c.hi = c.hardHi = p.choices.empty() ? 0 : static_cast<double>(p.choices.size() - 1);
      break;
  }
  c.tooltip = p.help + "\n" + hardRangeText(p);
  if (liveRendererParam(p.key)) c.tooltip += std::string("\nchanging it redoes ") + invalidatesName(p.invalidates);
  return c;
}

std::vector<ControlGroup> groupControls(const std::vector<ParamInfo>& params) {
  std::vector<ControlGroup> groups;
  for (const auto& p : params) {
    Control c = controlFor(p);
    auto g = std::find_if(groups.begin(), groups.end(), [&](const ControlGroup& x) { return x.name == c.group; });
    if (g == groups.end()) {
      groups.push_back({c.group, {}});
      g = groups.end() - 1;
    }
    g->controls.push_back(std::move(c));
  }
  return groups;
}

double sliderToValue(const Control& c, double position) {
  double v = 0;
  if (c.kind == ControlKind::LogSlider) {
    v = std::exp(std::log(c.lo) + position * (std::log(c.hi) - std::log(c.lo)));
  } else {
    v = c.lo + position * (c.hi - c.lo);
  }
  if (c.kind == ControlKind::IntSlider || c.kind == ControlKind::Combo) v = std::round(v);
  return v;
}

double valueToSlider(const Control& c, double value) {
  if (!(c.hi > c.lo)) return 0;
  if (c.kind == ControlKind::LogSlider) {
    // At or below 0 a log slider has no position; it sits far below the start.
    const double v = std::max(value, c.lo * 1e-9);
    return (std::log(v) - std::log(c.lo)) / (std::log(c.hi) - std::log(c.lo));
  }
  return (value - c.lo) / (c.hi - c.lo);
}

bool matchesFilter(const Control& c, const std::string& filter) {
  const std::string f = toLower(trim(filter));
  if (f.empty()) return true;
  const std::string help = c.tooltip.substr(0, c.tooltip.find('\n'));  // the tooltip's first line
  for (const std::string* s : {&c.key, &c.label, &c.group, &help})
    if (toLower(*s).find(f) != std::string::npos) return true;
  return false;
}

}  // namespace sf::studio
