// The eye-tracking study's eight kinds of stimulus (Cole et al. 2006, §4.1), as styles.
#include "sf/eval/stimuli.h"

#include <array>
#include <string>

namespace sf::eval {
namespace {

using T = Treatment;
constexpr std::array<StimulusType, 8> kTypes{{
    {1, T::Uniform, T::Uniform, "uniform", "color and lines with uniform level of focus in the scene"},
    {2, T::Uniform, T::Absent, "uniform-colour-no-lines", "uniform color only, no lines"},
    {3, T::Absent, T::Uniform, "uniform-lines-no-colour", "uniform lines only, no color"},
    {4, T::Emphasised, T::Emphasised, "emphasis", "emphasis of color and lines, based on a single focal point"},
    {5, T::Emphasised, T::Uniform, "emphasis-colour-uniform-lines", "emphasis in color only, with uniform lines"},
    {6, T::Uniform, T::Emphasised, "emphasis-lines-uniform-colour", "emphasis in lines only, with uniform color"},
    {7, T::Emphasised, T::Absent, "emphasis-colour-no-lines", "emphasis in color only, no lines"},
    {8, T::Absent, T::Emphasised, "emphasis-lines-no-colour", "emphasis in lines only, no color"},
}};

// Every transfer function of `group` held at its value at E = level. The transfer functions are
// found in the table (each expands to KEY.lo, .hi, .at_lo, .at_hi), so an effect added to the
// group is held with the others.
void holdGroup(style::Style& s, const char* group, float level) {
  const auto& table = style::styleParams();
  static const std::string kAtLo = ".at_lo";
  for (const auto& e : table.entries()) {
    const std::string& key = e.info.key;
    if (e.info.group != group || key.size() <= kAtLo.size() ||
        key.compare(key.size() - kAtLo.size(), kAtLo.size(), kAtLo) != 0)
      continue;
    const std::string stem = key.substr(0, key.size() - kAtLo.size());
    const auto* lo = table.find(stem + ".lo");
    const auto* hi = table.find(stem + ".hi");
    const auto* atHi = table.find(stem + ".at_hi");
    if (!lo || !hi || !atHi) continue;
    const Transfer f(table.get(s, *lo).get<float>(), table.get(s, *hi).get<float>(),
                     table.get(s, e).get<float>(), table.get(s, *atHi).get<float>());
    const float v = f(level);
    // The value lies between at_lo and at_hi, both in range: set cannot fail.
    (void)table.set(s, e, v);
    (void)table.set(s, *atHi, v);
  }
}

}  // namespace

std::span<const StimulusType> stimulusTypes() { return kTypes; }

Result<StimulusType> stimulusType(int number) {
  if (number < 1 || number > static_cast<int>(kTypes.size()))
    return Error{"stimulus type " + std::to_string(number) + ": the paper's types are 1 to 8"};
  return kTypes[static_cast<std::size_t>(number - 1)];
}

bool isControl(const StimulusType& t) { return t.colour != T::Emphasised && t.lines != T::Emphasised; }

StimulusType controlFor(const StimulusType& test) {
  auto uniform = [](Treatment x) { return x == T::Absent ? T::Absent : T::Uniform; };
  for (const auto& t : kTypes)
    if (t.colour == uniform(test.colour) && t.lines == uniform(test.lines)) return t;
  return kTypes[0];  // unreachable: every pair of uniform/absent is a control type but "neither"
}

style::Style stimulusStyle(const style::Style& s, const StimulusType& t, float uniformLevel) {
  style::Style out = s;
  if (t.colour == T::Uniform) holdGroup(out, style::kColourEffects.group, uniformLevel);
  if (t.lines == T::Uniform) holdGroup(out, style::kLineEffects.group, uniformLevel);
  if (t.colour == T::Absent) out.fade = Transfer(s.fade.lo, s.fade.hi, 1.f, 1.f);
  if (t.lines == T::Absent) out.linesEnabled = false;
  return out;
}

}  // namespace sf::eval
