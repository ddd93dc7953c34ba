// The scene file (JSON, versioned): model path, camera, light, focus, style reference and
// overrides, colour rules and output size. Loaded and saved losslessly.
//
// {
//   "format": "stylefocus-scene", "version": 1,
//   "model": "../models/fzk_haus.obj",            // relative to this file
//   "up": "y",                                     // optional override: x | y | z
//   "camera": {"auto": {"azimuth_deg": 35, "elevation_deg": 28, "fov_deg": 35}}
//          or {"eye": [x,y,z], "target": [x,y,z], "up": [0,1,0], "fov_deg": 40},
//   "light": {"azimuth_deg": -35, "elevation_deg": 40},
//   "focus": {"model": "3d", "point": [x,y,z]} | {"model": "2d", "point": [u,v]}
//          | {"model": "plane", "point": [x,y,z]}
//          | {"model": "segment", "values": [{"pattern": "IfcDoor*", "value": 1}], "default": 0},
//   "style": "ink-wash",                           // built-in name or a .json path (default)
//   "set": {"blur.at_lo": 6},                      // style overrides
//   "colour_rules": [{"pattern": "IfcWindow*", "colour": [0.55, 0.7, 0.85]}],
//   "output": {"width": 1280, "height": 720},
//   "animation": {"fps": 24, "keys": [...]}       // version 2 only (sf/io/scene_keyframes.h)
// }
// Version 1 (no animation) is still read; a file with an animation is saved as version 2.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sf/base/result.h"
#include "sf/focus/focus.h"
#include "sf/io/focus_json.h"
#include "sf/io/scene_keyframes.h"
#include "sf/scene/camera.h"
#include "sf/style/palette.h"

namespace sf::io {

struct CameraSpec {
  bool automatic = true;
  scene::FramingOptions framing;  // when automatic
  scene::Camera camera;           // when not
  bool operator==(const CameraSpec& o) const;
};

struct SceneFile {
  std::filesystem::path baseDir;  // folder of the scene file (model paths are relative to it)
  std::string model;
  std::optional<scene::UpAxis> up;
  CameraSpec camera;
  std::optional<float> lightAzimuthDeg, lightElevationDeg;
  std::optional<focus::Focus> focus;
  std::string style = "ink-wash";  // the default style (pen and ink over watercolour)
  nlohmann::json styleOverrides = nlohmann::json::object();
  std::vector<style::ColourRule> colourRules;
  int width = 1280, height = 720;
  std::optional<Animation> animation;  // keyframes (version 2)

  std::filesystem::path modelPath() const;
};

Result<SceneFile> parseSceneFile(const std::string& text, const std::string& where,
                                 const std::filesystem::path& baseDir);
Result<SceneFile> loadSceneFile(const std::filesystem::path& path);
std::string sceneFileToJson(const SceneFile& s);
Status saveSceneFile(const std::filesystem::path& path, const SceneFile& s);

// True when the path looks like a scene file rather than a model (by extension and content).
bool isSceneFile(const std::filesystem::path& path);

// What `stylefocus render PATH` draws: the scene file at PATH, or a scene of the model at PATH
// with everything else automatic; an empty path is the embedded default scene. A .json file
// that is not a scene is an error saying what it is instead.
Result<SceneFile> sceneOrModel(const std::filesystem::path& path, std::optional<scene::UpAxis> up = std::nullopt);

}  // namespace sf::io
