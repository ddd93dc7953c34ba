// Colours for models that carry none (most OBJ and CAD exports): a calm colour per component from
// an illustrator's palette (or a name-hashed one, as Blender's Workbench does per object), or
// from name patterns.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "sf/scene/scene.h"
#include "sf/style/style.h"

namespace sf::style {

// "IfcWindow*" -> a glass blue. Patterns are globs matched against the component's name, mesh
// name and material name; the first matching rule wins.
struct ColourRule {
  std::string pattern;
  glm::vec3 colour{0.8f};
  bool operator==(const ColourRule&) const = default;
};

// One display colour (0..1, sRGB) per component, following style.colour.source. With the
// illustrator palette (the default) the component with the largest surface (terrain, a ground
// plate) is near-neutral (LCh chroma <= 4) and the others lie at chroma 6..12 (by
// colour.variation), one hue per name group; with the others, palette colours of components
// holding over 15% of the model's surface are desaturated.
std::vector<glm::vec3> componentColours(const scene::Scene& s, const Style& st,
                                        const std::vector<ColourRule>& rules);

// What the illustrator palette reads in a component's name: its group (the first word, which
// picks the hue) and its family (every word but ids and trailing part numbers, which picks a
// small step within the group's hue). "IfcWallStandardCase_Wand-Ext_3rPX_Juz59" -> group
// "ifcwallstandardcase", family "ifcwallstandardcase wand ext"; "AXIS_04_OBJ-0001/AOBJ_0001_003"
// -> "axis", "axis 04 obj 0001 aobj".
struct PaletteName {
  std::string group;
  std::string family;
};
PaletteName paletteName(const std::string& name);

// CIE LCh (D65; L 0..100, C, hue in degrees) to sRGB in 0..1 (clamped).
glm::vec3 srgbFromLch(float L, float C, float hueDeg);

}  // namespace sf::style
