// The view as a user writes it: an image size ("1280x720"), an explicit camera
// ("EX,EY,EZ,TX,TY,TZ[,FOV]") and a pixel ("X,Y"), parsed and checked with errors that name what
// was given. Used by the scene file's reader and by the command line's --size, --camera and
// --focus-at-pixel.
#pragma once

#include <string>
#include <utility>

#include <glm/glm.hpp>

#include "sf/base/result.h"
#include "sf/scene/camera.h"

namespace sf::io {

// The largest image side a render accepts (--size, a scene file's "output").
inline constexpr int kMaxImageSide = 16384;
// The largest camera or focus coordinate magnitude (squares stay finite in float).
inline constexpr float kMaxCoordinate = 1e18f;

// An explicit camera is usable: finite coordinates, eye and target apart, up not zero nor along
// the view, field of view in (1, 170). Errors start with `where`.
Status checkCamera(const scene::Camera& c, const std::string& where);

// "1280x720" -> (1280, 720), with a clear error for 0x0, junk or > kMaxImageSide.
Result<std::pair<int, int>> parseSize(const std::string& text);
// "EX,EY,EZ,TX,TY,TZ[,FOV]" -> an explicit camera (up = +Y).
Result<scene::Camera> parseCamera(const std::string& text);

// A pixel of an image, from its top-left corner.
struct Pixel {
  int x = 0, y = 0;
  bool operator==(const Pixel&) const = default;
};
// "X,Y" (--focus-at-pixel) -> the pixel holding that point of a width x height image (fractions
// are cut to the pixel); errors name the flag and say the image's size when it lies outside.
// `label` begins the errors in place of `--focus-at-pixel X,Y` (e.g. "--from at:X,Y").
Result<Pixel> parsePixel(const std::string& text, int width, int height, const std::string& label = "");
// Its numbers alone, before the image's size is known.
Result<glm::dvec2> parsePixelNumbers(const std::string& text, const std::string& label = "");

}  // namespace sf::io
