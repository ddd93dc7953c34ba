// A material's diffuse texture as the GL colour pass samples it (gl/GpuScene: GL_SRGB8_ALPHA8,
// glGenerateTextureMipmap, GL_LINEAR_MIPMAP_LINEAR, GL_REPEAT): levels stored as sRGB 8-bit, each
// made from the one above in linear light; texels decoded to linear before filtering; trilinear
// between the two levels around the level of detail. The CPU shading's twin of texture().
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "sf/scene/scene.h"

namespace sf::colour {

class TexturePyramid {
 public:
  explicit TexturePyramid(const scene::Texture& t);

  int width() const { return levels_.empty() ? 0 : levels_[0].w; }
  int height() const { return levels_.empty() ? 0 : levels_[0].h; }
  int levelCount() const { return static_cast<int>(levels_.size()); }
  // Linear RGB at uv (GL's convention: v = 0 is the first stored row), repeat wrap; lod =
  // log2(level-0 texels per pixel), clamped to the pyramid (<= 0: level 0, bilinear).
  glm::vec3 sample(glm::vec2 uv, float lod) const;

 private:
  struct Level {
    int w = 0, h = 0;
    std::vector<std::uint8_t> rgba;  // sRGB-encoded colour, linear alpha, first row first
  };
  glm::vec3 bilinear(const Level& L, glm::vec2 uv) const;
  std::vector<Level> levels_;
};

}  // namespace sf::colour
