// The in-memory scene: one merged, world-space triangle mesh, authored line primitives, and the
// components (node / mesh / material) that a segmentation focus addresses. Plain data: no GL.
#pragma once

#include <optional>
#include <string_view>

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace sf::scene {

struct Bounds {
  glm::vec3 lo{1e30f};
  glm::vec3 hi{-1e30f};

  bool empty() const { return lo.x > hi.x; }
  void extend(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  glm::vec3 centre() const { return 0.5f * (lo + hi); }
  glm::vec3 size() const { return hi - lo; }
  float diameter() const { return empty() ? 0.f : glm::length(hi - lo); }
};

// An RGBA8 image owned by the scene (a material's diffuse texture).
struct Texture {
  std::string name;  // file name as the model gives it
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width*height*4, top row first
};

// One addressable part of the model: an instance of a mesh under a node, with its material.
// Its triangles are indices [firstIndex, firstIndex + indexCount) of Mesh::indices.
struct Component {
  std::string name;          // node name (or mesh name when the node has none)
  std::string meshName;
  std::string materialName;
  glm::vec3 materialColour{0.8f};  // the file's diffuse colour
  bool hasMaterialColour = false;  // false when the file gives none (most OBJ / CAD exports)
  int textureIndex = -1;           // into Scene::textures, or -1
  std::uint32_t firstIndex = 0;
  std::uint32_t indexCount = 0;
};

// Merged triangles in world space (after the file's up axis and units are applied).
struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;      // smooth vertex normals (flat shading derives its own)
  std::vector<glm::vec2> uvs;          // empty when no component is textured
  std::vector<std::uint32_t> componentOfVertex;  // per vertex, index into Scene::components
  std::vector<std::uint32_t> indices;  // 3 per triangle

  std::size_t triangleCount() const { return indices.size() / 3; }
};

// Line primitives authored in the file (SketchUp COLLADA <lines>), world space.
struct AuthoredLines {
  std::vector<glm::vec3> points;
  std::vector<std::uint32_t> segments;           // 2 per segment, into points
  std::vector<std::uint32_t> componentOfSegment;  // per segment
  std::size_t segmentCount() const { return segments.size() / 2; }
};

// The file's up axis; the negative ones are models stored upside down (or lying the other way).
enum class UpAxis { Y, Z, X, NegY, NegZ, NegX };

// How the up axis was decided.
enum class UpSource : std::uint8_t {
  File,        // the file states it (COLLADA, glTF, IFC, FBX) or its exporter's convention is known
  Override,    // --up or the scene file's "up"
  Convention,  // the format carries none and the geometry did not say otherwise: the format's default
  Inferred,    // the format carries none and the geometry said otherwise (up_axis_inference.h)
};

// How the unit scale was decided.
enum class UnitsSource : std::uint8_t { File, Guessed, Unknown };

struct Scene {
  std::string sourcePath;
  Mesh mesh;
  AuthoredLines lines;
  std::vector<Component> components;
  std::vector<Texture> textures;
  Bounds bounds;

  UpAxis sourceUp = UpAxis::Y;  // what the file declared (or the scene file overrode)
  UpSource upSource = UpSource::File;
  std::string upReason;         // how sourceUp was decided, for `stylefocus info`
  float unitScale = 1.f;        // file units -> metres (as the file says, or a guess); never applied
  UnitsSource unitsSource = UnitsSource::File;
  std::string unitsReason;      // what the guess rests on (empty where the file says)
  // What the loader noticed and worked around (a missing material library), one line each
  // without a prefix, for the CLI's "stylefocus: warning: ..." lines. Not cached: loadModel
  // finds them again on every load.
  std::vector<std::string> warnings;

  float diameter() const { return bounds.diameter(); }
};

// "+Y", "-Z", ...
const char* upAxisName(UpAxis a);
// "x", "y" or "z" (any case, with an optional leading "+" or "-") -> the axis; nothing for
// anything else.
std::optional<UpAxis> parseUpAxis(std::string_view text);

}  // namespace sf::scene
