#include "sf/style/palette.h"

#include <cmath>
#include <cstdint>

#include "sf/base/strings.h"

namespace sf::style {
namespace {

std::uint32_t hashName(const std::string& s) {
  std::uint32_t h = 2166136261u;
  for (unsigned char c : s) {
    h ^= c;
    h *= 16777619u;
  }
  return h;
}

glm::vec3 hsv(float h, float s, float v) {
  h = h - std::floor(h);
  float i = std::floor(h * 6.f), f = h * 6.f - i;
  float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (static_cast<int>(i) % 6) {
    case 0: return {v, t, p};
    case 1: return {q, v, p};
    case 2: return {p, v, t};
    case 3: return {p, q, v};
    case 4: return {t, p, v};
    default: return {v, p, q};
  }
}

// Components of one building element often differ only by a suffix ("IfcWall_3rPX..."): colour
// by the name up to the last '_' or digit run, so an element's parts agree.
std::string familyOf(const std::string& name) {
  std::size_t end = name.size();
  while (end > 0 && (std::isdigit(static_cast<unsigned char>(name[end - 1])) || name[end - 1] == '.'))
    --end;
  return end == 0 ? name : name.substr(0, end);
}

}  // namespace

glm::vec3 paletteColour(const std::string& name, Palette palette, float variation) {
  std::uint32_t h = hashName(familyOf(name));
  float u = static_cast<float>(h & 0xffff) / 65535.f;
  float w = static_cast<float>((h >> 16) & 0xff) / 255.f;
  if (palette == Palette::Pastel) return hsv(u, 0.08f + 0.25f * variation, 0.92f + 0.05f * w);
  if (palette == Palette::Earth) {
    float hue = 0.05f + 0.09f * u;  // ochres, terracottas, sand
    return hsv(hue, 0.15f + 0.4f * variation * w, 0.78f + 0.15f * (1 - w));
  }
  // workbench: muted, evenly spread hues, bright values — readable under a single key light.
  return hsv(u, 0.12f + 0.4f * variation, 0.80f + 0.12f * w);
}

std::vector<glm::vec3> componentColours(const scene::Scene& s, const Style& st,
                                        const std::vector<ColourRule>& rules) {
  // Surface area per component: the few components that dominate the model (terrain, a ground
  // plate, a hull) get a quieter palette colour so they do not overwhelm the picture.
  std::vector<double> area(s.components.size(), 0.0);
  double total = 0.0;
  for (std::size_t ci = 0; ci < s.components.size(); ++ci) {
    const auto& c = s.components[ci];
    for (std::uint32_t t = c.firstIndex; t + 2 < c.firstIndex + c.indexCount; t += 3) {
      const auto& m = s.mesh;
      glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], d = m.positions[m.indices[t + 2]];
      area[ci] += 0.5 * glm::length(glm::cross(b - a, d - a));
    }
    total += area[ci];
  }
  std::vector<glm::vec3> out;
  out.reserve(s.components.size());
  for (std::size_t ci = 0; ci < s.components.size(); ++ci) {
    const auto& c = s.components[ci];
    const ColourRule* rule = nullptr;
    for (const auto& r : rules) {
      if (globMatch(r.pattern, c.name) || globMatch(r.pattern, c.meshName) ||
          globMatch(r.pattern, c.materialName)) {
        rule = &r;
        break;
      }
    }
    glm::vec3 col;
    if (st.colourSource == ColourSource::White) col = glm::vec3(0.92f);
    else if (rule) col = rule->colour;
    else if (st.colourSource == ColourSource::Material || (st.colourSource == ColourSource::Auto && c.hasMaterialColour))
      col = c.hasMaterialColour ? c.materialColour : glm::vec3(0.8f);
    else {
      col = paletteColour(c.name, st.palette, st.paletteVariation);
      double share = total > 0 ? area[ci] / total : 0.0;
      if (share > 0.15 && s.components.size() > 3) {
        float grey = 0.2126f * col.r + 0.7152f * col.g + 0.0722f * col.b;
        col = glm::mix(glm::vec3(grey), col, 0.3f);  // keep a hint of its hue
      }
    }
    out.push_back(col);
  }
  return out;
}

}  // namespace sf::style
