// Cole et al. 2006 has none of this (beyond the paper): mesh defects that the feature-edge
// tests would take for features — see mesh_defects.h and docs/lines.md, "Feature edges".
#include "mesh_defects.h"

#include <algorithm>
#include <cmath>

namespace sf::lines::detail {

MeshDefects::MeshDefects(std::size_t vertexCount, const std::vector<std::uint32_t>& kept,
                         const std::vector<MeshFace>& faces,
                         const std::vector<glm::vec3>& positions, float cosCrease, float diameter)
    : kept_(kept),
      faces_(faces),
      positions_(positions),
      cosCrease_(cosCrease),
      maxBumpEdge2_(kBumpMaxSize * kBumpMaxSize * diameter * diameter),
      start_(vertexCount + 1, 0),
      bump_(vertexCount, -1) {
  for (const std::uint32_t t : kept)
    for (const std::uint32_t v : faces[t].v) ++start_[v + 1];
  for (std::size_t v = 0; v < vertexCount; ++v) start_[v + 1] += start_[v];
  facesOf_.resize(start_.back());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < kept.size(); ++i)
    for (const std::uint32_t v : faces[kept[i]].v)
      facesOf_[fill[v]++] = static_cast<std::uint32_t>(i);
}

bool MeshDefects::isBumpEdge(std::uint32_t v0, std::uint32_t v1,
                             std::span<const std::uint32_t> own) const {
  const glm::vec3 d = positions_[v1] - positions_[v0];
  if (!(glm::dot(d, d) < maxBumpEdge2_)) return false;
  if (isBump(v0) || isBump(v1)) return true;
  for (const std::uint32_t g : own)
    for (const std::uint32_t v : face(g).v)
      if (v != v0 && v != v1 && isBump(v)) return true;
  return false;
}

bool MeshDefects::isBump(std::uint32_t v) const {
  std::int8_t& known = bump_[v];
  if (known < 0) known = findBump(v) ? 1 : 0;
  return known == 1;
}

bool MeshDefects::isCrack(std::uint32_t v0, std::uint32_t v1, std::uint32_t own) const {
  const glm::vec3 p0 = positions_[v0], p1 = positions_[v1];
  const float len = glm::length(p1 - p0);
  if (!(len > 0.f)) return false;
  const glm::vec3 t = (p1 - p0) / len;
  const MeshFace& f = face(own);
  glm::vec3 d = glm::cross(f.normal, t);  // in the face's plane, across the edge
  if (glm::dot(centroid(f) - p0, d) < 0.f) d = -d;
  std::uint32_t ring[kMaxRing];
  const std::size_t n = around(v0, v1, {&own, 1}, ring);
  for (std::size_t k = 0; k < n; ++k) {
    const MeshFace& g = face(ring[k]);
    if (g.component != f.component || std::abs(glm::dot(g.normal, f.normal)) < cosCrease_) continue;
    const glm::vec3 c = centroid(g) - p0;
    const float along = glm::dot(c, t);
    if (along > 0.f && along < len && glm::dot(c, d) < 0.f) return true;
  }
  return false;
}

// Without v's faces, the surface would be smooth there: every two of the faces beyond its link
// (across the edges opposite v) within the crease angle.
bool MeshDefects::findBump(std::uint32_t v) const {
  const std::uint32_t n = start_[v + 1] - start_[v];
  if (n < 3 || n > kMaxStar) return false;
  std::uint32_t beyond[kMaxStar];
  std::size_t nb = 0;
  for (std::uint32_t k = start_[v]; k < start_[v + 1]; ++k) {
    const MeshFace& f = face(facesOf_[k]);
    const int c = f.v[0] == v ? 0 : f.v[1] == v ? 1 : 2;
    const std::uint32_t a = f.v[(c + 1) % 3], b = f.v[(c + 2) % 3];
    bool found = false;
    for (std::uint32_t m = start_[a]; m < start_[a + 1]; ++m) {
      const std::uint32_t g = facesOf_[m];
      const MeshFace& fg = face(g);
      if (g == facesOf_[k] || fg.v[0] == v || fg.v[1] == v || fg.v[2] == v) continue;
      if (fg.v[0] != b && fg.v[1] != b && fg.v[2] != b) continue;
      found = true;
      if (std::find(beyond, beyond + nb, g) != beyond + nb) continue;
      if (nb == kMaxStar) return false;  // a non-manifold tangle: not a bump of the surface
      beyond[nb++] = g;
    }
    if (!found) return false;  // v's star reaches a boundary: nothing to tell the surface by
  }
  for (std::size_t i = 0; i < nb; ++i)
    for (std::size_t j = i + 1; j < nb; ++j)
      if (glm::dot(face(beyond[i]).normal, face(beyond[j]).normal) < cosCrease_) return false;
  return true;
}

glm::vec3 MeshDefects::centroid(const MeshFace& f) const {
  return (positions_[f.v[0]] + positions_[f.v[1]] + positions_[f.v[2]]) / 3.f;
}

std::size_t MeshDefects::around(std::uint32_t v0, std::uint32_t v1,
                                std::span<const std::uint32_t> own,
                                std::uint32_t (&ring)[kMaxRing]) const {
  std::size_t n = 0;
  for (const std::uint32_t v : {v0, v1})
    for (std::uint32_t k = start_[v]; k < start_[v + 1] && n < kMaxRing; ++k) {
      const std::uint32_t g = facesOf_[k];
      if (std::find(own.begin(), own.end(), g) != own.end()) continue;
      if (std::find(ring, ring + n, g) != ring + n) continue;
      ring[n++] = g;
    }
  return n;
}

}  // namespace sf::lines::detail
