// The colour pass's shading normals, chosen per component from its geometry (beyond the paper:
// Cole et al. light every face flat). A tessellated curved surface (a teapot, an engine boss, a
// cylinder's side) is lit from normals interpolated across its faces; a boxy or planar part keeps
// its facets. Both backends draw from these per-corner normals (shading.normals = auto).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "sf/scene/scene.h"

namespace sf::colour {

struct ShadingNormals {
  std::vector<glm::vec3> corner;      // 3 per triangle (mesh index order), unit
  std::vector<std::uint8_t> smooth;   // per component: 1 when it is shaded smooth
  std::vector<std::uint8_t> smoothTriangle;  // per triangle: 1 when its corners interpolate
};

// A component is smooth when its curved edges (two of its faces meeting at a dihedral angle
// above 1 degree and below creaseAngleDeg, the feature lines' crease angle) are longer in all
// than its creases (at or above it). A smooth corner's normal is the angle-weighted mean of the
// normals of the component's faces around its vertex (welded by position) that lie within the
// crease angle of its own face, so the normals split at creases: a cylinder's side is smooth and
// its rims stay sharp. Every other corner carries its face's normal (the first vertex's normal for
// a degenerate face, as the flat path does).
ShadingNormals shadingNormals(const scene::Scene& s, float creaseAngleDeg);

}  // namespace sf::colour
