// A pinhole camera and the automatic 3/4 framing used when a scene gives none.
#pragma once

#include <glm/glm.hpp>

#include "sf/scene/scene.h"

namespace sf::scene {

struct Camera {
  glm::vec3 eye{0.f, 0.f, 5.f};
  glm::vec3 target{0.f};
  glm::vec3 up{0.f, 1.f, 0.f};
  float fovYDeg = 40.f;
  float nearPlane = 0.01f;  // 0 = choose from the scene bounds
  float farPlane = 100.f;

  glm::vec3 viewDir() const { return glm::normalize(target - eye); }
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
};

struct FramingOptions {
  float azimuthDeg = 35.f;    // around the up axis, from the +Z (front) side towards +X
  float elevationDeg = 28.f;  // above the horizon: a 3/4 view from above
  float fovYDeg = 35.f;
  float margin = 0.06f;       // fraction of the frame left free at the tightest edge
};

// Places the camera so that every corner of the bounds fits the frame at this aspect ratio.
Camera frameBounds(const Bounds& b, float aspect, const FramingOptions& opt = {});
// The same, fitting the model's own vertices (the automatic camera of `render`): tight for
// irregular models whose bounding-box corners lie far outside them.
Camera frameScene(const Scene& s, float aspect, const FramingOptions& opt = {});

// Sets near/far from the bounds so depth precision is spent on the model.
void fitClipPlanes(Camera& cam, const Bounds& b);

// World point -> pixel (x right, y down, origin top-left); z = view depth (positive in front).
glm::vec3 projectToPixel(const Camera& cam, int width, int height, const glm::vec3& p);

}  // namespace sf::scene
