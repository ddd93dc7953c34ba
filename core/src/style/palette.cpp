// Colours for components that carry none (beyond the paper: Cole et al. take the model's own
// colours). The default, `illustrator`, is a scene-level palette in CIE LCh: low chroma, hues
// given per name group (the first word of a component's name: "IfcWindow", "AXIS"), lightness
// and small hue steps per family within the group, and the component with the largest surface
// (terrain, a ground plate, a base) near-neutral. `workbench`, `pastel` and `earth` colour each
// name on its own (a hash of its family), as Blender's Workbench does per object.
#include "sf/style/palette.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <map>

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

// The name-hashed palettes (workbench, pastel, earth).
glm::vec3 hashedColour(const std::string& name, Palette palette, float variation) {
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

}  // namespace

glm::vec3 srgbFromLch(float L, float C, float hueDeg) {
  const float h = glm::radians(hueDeg);
  const float a = C * std::cos(h), b = C * std::sin(h);
  // CIE Lab (D65) -> XYZ -> linear sRGB -> the sRGB curve.
  const float fy = (L + 16.f) / 116.f, fx = fy + a / 500.f, fz = fy - b / 200.f;
  auto finv = [](float t) {
    constexpr float d = 6.f / 29.f;
    return t > d ? t * t * t : 3.f * d * d * (t - 4.f / 29.f);
  };
  const float X = 0.95047f * finv(fx), Y = finv(fy), Z = 1.08883f * finv(fz);
  const glm::vec3 lin(3.2404542f * X - 1.5371385f * Y - 0.4985314f * Z, -0.9692660f * X + 1.8760108f * Y + 0.0415560f * Z,
                      0.0556434f * X - 0.2040259f * Y + 1.0572252f * Z);
  auto encode = [](float v) {
    v = std::clamp(v, 0.f, 1.f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.f / 2.4f) - 0.055f;
  };
  return {encode(lin.r), encode(lin.g), encode(lin.b)};
}

PaletteName paletteName(const std::string& name) {
  // Words: runs of letters (bytes >= 0x80 count as letters, "Gelände") and runs of digits.
  // Words mixing both are ids (IFC GUIDs, 0 A.D.'s "e1453" entity numbers) and go; so do the
  // trailing numbers of a part ("_0001_003", ".002") and a file extension left in a name.
  std::vector<std::string> words;
  std::string w;
  bool digits = false, letters = false;
  auto flush = [&] {
    if (!w.empty() && !(digits && letters)) words.push_back(toLower(w));
    w.clear();
    digits = letters = false;
  };
  for (unsigned char c : name) {
    const bool digit = std::isdigit(c) != 0, letter = c >= 0x80 || std::isalpha(c) != 0;
    if (!digit && !letter) {
      flush();
      continue;
    }
    w.push_back(static_cast<char>(c));
    digits |= digit;
    letters |= letter;
  }
  flush();
  auto isNumber = [](const std::string& s) { return std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); }); };
  while (!words.empty() && (isNumber(words.back()) || words.back() == "dae" || words.back() == "xml" ||
                            words.back() == "obj" || words.back() == "3ds" || words.back() == "wrl"))
    words.pop_back();
  PaletteName out;
  for (const auto& x : words) {
    if (out.group.empty() && !isNumber(x)) out.group = x;
    out.family += (out.family.empty() ? "" : " ") + x;
  }
  return out;
}

std::vector<glm::vec3> componentColours(const scene::Scene& s, const Style& st,
                                        const std::vector<ColourRule>& rules) {
  // Surface area per component: the few components that dominate the model (terrain, a ground
  // plate, a hull) get a quieter palette colour so they do not overwhelm the picture.
  const std::size_t n = s.components.size();
  std::vector<double> area(n, 0.0);
  double total = 0.0;
  for (std::size_t ci = 0; ci < n; ++ci) {
    const auto& c = s.components[ci];
    const auto& m = s.mesh;
    for (std::uint32_t t = c.firstIndex; t + 2 < c.firstIndex + c.indexCount && t + 2 < m.indices.size(); t += 3) {
      glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], d = m.positions[m.indices[t + 2]];
      area[ci] += 0.5 * glm::length(glm::cross(b - a, d - a));
    }
    total += area[ci];
  }
  const std::size_t largest = n ? static_cast<std::size_t>(std::max_element(area.begin(), area.end()) - area.begin()) : 0;

  // Illustrator: name groups ranked by their surface, hues a golden angle apart from a warm sand;
  // the families of a group ranked likewise, each a small lightness and hue step from the last.
  // Components whose names say nothing (one group, one family) are told apart by size instead.
  std::vector<glm::vec3> lch(n, glm::vec3(80.f, 0.f, 0.f));  // L, C, h (degrees)
  if (st.palette == Palette::Illustrator && n > 0) {
    std::vector<PaletteName> names(n);
    std::map<std::string, double> groupArea;
    std::map<std::pair<std::string, std::string>, double> familyArea;
    for (std::size_t ci = 0; ci < n; ++ci) {
      names[ci] = paletteName(s.components[ci].name);
      groupArea[names[ci].group] += area[ci];
      familyArea[{names[ci].group, names[ci].family}] += area[ci];
    }
    if (familyArea.size() == 1 && n > 1) {
      familyArea.clear();
      for (std::size_t ci = 0; ci < n; ++ci) {
        const int bucket = area[ci] > 0 && total > 0 ? static_cast<int>(std::floor(std::log2(area[ci] / total))) : -99;
        names[ci].family += " size " + std::to_string(bucket);
        familyArea[{names[ci].group, names[ci].family}] += area[ci];
      }
    }
    auto ranks = [](const auto& areas) {  // largest first, ties by key
      std::vector<std::pair<double, typename std::decay_t<decltype(areas)>::key_type>> v;
      for (const auto& [k, a] : areas) v.push_back({-a, k});
      std::sort(v.begin(), v.end());
      std::map<typename std::decay_t<decltype(areas)>::key_type, int> r;
      for (const auto& e : v) r.emplace(e.second, static_cast<int>(r.size()));
      return r;
    };
    const auto groupRank = ranks(groupArea);
    std::map<std::string, std::map<std::string, double>> familiesOf;
    for (const auto& [k, a] : familyArea) familiesOf[k.first][k.second] = a;
    std::map<std::string, std::map<std::string, int>> familyRank;
    for (const auto& [g, fams] : familiesOf) familyRank[g] = ranks(fams);
    const float v = std::clamp(st.paletteVariation, 0.f, 1.f);
    const float chroma = std::min(6.f + 10.f * v, 12.f);  // 6..12
    for (std::size_t ci = 0; ci < n; ++ci) {
      const int g = groupRank.at(names[ci].group), f = familyRank.at(names[ci].group).at(names[ci].family);
      // Steps in [-1, 1] that spread the first families evenly (the golden ratio's sequence).
      const float step = f == 0 ? 0.f : 2.f * (static_cast<float>(f) * 0.618034f - std::floor(static_cast<float>(f) * 0.618034f)) - 1.f;
      const float hue = 70.f + 137.50776f * static_cast<float>(g) + 14.f * v * step;
      const float L = 80.f + 8.f * step * std::max(v, 0.25f);
      lch[ci] = glm::vec3(L, chroma * (1.f - 0.25f * std::abs(step)), hue);
    }
  }

  std::vector<glm::vec3> out;
  out.reserve(n);
  for (std::size_t ci = 0; ci < n; ++ci) {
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
    const double share = total > 0 ? area[ci] / total : 0.0;
    if (st.colourSource == ColourSource::White) col = glm::vec3(0.92f);
    else if (rule) col = rule->colour;
    else if (st.colourSource == ColourSource::Material || (st.colourSource == ColourSource::Auto && c.hasMaterialColour))
      col = c.hasMaterialColour ? c.materialColour : glm::vec3(0.8f);
    else if (st.palette == Palette::Illustrator) {
      glm::vec3 p = lch[ci];
      if (n > 1 && ci == largest) p = glm::vec3(86.f, std::min(p.y, 4.f), p.z);  // the ground: near-neutral
      else if (n > 3 && share > 0.15) p.y *= 0.5f;
      col = srgbFromLch(p.x, p.y, p.z);
    } else {
      col = hashedColour(c.name, st.palette, st.paletteVariation);
      if (share > 0.15 && n > 3) {
        float grey = 0.2126f * col.r + 0.7152f * col.g + 0.0722f * col.b;
        col = glm::mix(glm::vec3(grey), col, 0.3f);  // keep a hint of its hue
      }
    }
    out.push_back(col);
  }
  return out;
}

}  // namespace sf::style
