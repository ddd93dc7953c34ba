// Cole et al. 2006, §3.3 (line paths) and DESIGN.md "The 3D pipeline" step 1: crease, boundary,
// border and authored edges of a welded mesh, chained into static paths, less the mesh's defects
// (mesh_defects.h); the smooth edges and face planes that the per-view silhouette test needs.
#include "sf/lines/feature_edges.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <map>
#include <span>
#include <string>

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include "mesh_defects.h"

namespace sf::lines {

namespace {

struct Welded {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> ofMesh;     // per mesh vertex
  std::vector<std::uint32_t> ofAuthored; // per authored-line point
  float diameter = 0.f;                  // of the mesh and the authored lines together
};

// Quantizes positions to cells of weldTolerance × diameter (21 bits per axis) and merges equal
// cells; the welded position is that of the lowest-numbered vertex of the cell.
Welded weldVertices(const scene::Scene& s, float weldTolerance) {
  const auto& mp = s.mesh.positions;
  const auto& lp = s.lines.points;
  const std::size_t n = mp.size() + lp.size();
  scene::Bounds b;
  for (const auto& p : mp) b.extend(p);
  for (const auto& p : lp) b.extend(p);
  const float diam = std::max(b.diameter(), 1e-20f);
  const float cell = std::max(weldTolerance * diam, diam / 2.0e6f);
  auto key = [&](const glm::vec3& p) {
    const glm::vec3 q = glm::floor((p - b.lo) / cell + 0.5f);
    auto c = [](float x) { return static_cast<std::uint64_t>(std::clamp(x, 0.f, 2097151.f)); };
    return c(q.x) | (c(q.y) << 21) | (c(q.z) << 42);
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i)
      keys[i] = {key(i < mp.size() ? mp[i] : lp[i - mp.size()]), static_cast<std::uint32_t>(i)};
  });
  tbb::parallel_sort(keys.begin(), keys.end());
  Welded w;
  w.diameter = b.diameter();
  std::vector<std::uint32_t> of(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0 || keys[i].first != keys[i - 1].first) {
      const std::uint32_t v = keys[i].second;
      w.positions.push_back(v < mp.size() ? mp[v] : lp[v - mp.size()]);
    }
    of[keys[i].second] = static_cast<std::uint32_t>(w.positions.size() - 1);
  }
  w.ofMesh.assign(of.begin(), of.begin() + static_cast<std::ptrdiff_t>(mp.size()));
  w.ofAuthored.assign(of.begin() + static_cast<std::ptrdiff_t>(mp.size()), of.end());
  return w;
}

using Face = detail::MeshFace;

// Per triangle: its component (from the component ranges, which are authoritative).
std::vector<std::uint32_t> componentOfTriangles(const scene::Scene& s) {
  std::vector<std::uint32_t> c(s.mesh.triangleCount(), 0);
  if (s.components.empty()) {
    if (s.mesh.componentOfVertex.size() == s.mesh.positions.size())
      for (std::size_t t = 0; t < c.size(); ++t) c[t] = s.mesh.componentOfVertex[s.mesh.indices[3 * t]];
    return c;
  }
  for (std::size_t ci = 0; ci < s.components.size(); ++ci) {
    const auto& comp = s.components[ci];
    for (std::uint32_t t = comp.firstIndex / 3; t < (comp.firstIndex + comp.indexCount) / 3 && t < c.size(); ++t)
      c[t] = static_cast<std::uint32_t>(ci);
  }
  return c;
}

}  // namespace

FeatureLines extractFeatureLines(const scene::Scene& s, const FeatureLineOptions& opt) {
  FeatureLines out;
  const Welded w = weldVertices(s, opt.weldTolerance);
  out.stats.weldedVertices = w.positions.size();

  // Material ids per component (by name; the colour is not identity).
  std::vector<std::uint32_t> materialOf(s.components.size(), 0);
  {
    std::map<std::string, std::uint32_t> ids;
    for (std::size_t i = 0; i < s.components.size(); ++i)
      materialOf[i] = ids.emplace(s.components[i].materialName, static_cast<std::uint32_t>(ids.size())).first->second;
  }
  auto material = [&](std::uint32_t comp) { return comp < materialOf.size() ? materialOf[comp] : 0u; };

  // Faces on welded vertices; degenerate ones dropped, repeated ones (same three welded
  // vertices in any order or winding) kept once.
  const std::vector<std::uint32_t> compOfTri = componentOfTriangles(s);
  const std::size_t nt = s.mesh.triangleCount();
  std::vector<Face> faces(nt);
  std::vector<std::uint8_t> keep(nt, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nt), [&](const auto& r) {
    for (std::size_t t = r.begin(); t < r.end(); ++t) {
      Face& f = faces[t];
      for (int k = 0; k < 3; ++k) f.v[k] = w.ofMesh[s.mesh.indices[3 * t + static_cast<std::size_t>(k)]];
      f.component = compOfTri[t];
      if (f.v[0] == f.v[1] || f.v[1] == f.v[2] || f.v[0] == f.v[2]) continue;
      const glm::vec3 n = glm::cross(w.positions[f.v[1]] - w.positions[f.v[0]], w.positions[f.v[2]] - w.positions[f.v[0]]);
      const float len = glm::length(n);
      if (!(len > 0.f) || !std::isfinite(len)) continue;
      f.normal = n / len;
      keep[t] = 1;
    }
  });
  {
    std::vector<std::pair<std::array<std::uint32_t, 3>, std::uint32_t>> sorted;
    sorted.reserve(nt);
    for (std::size_t t = 0; t < nt; ++t) {
      if (!keep[t]) {
        ++out.stats.degenerateFaces;
        continue;
      }
      std::array<std::uint32_t, 3> k{faces[t].v[0], faces[t].v[1], faces[t].v[2]};
      std::sort(k.begin(), k.end());
      sorted.push_back({k, static_cast<std::uint32_t>(t)});
    }
    tbb::parallel_sort(sorted.begin(), sorted.end());
    for (std::size_t i = 1; i < sorted.size(); ++i)
      if (sorted[i].first == sorted[i - 1].first) {
        keep[sorted[i].second] = 0;
        ++out.stats.duplicateFaces;
      }
  }
  // Compact the kept faces: their index is the silhouette mesh's face index.
  std::vector<std::uint32_t> kept;
  kept.reserve(nt);
  for (std::size_t t = 0; t < nt; ++t)
    if (keep[t]) kept.push_back(static_cast<std::uint32_t>(t));
  out.stats.faces = kept.size();
  out.silhouette.facePlanes.resize(kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const Face& f = faces[kept[i]];
    out.silhouette.facePlanes[i] = glm::vec4(f.normal, -glm::dot(f.normal, w.positions[f.v[0]]));
  }

  // Edge adjacency: (min, max) keys of every face side, sorted; `forward` records whether the
  // face walks the side from min to max (two consistently wound faces walk it both ways).
  struct Side {
    std::uint64_t key;
    std::uint32_t face;  // compacted index
    std::uint32_t forward;
    bool operator<(const Side& o) const { return key != o.key ? key < o.key : face < o.face; }
  };
  std::vector<Side> sides(3 * kept.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, kept.size()), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const Face& f = faces[kept[i]];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = f.v[k], b = f.v[(k + 1) % 3];
        sides[3 * i + static_cast<std::size_t>(k)] = {
            (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b), static_cast<std::uint32_t>(i), a < b ? 1u : 0u};
      }
    }
  });
  tbb::parallel_sort(sides.begin(), sides.end());

  const float cosCrease = std::cos(glm::radians(opt.creaseAngleDeg));
  std::vector<FeatureEdge> featureEdges;
  std::vector<std::uint32_t> silhouetteOfFeature;  // per feature edge: its silhouette-edge index or ~0
  auto faceOf = [&](std::uint32_t ci) -> const Face& { return faces[kept[ci]]; };
  const detail::MeshDefects defects(w.positions.size(), kept, faces, w.positions, cosCrease, w.diameter);
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i + 1;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    ++out.stats.edges;
    const auto v0 = static_cast<std::uint32_t>(sides[i].key >> 32);
    const auto v1 = static_cast<std::uint32_t>(sides[i].key & 0xffffffffu);
    const std::size_t n = j - i;
    std::uint8_t kind = 0;
    std::uint32_t comp = faceOf(sides[i].face).component;
    bool flipped = false;
    if (n == 1) {
      if (opt.boundaries) kind |= kBoundary;
    } else {
      for (std::size_t a = i; a < j; ++a) {
        const Face& fa = faceOf(sides[a].face);
        comp = std::min(comp, fa.component);
        for (std::size_t b = a + 1; b < j; ++b) {
          const Face& fb = faceOf(sides[b].face);
          if (opt.componentBorders && fa.component != fb.component) kind |= kComponentBorder;
          if (opt.materialBorders && material(fa.component) != material(fb.component)) kind |= kMaterialBorder;
        }
      }
      if (n == 2) {
        flipped = sides[i].forward == sides[i + 1].forward;
        const float c = glm::dot(faceOf(sides[i].face).normal, faceOf(sides[i + 1].face).normal);
        if ((flipped ? -c : c) < cosCrease) kind |= kCrease;
      } else {
        // Non-manifold: a line where the faces do not all lie in one (unoriented) plane.
        bool bent = false;
        for (std::size_t a = i; a < j && !bent; ++a)
          for (std::size_t b = a + 1; b < j && !bent; ++b)
            bent = std::abs(glm::dot(faceOf(sides[a].face).normal, faceOf(sides[b].face).normal)) < cosCrease;
        if (bent) kind |= kCrease | kNonManifold;
      }
    }
    if (opt.dropMeshDefects && (kind & (kCrease | kBoundary)) && !(kind & (kComponentBorder | kMaterialBorder))) {
      std::uint32_t own[4];
      const std::size_t nOwn = std::min<std::size_t>(n, std::size(own));
      for (std::size_t a = 0; a < nOwn; ++a) own[a] = sides[i + a].face;
      if ((kind & kCrease) && defects.isBumpEdge(v0, v1, {own, nOwn})) {
        kind &= static_cast<std::uint8_t>(~(kCrease | kNonManifold));
        ++out.stats.defectEdges;
      } else if ((kind & kBoundary) && defects.isCrack(v0, v1, sides[i].face)) {
        kind &= static_cast<std::uint8_t>(~kBoundary);
        ++out.stats.defectEdges;
      }
    }
    std::uint32_t silIndex = ~0u;
    if (n == 2) {
      silIndex = static_cast<std::uint32_t>(out.silhouette.edges.size());
      out.silhouette.edges.push_back({v0, v1, sides[i].face, sides[i + 1].face, kNoPath, comp,
                                      static_cast<std::uint8_t>(flipped ? 1 : 0)});
    }
    if (kind) {
      featureEdges.push_back({v0, v1, kind, comp});
      silhouetteOfFeature.push_back(silIndex);
    }
    i = j;
  }
  out.stats.featureEdges = featureEdges.size();

  if (opt.authoredLines) {
    const auto& L = s.lines;
    for (std::size_t k = 0; k + 1 < L.segments.size(); k += 2) {
      const std::uint32_t a = L.segments[k], b = L.segments[k + 1];
      if (a >= w.ofAuthored.size() || b >= w.ofAuthored.size()) continue;
      const std::uint32_t comp = k / 2 < L.componentOfSegment.size() ? L.componentOfSegment[k / 2] : kNoComponent;
      const std::uint32_t va = w.ofAuthored[a], vb = w.ofAuthored[b];
      featureEdges.push_back({va, vb, kAuthored, comp});
      // An authored line on a smooth mesh edge: that edge's silhouettes belong to this path.
      const std::uint64_t key = (std::uint64_t{std::min(va, vb)} << 32) | std::max(va, vb);
      const auto& se = out.silhouette.edges;  // in ascending key order
      auto it = std::lower_bound(se.begin(), se.end(), key, [](const SilhouetteEdge& e, std::uint64_t want) {
        return ((std::uint64_t{e.v0} << 32) | e.v1) < want;
      });
      const bool found = it != se.end() && ((std::uint64_t{it->v0} << 32) | it->v1) == key;
      silhouetteOfFeature.push_back(found ? static_cast<std::uint32_t>(it - se.begin()) : ~0u);
      ++out.stats.authoredSegments;
    }
  }

  std::vector<std::uint32_t> pathOfEdge;
  out.paths = chainEdges(featureEdges, w.positions, opt.chain, &pathOfEdge);
  for (std::size_t e = 0; e < featureEdges.size(); ++e)
    if (silhouetteOfFeature[e] != ~0u) out.silhouette.edges[silhouetteOfFeature[e]].staticPath = pathOfEdge[e];
  out.silhouette.vertices = w.positions;
  return out;
}

}  // namespace sf::lines
