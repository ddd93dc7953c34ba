// The colour pass's readable lighting (Cole et al. 2006, §3.2: the model's colours): a key light
// placed relative to the view plus an ambient term softened by a sky factor; two-sided, as CAD
// exports flip faces freely. The CPU twin of gl/shaders/lighting.glsl (the GL pass takes its
// uniforms from lightingFor, so the light is defined once).
#pragma once

#include <cmath>

#include <glm/glm.hpp>

#include "sf/scene/camera.h"
#include "sf/style/style.h"

namespace sf::colour {

struct Lighting {
  glm::vec3 eye{0.f};
  glm::vec3 towardsLight{0.f, 1.f, 0.f};  // unit, world space
  float ambient = 0.45f;
  float key = 0.6f;
  int quantize = 0;  // tone levels, 0 = off
};

// The style's light azimuth and elevation are relative to the camera (0, 0: from the eye).
Lighting lightingFor(const style::Style& st, const scene::Camera& cam);

// n: unit normal, p: a point of the surface (world space).
inline float lightOf(const Lighting& L, glm::vec3 n, const glm::vec3& p) {
  if (glm::dot(n, L.eye - p) < 0.f) n = -n;
  const float diffuse = std::max(glm::dot(n, L.towardsLight), 0.f);
  const float sky = 0.5f + 0.5f * n.y;
  float light = L.ambient * (0.75f + 0.25f * sky) + L.key * diffuse;
  if (L.quantize > 0) light = (std::floor(light * static_cast<float>(L.quantize)) + 0.5f) / static_cast<float>(L.quantize);
  return light;
}

}  // namespace sf::colour
