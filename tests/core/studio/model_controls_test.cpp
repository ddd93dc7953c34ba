// Controls from the tables: every style and compose parameter has one, within its hard range,
// its default on the slider, its help in the tooltip, and slider positions that round-trip.
#include <cmath>

#include <gtest/gtest.h>

#include "sf/compose/styles.h"
#include "sf/studio/controls.h"
#include "sf/style/style.h"

using namespace sf;
using namespace sf::studio;

namespace {

std::vector<ParamInfo> everyParam() {
  std::vector<ParamInfo> all = style::styleParams().infos();
  for (auto& p : compose::allStyleParams()) all.push_back(p);
  return all;
}

bool isSlider(ControlKind k) {
  return k == ControlKind::Slider || k == ControlKind::LogSlider || k == ControlKind::IntSlider;
}

}  // namespace

TEST(StudioControls, EveryParameterHasAControlWithinItsRange) {
  const auto params = everyParam();
  ASSERT_GT(params.size(), 60u);
  for (const auto& p : params) {
    SCOPED_TRACE(p.key);
    const Control c = controlFor(p);
    EXPECT_EQ(c.key, p.key);
    EXPECT_FALSE(c.label.empty());
    EXPECT_FALSE(c.group.empty());
    EXPECT_LE(c.hardLo, c.lo);
    EXPECT_LE(c.lo, c.hi);
    EXPECT_LE(c.hi, c.hardHi);
    EXPECT_NE(c.tooltip.find(p.help), std::string::npos);
    EXPECT_EQ(c.defaultValue, p.defaultValue);
    switch (p.type) {
      case ParamType::Float:
        EXPECT_EQ(c.kind, p.scale == ParamScale::Log ? ControlKind::LogSlider : ControlKind::Slider);
        EXPECT_GE(p.defaultValue.get<double>(), c.hardLo);
        EXPECT_LE(p.defaultValue.get<double>(), c.hardHi);
        EXPECT_NE(c.tooltip.find("range "), std::string::npos);
        break;
      case ParamType::Int:
        EXPECT_EQ(c.kind, ControlKind::IntSlider);
        EXPECT_GE(p.defaultValue.get<double>(), c.hardLo);
        EXPECT_LE(p.defaultValue.get<double>(), c.hardHi);
        break;
      case ParamType::Bool: EXPECT_EQ(c.kind, ControlKind::Checkbox); break;
      case ParamType::Colour: EXPECT_EQ(c.kind, ControlKind::Colour); break;
      case ParamType::Enum:
        EXPECT_EQ(c.kind, ControlKind::Combo);
        EXPECT_NE(std::find(c.choices.begin(), c.choices.end(), p.defaultValue.get<std::string>()), c.choices.end());
        break;
      case ParamType::String:
        EXPECT_EQ(c.kind, p.choices.empty() ? ControlKind::Text : ControlKind::Combo);
        break;
    }
    if (!p.unit.empty() && isSlider(c.kind)) {
      EXPECT_NE(c.format.find(p.unit), std::string::npos) << c.format;
    }
  }
}

TEST(StudioControls, SliderPositionsRoundTrip) {
  for (const auto& p : everyParam()) {
    const Control c = controlFor(p);
    if (c.kind != ControlKind::Slider && c.kind != ControlKind::LogSlider) continue;
    SCOPED_TRACE(p.key);
    EXPECT_NEAR(sliderToValue(c, 0), c.lo, 1e-9 * std::max(1.0, std::fabs(c.lo)));
    EXPECT_NEAR(sliderToValue(c, 1), c.hi, 1e-9 * std::max(1.0, std::fabs(c.hi)));
    for (double pos : {-0.25, 0.0, 0.1, 0.5, 0.77, 1.0, 1.3}) {
      const double v = sliderToValue(c, pos);
      EXPECT_NEAR(valueToSlider(c, v), pos, 1e-9);
    }
    const double d = p.defaultValue.get<double>();
    if (d > 0 || c.kind == ControlKind::Slider) {
      EXPECT_NEAR(sliderToValue(c, valueToSlider(c, d)), d, 1e-6 * std::max(1.0, d));
    }
  }
}

TEST(StudioControls, LogSlidersAreEvenInLog) {
  int seen = 0;
  for (const auto& p : everyParam()) {
    const Control c = controlFor(p);
    if (c.kind != ControlKind::LogSlider) continue;
    ++seen;
    SCOPED_TRACE(p.key);
    EXPECT_GT(c.lo, 0);
    // Half-way is the geometric mean; equal steps multiply by equal factors.
    EXPECT_NEAR(sliderToValue(c, 0.5), std::sqrt(c.lo * c.hi), 1e-9 * c.hi);
    EXPECT_NEAR(sliderToValue(c, 0.75) / sliderToValue(c, 0.5), sliderToValue(c, 0.5) / sliderToValue(c, 0.25), 1e-9);
  }
  EXPECT_GT(seen, 3);
}

TEST(StudioControls, IntSlidersGiveWholeNumbers) {
  const Control c = controlFor(compose::bilateralParams().find("bilateral.diameter_px")->info);
  EXPECT_EQ(c.kind, ControlKind::IntSlider);
  EXPECT_EQ(c.format, "%d px");
  for (double pos : {0.0, 0.13, 0.5, 0.91, 1.0}) {
    const double v = sliderToValue(c, pos);
    EXPECT_EQ(v, std::round(v));
    EXPECT_GE(v, c.lo);
    EXPECT_LE(v, c.hi);
  }
}

TEST(StudioControls, LabelsTooltipsAndGroups) {
  const auto& t = style::styleParams();
  const Control d1 = controlFor(t.find("focus.d1")->info);
  EXPECT_EQ(d1.label, "d1");
  EXPECT_EQ(d1.group, "Focus");
  EXPECT_NE(d1.tooltip.find("range 0 … 2"), std::string::npos) << d1.tooltip;
  EXPECT_NE(d1.tooltip.find("changing it redoes emphasis"), std::string::npos) << d1.tooltip;
  const Control width = controlFor(t.find("line_width.at_lo")->info);
  EXPECT_EQ(width.label, "line width at lo");
  EXPECT_EQ(width.kind, ControlKind::LogSlider);
  EXPECT_EQ(width.format, "%.2f px");  // 0.25 … 4 on a log scale: two decimals at the low end
  const Control spacing = controlFor(t.find("lines.sample_spacing_px")->info);
  EXPECT_EQ(spacing.label, "sample spacing px");
  EXPECT_NE(spacing.tooltip.find("changing it redoes line selection"), std::string::npos);
  // Compose parameters are not read by the live renderer: nothing is said to be redone.
  const Control tau = controlFor(compose::linesParams().find("lines.tau")->info);
  EXPECT_EQ(tau.tooltip.find("redoes"), std::string::npos) << tau.tooltip;

  const auto groups = groupControls(t.infos());
  ASSERT_FALSE(groups.empty());
  EXPECT_EQ(groups[0].name, "Focus");
  std::size_t total = 0;
  for (const auto& g : groups) {
    total += g.controls.size();
    for (const auto& c : g.controls) EXPECT_EQ(c.group, g.name);
    for (const auto& h : groups) EXPECT_TRUE(&h == &g || h.name != g.name) << "group " << g.name << " appears twice";
  }
  EXPECT_EQ(total, t.entries().size());
}

TEST(StudioControls, FilterMatchesKeyLabelGroupAndHelpIgnoringCase) {
  const Control d1 = controlFor(style::styleParams().find("focus.d1")->info);
  EXPECT_TRUE(matchesFilter(d1, ""));
  EXPECT_TRUE(matchesFilter(d1, "FOCUS.D"));
  EXPECT_TRUE(matchesFilter(d1, "focus"));
  EXPECT_TRUE(matchesFilter(d1, "beyond which"));  // the help
  EXPECT_FALSE(matchesFilter(d1, "saturation"));
  EXPECT_FALSE(matchesFilter(d1, "redoes"));  // the tooltip's other lines are not searched
}

TEST(StudioControls, StyleAndComposeKeysNeverCollide) {
  // Scene mode takes style keys, Image mode compose keys; the tooltip tells them apart by key.
  for (const auto& p : compose::allStyleParams()) EXPECT_EQ(style::styleParams().find(p.key), nullptr) << p.key;
}
