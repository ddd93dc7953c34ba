// Resolves what a still needs — camera, focus, style, colours, size — from a scene file, the
// loaded model and command-line overrides, validating everything before any pixel is drawn.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sf/base/result.h"
#include "sf/frame/frame_spec.h"
#include "sf/io/scene_file.h"
#include "sf/io/view_text.h"
#include "sf/scene/scene.h"

namespace sf::frame {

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

// The frame a still of this setup draws: its camera, focus, style and size. The component colours
// are left to the renderer, which derives them from the style and the scene file's colour rules
// (SceneOptions), so that a palette change on a live renderer takes effect.
FrameSpec frameSpecFor(const RenderSetup& s);

// The style with the scene file's "set" and "light", then the command line's overrides.
Result<style::Style> resolveStyle(const io::SceneFile& sf, const Overrides& o);

Result<RenderSetup> resolveSetup(const io::SceneFile& sf, const scene::Scene& s, const Overrides& o);

// The scene a render resolved, to save as a scene file (--save-scene): `loaded` with the setup's
// focus and size, the overrides' style, their --set and --d0/--d1/--e0/--e1 values (as the
// resolved style holds them) and their explicit camera or framing. The model and a style file
// become absolute paths, so the saved file may live in any folder; loaded back and resolved
// against the same model it gives the same camera, focus, size and style.
io::SceneFile resolvedSceneFile(const io::SceneFile& loaded, const RenderSetup& setup, const Overrides& o);

}  // namespace sf::frame
