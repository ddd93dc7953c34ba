// Per-view silhouette edges (Cole et al. 2006, §3.3 line paths; DESIGN.md step 1): an edge whose
// two faces face opposite ways with respect to the eye. Runs every frame on the flat arrays that
// extractFeatureLines() precomputed.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "sf/lines/feature_edges.h"

namespace sf::lines {

struct SilhouetteLines {
  // Silhouettes on smooth surfaces (edges that are no static feature line), chained into paths,
  // all marked kSilhouette. Their ids in a frame follow the static paths'.
  LinePaths paths;
  // Per static path: kSilhouette when one of its edges is a silhouette from this eye, else 0 —
  // the `frameKinds` of computePriority(). Sized FeatureLines::paths.pathCount().
  std::vector<std::uint8_t> staticOnSilhouette;
};

struct SilhouetteOptions {
  ChainOptions chain{75.f, true};  // silhouettes of tessellated curves zig-zag more than creases
};

SilhouetteLines findSilhouettes(const FeatureLines& lines, const glm::vec3& eye,
                                const SilhouetteOptions& opt = {});

}  // namespace sf::lines
