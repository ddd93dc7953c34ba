// Cole et al. 2006, §3.3 (line paths, per view): silhouette edges — the two faces of the edge
// face opposite ways with respect to the eye. One facing bit per face, then one pass over the
// precomputed smooth edges; both passes are flat loops split across cores.
#include "sf/lines/silhouettes.h"

#include <atomic>

#include <tbb/parallel_for.h>

namespace sf::lines {

SilhouetteLines findSilhouettes(const FeatureLines& lines, const glm::vec3& eye,
                                const SilhouetteOptions& opt) {
  const SilhouetteMesh& m = lines.silhouette;
  SilhouetteLines out;
  out.staticOnSilhouette.assign(lines.paths.pathCount(), 0);

  std::vector<std::uint8_t> facing(m.facePlanes.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, facing.size(), 4096), [&](const auto& r) {
    for (std::size_t f = r.begin(); f < r.end(); ++f) {
      const glm::vec4& p = m.facePlanes[f];
      facing[f] = p.x * eye.x + p.y * eye.y + p.z * eye.z + p.w > 0.f ? 1 : 0;
    }
  });

  // Per chunk of edges, the silhouette edges it found (kept in edge order for determinism).
  const std::size_t grain = 16384;
  const std::size_t chunks = (m.edges.size() + grain - 1) / grain;
  std::vector<std::vector<FeatureEdge>> found(chunks);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    const std::size_t lo = c * grain, hi = std::min(m.edges.size(), lo + grain);
    for (std::size_t i = lo; i < hi; ++i) {
      const SilhouetteEdge& e = m.edges[i];
      if ((facing[e.f0] ^ facing[e.f1] ^ e.flipped) == 0) continue;
      if (e.staticPath != kNoPath) {
        std::atomic_ref<std::uint8_t>(out.staticOnSilhouette[e.staticPath]).store(kSilhouette, std::memory_order_relaxed);
        continue;
      }
      found[c].push_back({e.v0, e.v1, kSilhouette, e.component});
    }
  });
  std::vector<FeatureEdge> edges;
  for (auto& f : found) edges.insert(edges.end(), f.begin(), f.end());
  out.paths = chainEdges(edges, m.vertices, opt.chain);
  return out;
}

}  // namespace sf::lines
