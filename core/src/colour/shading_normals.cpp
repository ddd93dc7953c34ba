// Shading normals per component: smooth where the surface is curved, flat where it is planar,
// split at creases (beyond the paper; see sf/colour/shading_normals.h).
#include "sf/colour/shading_normals.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

namespace sf::colour {

ShadingNormals shadingNormals(const scene::Scene& s, float creaseAngleDeg) {
  const scene::Mesh& m = s.mesh;
  const std::size_t nt = m.triangleCount(), nv = m.positions.size(), nc = s.components.size();
  ShadingNormals out;
  out.corner.resize(3 * nt);
  out.smooth.assign(nc, 0);
  out.smoothTriangle.assign(nt, 0);
  // Face normals (zero for a degenerate face) and the component of each face (its provoking
  // vertex's, as the shading reads it).
  std::vector<glm::vec3> face(nt);
  std::vector<std::uint32_t> comp(nt);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nt, 16384), [&](const auto& r) {
    for (std::size_t t = r.begin(); t < r.end(); ++t) {
      const glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]], c = m.positions[m.indices[3 * t + 2]];
      const glm::vec3 n = glm::cross(b - a, c - a);
      const float len = glm::length(n);
      face[t] = len > 0.f && std::isfinite(len) ? n / len : glm::vec3(0.f);
      comp[t] = m.componentOfVertex.size() == nv ? m.componentOfVertex[m.indices[3 * t + 2]] : 0u;
    }
  });
  auto flatCorners = [&](std::size_t t) {
    for (std::size_t k = 0; k < 3; ++k) out.corner[3 * t + k] = face[t] != glm::vec3(0.f) ? face[t] : m.normals[m.indices[3 * t]];
  };

  // Vertices welded by exact position (split normals or uvs leave copies at one point).
  std::vector<std::uint32_t> order(nv), weld(nv);
  std::iota(order.begin(), order.end(), 0u);
  auto less = [&](std::uint32_t i, std::uint32_t j) {
    const glm::vec3 &p = m.positions[i], &q = m.positions[j];
    return p.x != q.x ? p.x < q.x : p.y != q.y ? p.y < q.y : p.z != q.z ? p.z < q.z : i < j;
  };
  tbb::parallel_sort(order.begin(), order.end(), less);
  std::uint32_t welded = 0;
  for (std::size_t i = 0; i < nv; ++i) {
    if (i > 0 && m.positions[order[i]] != m.positions[order[i - 1]]) ++welded;
    weld[order[i]] = welded;
  }
  const std::size_t nw = nv ? welded + 1 : 0;

  // Edges: (welded min, max) per face side, sorted; `forward` tells the winding (two consistently
  // wound faces walk their shared side in opposite directions).
  struct Side {
    std::uint64_t key;
    std::uint32_t face;
    std::uint32_t forward;
    bool operator<(const Side& o) const { return key != o.key ? key < o.key : face < o.face; }
  };
  std::vector<Side> sides(3 * nt);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nt, 16384), [&](const auto& r) {
    for (std::size_t t = r.begin(); t < r.end(); ++t)
      for (std::size_t k = 0; k < 3; ++k) {
        const std::uint32_t a = weld[m.indices[3 * t + k]], b = weld[m.indices[3 * t + (k + 1) % 3]];
        sides[3 * t + k] = {(std::uint64_t{std::min(a, b)} << 32) | std::max(a, b), static_cast<std::uint32_t>(t), a < b ? 1u : 0u};
      }
  });
  tbb::parallel_sort(sides.begin(), sides.end());
  const float cosCrease = std::cos(glm::radians(creaseAngleDeg)), cosPlanar = std::cos(glm::radians(1.f));
  std::vector<double> curved(nc, 0.0), crease(nc, 0.0);
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i + 1;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    const std::uint32_t f0 = sides[i].face, f1 = sides[i + 1 < j ? i + 1 : i].face;
    if (j - i == 2 && comp[f0] == comp[f1] && comp[f0] < nc && face[f0] != glm::vec3(0.f) && face[f1] != glm::vec3(0.f)) {
      float c = glm::dot(face[f0], face[f1]);
      if (sides[i].forward == sides[i + 1].forward) c = -c;  // one of the two is wound the other way
      const std::uint32_t t = f0;
      std::uint32_t va = 0, vb = 0;  // the side's mesh vertices, for its length
      for (std::size_t k = 0; k < 3; ++k) {
        const std::uint32_t a = m.indices[3 * t + k], b = m.indices[3 * t + (k + 1) % 3];
        if (((std::uint64_t{std::min(weld[a], weld[b])} << 32) | std::max(weld[a], weld[b])) == sides[i].key) va = a, vb = b;
      }
      const double len = glm::length(m.positions[va] - m.positions[vb]);
      if (c < cosCrease) crease[comp[f0]] += len;
      else if (c < cosPlanar) curved[comp[f0]] += len;
    }
    i = j;
  }
  for (std::size_t ci = 0; ci < nc; ++ci) out.smooth[ci] = curved[ci] > crease[ci] ? 1 : 0;

  // The corners around each welded vertex (CSR).
  std::vector<std::uint32_t> start(nw + 1, 0), corners(3 * nt);
  for (std::size_t q = 0; q < 3 * nt; ++q) ++start[weld[m.indices[q]] + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t q = 0; q < 3 * nt; ++q) corners[fill[weld[m.indices[q]]]++] = static_cast<std::uint32_t>(q);
  }
  auto cornerAngle = [&](std::uint32_t q) {
    const std::size_t t = q / 3, k = q % 3;
    const glm::vec3 p = m.positions[m.indices[3 * t + k]];
    const glm::vec3 u = m.positions[m.indices[3 * t + (k + 1) % 3]] - p, v = m.positions[m.indices[3 * t + (k + 2) % 3]] - p;
    const float lu = glm::length(u), lv = glm::length(v);
    return lu > 0.f && lv > 0.f ? std::acos(std::clamp(glm::dot(u, v) / (lu * lv), -1.f, 1.f)) : 0.f;
  };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nt, 4096), [&](const auto& r) {
    for (std::size_t t = r.begin(); t < r.end(); ++t) {
      if (comp[t] >= nc || !out.smooth[comp[t]] || face[t] == glm::vec3(0.f)) {
        flatCorners(t);
        continue;
      }
      out.smoothTriangle[t] = 1;
      for (std::size_t k = 0; k < 3; ++k) {
        const std::uint32_t w = weld[m.indices[3 * t + k]];
        glm::vec3 sum(0.f);
        for (std::uint32_t e = start[w]; e < start[w + 1]; ++e) {
          const std::uint32_t q = corners[e], t2 = q / 3;
          if (comp[t2] != comp[t] || glm::dot(face[t2], face[t]) < cosCrease) continue;
          sum += cornerAngle(q) * face[t2];
        }
        const float len = glm::length(sum);
        out.corner[3 * t + k] = len > 0.f ? sum / len : face[t];
      }
    }
  });
  return out;
}

}  // namespace sf::colour
