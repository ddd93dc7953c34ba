// Helpers for the lines tests: a camera looking straight down -Z at the z = 0 plane, so that
// world points on that plane map to pixels by a fixed scale, and paths given in pixels.
#pragma once

#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "sf/lines/line_paths.h"
#include "sf/scene/camera.h"

namespace sf::lines::test {

struct PlaneView {
  int width = 400, height = 200;
  scene::Camera cam;
  PlaneView(int w = 400, int h = 200) : width(w), height(h) {
    cam.eye = {0.f, 0.f, 10.f};
    cam.target = {0.f, 0.f, 0.f};
    cam.fovYDeg = 40.f;
    cam.nearPlane = 0.1f;
    cam.farPlane = 100.f;
  }
  // The point of the z = 0 plane under pixel (x, y) (pixel coordinates, y down).
  glm::vec3 world(float x, float y) const {
    const float t = std::tan(glm::radians(cam.fovYDeg) * 0.5f) * 10.f;
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    return {(x / static_cast<float>(width) * 2.f - 1.f) * t * aspect,
            (1.f - y / static_cast<float>(height) * 2.f) * t, 0.f};
  }
  // A straight path between two pixels.
  void addLine(LinePaths& p, glm::vec2 a, glm::vec2 b, std::uint8_t kind = kCrease) const {
    const glm::vec3 pts[2] = {world(a.x, a.y), world(b.x, b.y)};
    p.addPath(pts, kind, 0, false);
  }
};

}  // namespace sf::lines::test
