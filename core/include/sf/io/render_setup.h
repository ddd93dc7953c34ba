// Resolves what a still needs — camera, focus, style, colours, size — from a scene file, the
// loaded model and command-line overrides, validating everything before any pixel is drawn.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sf/base/result.h"
#include "sf/io/scene_file.h"
#include "sf/scene/scene.h"

namespace sf::io {

struct Overrides {
  std::optional<std::string> style;
  std::vector<std::pair<std::string, std::string>> set;  // --set key=value, in order
  std::optional<focus::Focus> focus;
  std::optional<float> d0, d1, e0, e1;
  std::optional<int> width, height;
  std::optional<scene::Camera> camera;
  std::optional<scene::FramingOptions> framing;
};

struct RenderSetup {
  scene::Camera camera;
  focus::Focus focus;
  focus::FocusFrame focusFrame;
  style::Style style;
  std::vector<glm::vec3> componentColours;
  int width = 1280, height = 720;
};

// The style with the scene file's "set" and "light", then the command line's overrides.
Result<style::Style> resolveStyle(const SceneFile& sf, const Overrides& o);

Result<RenderSetup> resolveSetup(const SceneFile& sf, const scene::Scene& s, const Overrides& o);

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

}  // namespace sf::io
