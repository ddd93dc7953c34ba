#include "sf/io/view_text.h"

#include <cmath>

#include "sf/base/strings.h"

namespace sf::io {

Status checkCamera(const scene::Camera& c, const std::string& where) {
  auto ok3 = [](const glm::vec3& v) {
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(v[i]) || std::fabs(v[i]) > kMaxCoordinate) return false;
    return true;
  };
  if (!ok3(c.eye) || !ok3(c.target) || !ok3(c.up))
    return Error::at(where, "camera coordinates must be finite numbers (at most 1e18 in size)");
  const glm::vec3 f = c.target - c.eye;
  if (!(glm::length(f) > 0.f)) return Error::at(where, "camera eye and target coincide");
  if (!(glm::length(c.up) > 0.f)) return Error::at(where, "the camera's up vector is zero");
  if (!(glm::length(glm::cross(glm::normalize(f), glm::normalize(c.up))) > 1e-6f))
    return Error::at(where, "the camera looks along its up vector (move the eye or give another \"up\")");
  if (!(c.fovYDeg > 1.f && c.fovYDeg < 170.f))
    return Error::at(where, "the field of view must lie in (1, 170) degrees");
  return okStatus();
}

Result<std::pair<int, int>> parseSize(const std::string& text) {
  auto parts = split(toLower(text), 'x');
  if (parts.size() != 2) return Error{"--size \"" + text + "\": expected WIDTHxHEIGHT, e.g. 1280x720"};
  auto w = parseInt(parts[0]), h = parseInt(parts[1]);
  if (!w || !h) return Error{"--size \"" + text + "\": expected WIDTHxHEIGHT, e.g. 1280x720"};
  if (*w < 1 || *h < 1) return Error{"--size " + text + ": width and height must be at least 1"};
  if (*w > kMaxImageSide || *h > kMaxImageSide)
    return Error{"--size " + text + ": at most " + std::to_string(kMaxImageSide) + " per side"};
  return std::pair<int, int>(static_cast<int>(*w), static_cast<int>(*h));
}

Result<scene::Camera> parseCamera(const std::string& text) {
  auto v = parseNumberList(text);
  if (!v || (v->size() != 6 && v->size() != 7))
    return Error{"--camera \"" + text + "\": expected EX,EY,EZ,TX,TY,TZ[,FOV_DEG]"};
  if (!allFinite(*v)) return Error{"--camera " + text + ": the numbers must be finite"};
  for (double x : *v)
    if (std::fabs(x) > kMaxCoordinate) return Error{"--camera " + text + ": the coordinates must be at most 1e18 in size"};
  scene::Camera c;
  c.eye = glm::vec3((*v)[0], (*v)[1], (*v)[2]);
  c.target = glm::vec3((*v)[3], (*v)[4], (*v)[5]);
  if (v->size() == 7) c.fovYDeg = static_cast<float>((*v)[6]);
  if (!(glm::length(c.eye - c.target) > 0.f)) return Error{"--camera: eye and target coincide"};
  if (!(c.fovYDeg > 1.f && c.fovYDeg < 170.f)) return Error{"--camera: field of view must lie in (1, 170) degrees"};
  SF_TRY(checkCamera(c, "--camera " + text));
  return c;
}

Result<glm::dvec2> parsePixelNumbers(const std::string& text, const std::string& label) {
  auto xy = parseNumberList(text, 2);
  if (!xy || !allFinite(*xy) || std::fabs((*xy)[0]) > 1e6 || std::fabs((*xy)[1]) > 1e6)
    return Error{(label.empty() ? "--focus-at-pixel \"" + text + "\"" : label) + ": expected X,Y in pixels"};
  return glm::dvec2((*xy)[0], (*xy)[1]);
}

Result<Pixel> parsePixel(const std::string& text, int width, int height, const std::string& label) {
  SF_ASSIGN(const glm::dvec2 xy, parsePixelNumbers(text, label));
  const double x = xy.x, y = xy.y;
  if (x < 0 || y < 0 || x >= width || y >= height)
    return Error{(label.empty() ? "--focus-at-pixel " + text : label) + ": outside the " + std::to_string(width) + "x" +
                 std::to_string(height) + " image"};
  return Pixel{static_cast<int>(x), static_cast<int>(y)};
}

}  // namespace sf::io
