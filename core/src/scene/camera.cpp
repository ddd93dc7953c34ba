#include "sf/scene/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace sf::scene {

glm::mat4 Camera::view() const { return glm::lookAt(eye, target, up); }

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(glm::radians(fovYDeg), aspect, nearPlane, farPlane);
}

Camera frameBounds(const Bounds& b, float aspect, const FramingOptions& opt) {
  Camera cam;
  cam.fovYDeg = opt.fovYDeg;
  cam.up = glm::vec3(0.f, 1.f, 0.f);
  if (b.empty()) return cam;
  const float az = glm::radians(opt.azimuthDeg), el = glm::radians(opt.elevationDeg);
  // Direction from the target towards the eye.
  glm::vec3 back(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
  glm::vec3 f = -back;
  glm::vec3 r = glm::normalize(glm::cross(f, cam.up));
  glm::vec3 u = glm::cross(r, f);
  const float tanV = std::tan(glm::radians(opt.fovYDeg) * 0.5f) * (1.f - opt.margin);
  const float tanH = tanV * aspect;
  // Fit in two steps: first centre the projected extent, then find the distance at which every
  // corner lies inside both half-angles: d >= c.f + |c.r|/tanH and d >= c.f + |c.u|/tanV.
  glm::vec3 centre = b.centre();
  for (int iter = 0; iter < 2; ++iter) {
    float d = 0.f;
    for (int i = 0; i < 8; ++i) {
      glm::vec3 corner((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
      glm::vec3 c = corner - centre;
      d = std::max(d, glm::dot(c, -f) + std::abs(glm::dot(c, r)) / tanH);
      d = std::max(d, glm::dot(c, -f) + std::abs(glm::dot(c, u)) / tanV);
    }
    cam.target = centre;
    cam.eye = centre + back * d;
    // Re-centre: shift so the projected extents are symmetric.
    float xmin = 1e9f, xmax = -1e9f, ymin = 1e9f, ymax = -1e9f;
    for (int i = 0; i < 8; ++i) {
      glm::vec3 corner((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
      glm::vec3 v = corner - cam.eye;
      float z = glm::dot(v, f);
      if (z <= 1e-6f) continue;
      xmin = std::min(xmin, glm::dot(v, r) / z);
      xmax = std::max(xmax, glm::dot(v, r) / z);
      ymin = std::min(ymin, glm::dot(v, u) / z);
      ymax = std::max(ymax, glm::dot(v, u) / z);
    }
    if (iter == 0 && xmin < xmax) {
      float dist = glm::length(cam.target - cam.eye);
      centre += r * (0.5f * (xmin + xmax) * dist) + u * (0.5f * (ymin + ymax) * dist);
    }
  }
  fitClipPlanes(cam, b);
  return cam;
}

void fitClipPlanes(Camera& cam, const Bounds& b) {
  if (b.empty()) return;
  glm::vec3 f = cam.viewDir();
  float zmin = 1e30f, zmax = -1e30f;
  for (int i = 0; i < 8; ++i) {
    glm::vec3 corner((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
    float z = glm::dot(corner - cam.eye, f);
    zmin = std::min(zmin, z);
    zmax = std::max(zmax, z);
  }
  float diam = std::max(b.diameter(), 1e-6f);
  cam.farPlane = std::max(zmax * 1.02f, diam * 1e-3f);
  cam.nearPlane = std::max(zmin * 0.98f, cam.farPlane * 1e-4f);
  if (cam.nearPlane <= 0.f) cam.nearPlane = cam.farPlane * 1e-4f;
}

glm::vec3 projectToPixel(const Camera& cam, int width, int height, const glm::vec3& p) {
  glm::vec4 clip = cam.projection(static_cast<float>(width) / static_cast<float>(height)) *
                   cam.view() * glm::vec4(p, 1.f);
  glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return {(ndc.x * 0.5f + 0.5f) * static_cast<float>(width),
          (0.5f - ndc.y * 0.5f) * static_cast<float>(height), clip.w};
}

}  // namespace sf::scene
