#include "sf/scene/camera.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

namespace sf::scene {

glm::mat4 Camera::view() const { return glm::lookAt(eye, target, up); }

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(glm::radians(fovYDeg), aspect, nearPlane, farPlane);
}

namespace {

// Places the camera on the given viewing direction so that every point lies inside the frame:
// for a point c (relative to the target), d >= c.back + |c.r| / tanH and d >= c.back + |c.u| / tanV.
// A second pass re-centres the target on the projected extent, so the framing is tight on
// both sides.
Camera fitPoints(const std::vector<glm::vec3>& pts, const glm::vec3& startCentre, float aspect,
                 const FramingOptions& opt) {
  Camera cam;
  cam.fovYDeg = opt.fovYDeg;
  cam.up = glm::vec3(0.f, 1.f, 0.f);
  const float az = glm::radians(opt.azimuthDeg), el = glm::radians(opt.elevationDeg);
  const glm::vec3 back(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
  const glm::vec3 f = -back;
  const glm::vec3 r = glm::normalize(glm::cross(f, cam.up));
  const glm::vec3 u = glm::cross(r, f);
  const float tanV = std::tan(glm::radians(opt.fovYDeg) * 0.5f) * (1.f - opt.margin);
  const float tanH = tanV * aspect;
  glm::vec3 centre = startCentre;
  for (int iter = 0; iter < 3; ++iter) {
    float d = 0.f;
    for (const auto& p : pts) {
      glm::vec3 c = p - centre;
      d = std::max(d, glm::dot(c, back) + std::abs(glm::dot(c, r)) / tanH);
      d = std::max(d, glm::dot(c, back) + std::abs(glm::dot(c, u)) / tanV);
    }
    cam.target = centre;
    cam.eye = centre + back * d;
    float xmin = 1e9f, xmax = -1e9f, ymin = 1e9f, ymax = -1e9f;
    for (const auto& p : pts) {
      glm::vec3 v = p - cam.eye;
      float z = glm::dot(v, f);
      if (z <= 1e-6f) continue;
      xmin = std::min(xmin, glm::dot(v, r) / z);
      xmax = std::max(xmax, glm::dot(v, r) / z);
      ymin = std::min(ymin, glm::dot(v, u) / z);
      ymax = std::max(ymax, glm::dot(v, u) / z);
    }
    if (iter < 2 && xmin < xmax) {
      float dist = glm::length(cam.target - cam.eye);
      centre += r * (0.5f * (xmin + xmax) * dist) + u * (0.5f * (ymin + ymax) * dist);
    }
  }
  return cam;
}

std::vector<glm::vec3> cornersOf(const Bounds& b) {
  std::vector<glm::vec3> c;
  for (int i = 0; i < 8; ++i)
    c.emplace_back((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
  return c;
}

}  // namespace

Camera frameBounds(const Bounds& b, float aspect, const FramingOptions& opt) {
  if (b.empty()) return Camera{};
  Camera cam = fitPoints(cornersOf(b), b.centre(), aspect, opt);
  fitClipPlanes(cam, b);
  return cam;
}

Camera frameScene(const Scene& s, float aspect, const FramingOptions& opt) {
  if (s.bounds.empty()) return Camera{};
  // The model's own points, not its bounding box: an irregular model (a house on a hillside)
  // fills much less of the frame than its box would. At most ~50K points are used.
  std::vector<glm::vec3> pts;
  const std::size_t n = s.mesh.positions.size() + s.lines.points.size();
  const std::size_t stride = std::max<std::size_t>(1, n / 50000);
  for (std::size_t i = 0; i < s.mesh.positions.size(); i += stride) pts.push_back(s.mesh.positions[i]);
  for (std::size_t i = 0; i < s.lines.points.size(); i += stride) pts.push_back(s.lines.points[i]);
  if (pts.empty()) pts = cornersOf(s.bounds);
  Camera cam = fitPoints(pts, s.bounds.centre(), aspect, opt);
  fitClipPlanes(cam, s.bounds);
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
