// Colours for models that carry none (most OBJ and CAD exports): a colour per component from a
// pleasant palette, as Blender's Workbench does per object, or from name patterns.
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

// One display colour (0..1) per component, following style.colour.source. Palette colours of
// components holding over 15% of the model's surface (terrain, ground plates) are desaturated.
std::vector<glm::vec3> componentColours(const scene::Scene& s, const Style& st,
                                        const std::vector<ColourRule>& rules);

// A palette colour for a name: stable across runs and platforms (hash of the name).
glm::vec3 paletteColour(const std::string& name, Palette palette, float variation);

}  // namespace sf::style
