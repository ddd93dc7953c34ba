// Mesh defects that the feature-edge tests would take for features (beyond the paper; see
// docs/lines.md, "Feature edges"): scanned and reconstructed meshes — the Stanford scans' vrip
// output, photogrammetry — are full of them, and exported architecture has its seams. Both tests
// look at the faces around an edge's ends:
// - a *bump*: a crease (or non-manifold) edge at or around a vertex (on the vertex's link) that
//   is a bump or dent of its own — without the vertex's faces the surface there would be smooth
//   (every two faces beyond the vertex's link within the crease angle) — and short (under 1 % of
//   the model's diameter: a pyramid on a plaza keeps its lines). A real crease continues through
//   the link, so faces of both its sides lie beyond it; a corner's faces beyond lie in its planes.
// - a *crack*: a boundary edge with a face of the same component at its ends that continues its
//   face's surface across it (within the crease angle, on the far side and within the edge's
//   span): a T-junction or a seam of coplanar pieces, where the surface does not end.
// Internal to core/src (extractFeatureLines, feature_edges.cpp).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace sf::lines::detail {

// A face on welded vertices, as extractFeatureLines keeps it.
struct MeshFace {
  std::uint32_t v[3];
  std::uint32_t component;
  glm::vec3 normal;  // unit
};

class MeshDefects {
 public:
  // faces[kept[i]] is compacted face i; positions are the welded vertices.
  MeshDefects(std::size_t vertexCount, const std::vector<std::uint32_t>& kept,
              const std::vector<MeshFace>& faces, const std::vector<glm::vec3>& positions,
              float cosCrease, float diameter);

  // A short edge in a bump's closed star: at the bump (v0 or v1 is it) or on its link (the third
  // corner of one of the edge's own faces, compacted indices, is).
  bool isBumpEdge(std::uint32_t v0, std::uint32_t v1, std::span<const std::uint32_t> own) const;
  // A bump or dent of one vertex. Remembered per vertex: not for concurrent callers.
  bool isBump(std::uint32_t v) const;
  // A boundary edge of compacted face `own` across which a face of its component at v0 or v1
  // continues its surface.
  bool isCrack(std::uint32_t v0, std::uint32_t v1, std::uint32_t own) const;

 private:
  static constexpr std::size_t kMaxRing = 64, kMaxStar = 32;
  static constexpr float kBumpMaxSize = 0.01f;  // of the diameter

  bool findBump(std::uint32_t v) const;
  const MeshFace& face(std::uint32_t compacted) const { return faces_[kept_[compacted]]; }
  glm::vec3 centroid(const MeshFace& f) const;
  // The faces at v0 or v1 other than `own`, each once; at most kMaxRing.
  std::size_t around(std::uint32_t v0, std::uint32_t v1, std::span<const std::uint32_t> own,
                     std::uint32_t (&ring)[kMaxRing]) const;

  const std::vector<std::uint32_t>& kept_;
  const std::vector<MeshFace>& faces_;
  const std::vector<glm::vec3>& positions_;
  float cosCrease_, maxBumpEdge2_;
  std::vector<std::uint32_t> start_, facesOf_;  // per welded vertex, its faces (compacted indices)
  mutable std::vector<std::int8_t> bump_;       // per welded vertex: -1 not looked at yet
};

}  // namespace sf::lines::detail
