// The mapping from a parameter table's metadata (sf/base/params.h) to the studio's controls
// (issue 14): every style parameter appears as a control generated from the one table — grouped,
// with its soft range, unit, help tooltip and reset. No ImGui here: the app draws a Control with
// the widget its kind names.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sf/base/params.h"

namespace sf::studio {

enum class ControlKind { Slider, LogSlider, IntSlider, Checkbox, Colour, Combo, Text };

struct Control {
  std::string key;      // "focus.d1"
  std::string label;    // "d1" (the key's last part, readable: "sample_spacing_px" ->
                        // "sample spacing px"; a transfer function's four parts keep its name:
                        // "line_width.at_lo" -> "line width at lo")
  std::string group;    // the table's group ("Focus")
  ControlKind kind = ControlKind::Slider;
  double lo = 0, hi = 1;          // the slider's range: the soft range
  double hardLo = 0, hardHi = 1;  // typed values are clamped to the hard range
  std::string unit;
  std::string format;   // printf format for the value with its unit ("%.2f px")
  std::string tooltip;  // the help, then the hard range and (for the live renderer's style
                        // parameters) what a change redoes
  nlohmann::json defaultValue;
  std::vector<std::string> choices;  // Combo
  Invalidates invalidates = Invalidates::Emphasis;
};

Control controlFor(const ParamInfo& p);

struct ControlGroup {
  std::string name;
  std::vector<Control> controls;
};
// Controls grouped by their table group, groups in first-appearance order.
std::vector<ControlGroup> groupControls(const std::vector<ParamInfo>& params);

// Slider position in [0, 1] <-> value (log sliders evenly in log(value)); values outside the
// soft range map outside [0, 1] and back again.
double sliderToValue(const Control& c, double position);
double valueToSlider(const Control& c, double value);

// Case-insensitive substring filter over key, label, group and help (the search box).
bool matchesFilter(const Control& c, const std::string& filter);

}  // namespace sf::studio
