// Cole et al. 2006, §3.3 (line paths) and DESIGN.md "The 3D pipeline" step 1: crease, boundary,
// border and authored edges of a welded mesh, chained into static paths; the smooth edges and
// face planes that the per-view silhouette test needs.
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

namespace sf::lines {

namespace {

struct Welded {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> ofMesh;     // per mesh vertex
  std::vector<std::uint32_t> ofAuthored; // per authored-line point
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

struct Face {
  std::uint32_t v[3];
  std::uint32_t component;
  glm::vec3 normal;
};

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

// Mesh defects that the edge tests would take for features (beyond the paper: scanned and
// reconstructed meshes — the Stanford scans' vrip output, photogrammetry — are full of them, and
// exported architecture has its seams). Both tests look at the faces around the edge's ends:
// - a *bump*: a crease (or non-manifold) edge at or around a vertex (on the vertex's link) that
//   is a bump or dent of its own —
//   without the vertex's faces the surface there would be smooth (every two faces beyond the
//   vertex's link within the crease angle) — and short (under kBumpMaxSize of the model's
//   diameter: a pyramid on a plaza keeps its lines). A real crease continues through the link, so
//   faces of both its sides lie beyond it; a corner's faces beyond lie in its planes.
// - a *crack*: a boundary edge with a face of the same component at its ends that continues its
//   face's surface across it (within the crease angle, on the far side and within the edge's
//   span): a T-junction or a seam of coplanar pieces, where the surface does not end.
class MeshDefects {
 public:
  MeshDefects(std::size_t vertexCount, const std::vector<std::uint32_t>& kept, const std::vector<Face>& faces,
              const std::vector<glm::vec3>& positions, float cosCrease, float diameter)
      : kept_(kept), faces_(faces), positions_(positions), cosCrease_(cosCrease),
        maxBumpEdge2_(kBumpMaxSize * kBumpMaxSize * diameter * diameter), start_(vertexCount + 1, 0),
        bump_(vertexCount, -1) {
    for (const std::uint32_t t : kept)
      for (const std::uint32_t v : faces[t].v) ++start_[v + 1];
    for (std::size_t v = 0; v < vertexCount; ++v) start_[v + 1] += start_[v];
    facesOf_.resize(start_.back());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < kept.size(); ++i)
      for (const std::uint32_t v : faces[kept[i]].v) facesOf_[fill[v]++] = static_cast<std::uint32_t>(i);
  }

  // A short edge in a bump's closed star: at the bump (v0 or v1 is it) or on its link (the
  // third corner of one of the edge's own faces is).
  bool isBumpEdge(std::uint32_t v0, std::uint32_t v1, std::span<const std::uint32_t> own) const {
    const glm::vec3 d = positions_[v1] - positions_[v0];
    if (!(glm::dot(d, d) < maxBumpEdge2_)) return false;
    if (isBump(v0) || isBump(v1)) return true;
    for (const std::uint32_t g : own)
      for (const std::uint32_t v : face(g).v)
        if (v != v0 && v != v1 && isBump(v)) return true;
    return false;
  }

  // A bump or dent of one vertex: without v's faces, the surface would be smooth there — every
  // two of the faces beyond its link (across the edges opposite v) within the crease angle.
  // Remembered per vertex (the edge loop that asks is sequential).
  bool isBump(std::uint32_t v) const {
    std::int8_t& known = bump_[v];
    if (known < 0) known = findBump(v) ? 1 : 0;
    return known == 1;
  }

  // A boundary edge of face `own` across which a face of its component at v0 or v1 continues
  // its surface.
  bool isCrack(std::uint32_t v0, std::uint32_t v1, std::uint32_t own) const {
    const glm::vec3 p0 = positions_[v0], p1 = positions_[v1];
    const float len = glm::length(p1 - p0);
    if (!(len > 0.f)) return false;
    const glm::vec3 t = (p1 - p0) / len;
    const Face& f = face(own);
    glm::vec3 d = glm::cross(f.normal, t);  // in the face's plane, across the edge
    if (glm::dot(centroid(f) - p0, d) < 0.f) d = -d;
    std::uint32_t ring[kMaxRing];
    const std::size_t n = around(v0, v1, {&own, 1}, ring);
    for (std::size_t k = 0; k < n; ++k) {
      const Face& g = face(ring[k]);
      if (g.component != f.component || std::abs(glm::dot(g.normal, f.normal)) < cosCrease_) continue;
      const glm::vec3 c = centroid(g) - p0;
      const float along = glm::dot(c, t);
      if (along > 0.f && along < len && glm::dot(c, d) < 0.f) return true;
    }
    return false;
  }

 private:
  static constexpr std::size_t kMaxRing = 64, kMaxStar = 32;
  static constexpr float kBumpMaxSize = 0.01f;

  bool findBump(std::uint32_t v) const {
    const std::uint32_t n = start_[v + 1] - start_[v];
    if (n < 3 || n > kMaxStar) return false;
    std::uint32_t beyond[kMaxStar];
    std::size_t nb = 0;
    for (std::uint32_t k = start_[v]; k < start_[v + 1]; ++k) {
      const Face& f = face(facesOf_[k]);
      const int c = f.v[0] == v ? 0 : f.v[1] == v ? 1 : 2;
      const std::uint32_t a = f.v[(c + 1) % 3], b = f.v[(c + 2) % 3];
      bool found = false;
      for (std::uint32_t m = start_[a]; m < start_[a + 1]; ++m) {
        const std::uint32_t g = facesOf_[m];
        const Face& fg = face(g);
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

  const Face& face(std::uint32_t compacted) const { return faces_[kept_[compacted]]; }
  glm::vec3 centroid(const Face& f) const {
    return (positions_[f.v[0]] + positions_[f.v[1]] + positions_[f.v[2]]) / 3.f;
  }
  // The faces at v0 or v1 other than `own`, each once; at most kMaxRing.
  std::size_t around(std::uint32_t v0, std::uint32_t v1, std::span<const std::uint32_t> own,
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

  const std::vector<std::uint32_t>& kept_;
  const std::vector<Face>& faces_;
  const std::vector<glm::vec3>& positions_;
  float cosCrease_, maxBumpEdge2_;
  std::vector<std::uint32_t> start_, facesOf_;  // per welded vertex, its faces (compacted indices)
  mutable std::vector<std::int8_t> bump_;       // per welded vertex: -1 not looked at yet
};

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
  scene::Bounds bounds;
  for (const glm::vec3& p : w.positions) bounds.extend(p);
  const MeshDefects defects(w.positions.size(), kept, faces, w.positions, cosCrease, bounds.diameter());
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
