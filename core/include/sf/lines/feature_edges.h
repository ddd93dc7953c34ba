// Feature lines of a model (Cole et al. 2006, §3.3; DESIGN.md "The 3D pipeline" step 1): crease
// edges, boundary edges, component and material borders and authored lines, found once per
// model on a welded copy of the mesh and chained into paths; plus what the per-view silhouette
// search needs, precomputed.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "sf/lines/chain_paths.h"
#include "sf/lines/line_paths.h"
#include "sf/scene/scene.h"

namespace sf::lines {

struct FeatureLineOptions {
  float creaseAngleDeg = 35.f;     // dihedral angle (between face normals) above which an edge is a crease
  float weldTolerance = 1e-6f;     // vertices closer than this × scene diameter are welded
  bool boundaries = true;
  bool componentBorders = true;
  bool materialBorders = true;
  bool authoredLines = true;
  // Mesh defects are not drawn (beyond the paper; scanned meshes, exported architecture): a
  // short crease around a vertex that is a bump or dent of its own, and a boundary edge across
  // which a face of its component continues the surface (a crack, a seam). Borders are always
  // kept. The style's lines.mesh_defects turns this off.
  bool dropMeshDefects = true;
  ChainOptions chain;              // for the static paths

  bool operator==(const FeatureLineOptions&) const = default;
};

// The smooth-surface edges that may become silhouettes, with everything the per-frame test reads:
// a flat array walked once per frame.
struct SilhouetteEdge {
  std::uint32_t v0 = 0, v1 = 0;  // welded vertices
  std::uint32_t f0 = 0, f1 = 0;  // the two faces (into SilhouetteMesh::facePlanes)
  // Static path this edge already belongs to (a crease or border that is also a silhouette in a
  // view marks that path kSilhouette for the frame instead of duplicating it), or kNoPath.
  std::uint32_t staticPath = ~0u;
  std::uint32_t component = kNoComponent;
  std::uint8_t flipped = 0;      // the faces are wound inconsistently: one facing test is negated
};
inline constexpr std::uint32_t kNoPath = ~0u;

struct SilhouetteMesh {
  std::vector<glm::vec3> vertices;     // welded positions
  std::vector<glm::vec4> facePlanes;   // unit normal n and w = -dot(n, p): facing iff dot(n, eye) + w > 0
  std::vector<SilhouetteEdge> edges;   // edges with exactly two (non-duplicate) faces
};

struct FeatureLineStats {
  std::size_t weldedVertices = 0, faces = 0, degenerateFaces = 0, duplicateFaces = 0;
  std::size_t edges = 0, featureEdges = 0, authoredSegments = 0;
  std::size_t defectEdges = 0;  // creases and boundaries taken for mesh defects (dropMeshDefects)
};

struct FeatureLines {
  LinePaths paths;            // static paths (path id in ID buffers = index + 1)
  SilhouetteMesh silhouette;  // for findSilhouettes()
  FeatureLineStats stats;
};

// Once per model. Faces are welded by position (seams split by normals or uvs do not make false
// boundaries); a face repeated on the same three welded vertices (duplicate geometry, or a
// double-sided sheet) counts once.
FeatureLines extractFeatureLines(const scene::Scene& scene, const FeatureLineOptions& opt = {});

}  // namespace sf::lines
