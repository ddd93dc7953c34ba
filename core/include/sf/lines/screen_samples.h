// Walking line paths at a fixed screen spacing (Cole et al. 2006, §3.3: "we step along each line
// at a small, fixed screen space interval"). The samples are flat arrays: positions for the item
// and priority tests, arc lengths for texture coordinates, world points for the focus model.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "sf/lines/line_paths.h"
#include "sf/scene/camera.h"

namespace sf::lines {

enum SampleFlag : std::uint8_t {
  kSampleBreakBefore = 1u << 0,  // not joined to the previous sample (clipped gap or a new path)
  kSampleCorner = 1u << 1,       // lies on a vertex of the path
};

struct SampleOptions {
  float spacingPx = 2.f;  // distance between samples along the projected path
  float marginPx = 8.f;   // paths are clipped to the viewport grown by this much
};

struct ScreenSamples {
  std::vector<glm::vec2> pixel;        // x right, y down, origin at the top-left image corner
  std::vector<float> depth;            // view depth (projectToPixel's z)
  std::vector<glm::vec3> world;        // world position (for 3D focus models)
  std::vector<float> arcPx;            // screen arc length from the path's start
  // The point's own coordinate on its path: the index of the path's vertex before it plus the
  // fraction of the way to the next (in world space). The same point has the same value in any
  // view, so frames sampled from other views are matched on it (sf/lines/path_matching.h).
  std::vector<double> along;
  std::vector<std::uint32_t> pathId;   // firstPathId + path index: the id the ID buffers carry
  std::vector<std::uint8_t> flags;     // SampleFlag
  std::uint32_t firstPathId = 1;       // 0 is reserved for polygons
  std::vector<std::uint32_t> pathSampleStart{0};  // per path, pathCount()+1 offsets

  std::size_t size() const { return pixel.size(); }
  std::size_t pathCount() const { return pathSampleStart.size() - 1; }
  // Sample range [begin, end) of a path, by its id.
  std::uint32_t begin(std::uint32_t id) const { return pathSampleStart[id - firstPathId]; }
  std::uint32_t end(std::uint32_t id) const { return pathSampleStart[id - firstPathId + 1]; }
};

// Every path, clipped to the near plane and the viewport (+ margin); samples where its screen
// arc length crosses a multiple of spacingPx, at its vertices and where it enters and leaves the
// view. Path i gets id firstPathId + i.
ScreenSamples sampleScreenPaths(const LinePaths& paths, const scene::Camera& cam, int width,
                                int height, const SampleOptions& opt = {},
                                std::uint32_t firstPathId = 1);

// Appends src after dst; src's ids must follow dst's (src.firstPathId == dst.firstPathId +
// dst.pathCount()), as for the silhouette paths after the static ones.
void appendSamples(ScreenSamples& dst, const ScreenSamples& src);

}  // namespace sf::lines
