// Line paths: the polylines that every later pass (item buffer, priority buffer, strips, SVG)
// walks. Stored as flat arrays so a GL pass can upload them as they are: one point array and a
// per-path index range into it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace sf::lines {

// Why a path (or edge) is a feature line. A bit mask: an authored edge lying on a crease carries
// both bits once its duplicates have collapsed.
enum EdgeKind : std::uint8_t {
  kCrease = 1u << 0,          // dihedral angle above FeatureLineOptions::creaseAngleDeg
  kBoundary = 1u << 1,        // one adjacent face
  kComponentBorder = 1u << 2, // faces of different components meet here
  kMaterialBorder = 1u << 3,  // faces of different materials meet here
  kAuthored = 1u << 4,        // a line primitive of the file (SketchUp COLLADA <lines>)
  kSilhouette = 1u << 5,      // front/back face boundary for the current eye (per view)
  kNonManifold = 1u << 6,     // three or more faces share the edge (also marked kCrease)
};

struct LinePaths {
  std::vector<glm::vec3> points;            // world space
  std::vector<std::uint32_t> pointStart{0}; // pathCount()+1 offsets into points
  std::vector<std::uint8_t> kinds;          // EdgeKind mask (OR over the path's edges)
  std::vector<std::uint32_t> component;     // index into Scene::components (~0u: none)
  std::vector<float> length3d;              // world-space length
  std::vector<std::uint8_t> closed;         // 1: a loop; its last point repeats its first

  std::size_t pathCount() const { return kinds.size(); }
  std::size_t pointCount(std::size_t path) const {
    return pointStart[path + 1] - pointStart[path];
  }
  std::span<const glm::vec3> pathPoints(std::size_t path) const {
    return {points.data() + pointStart[path], pointCount(path)};
  }

  // Appends one path; computes its length. Needs at least two points.
  void addPath(std::span<const glm::vec3> pts, std::uint8_t kind, std::uint32_t comp,
               bool isClosed);
};

inline constexpr std::uint32_t kNoComponent = ~0u;

// dst followed by src (path i of src becomes dst.pathCount() + i).
void appendPaths(LinePaths& dst, const LinePaths& src);

// Number of paths with any of the bits of `mask`.
std::size_t countPaths(const LinePaths& paths, std::uint8_t mask);

}  // namespace sf::lines
