// What `stylefocus pull` and `stylefocus coherence` animate: a scene file's keyframes, or the
// quick form (a model or scene and two foci), with the command line's style and size, resolved and
// every frame checked before the first is drawn.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "sf/anim/timeline.h"
#include "sf/base/result.h"
#include "sf/frame/frame_setup.h"
#include "sf/io/scene_file.h"
#include "sf/scene/scene.h"

namespace sf::anim {

struct QuickPull {
  // Focus text (3d:X,Y,Z | 2d:U,V | plane:X,Y,Z | segment:...), or at:X,Y — the 3D point under
  // that pixel of the first frame (picked through PickFn); both or neither.
  std::string from, to;
  double seconds = 5, fps = 24;
};

// The 3D point under pixel (x, y) of the frame `setup` draws of `s` (nullopt: the background).
// The command gives it its renderer; core draws nothing here.
using PickFn = std::function<Result<std::optional<glm::vec3>>(const scene::Scene& s, const frame::RenderSetup& setup,
                                                              int x, int y)>;

struct PullScene {
  io::SceneFile file;
  std::unique_ptr<scene::Scene> model;
  frame::RenderSetup base;
  std::unique_ptr<Timeline> timeline;
  frame::Overrides overrides;  // the command line's, as given to loadPull
  // What the command should say ("" when the scene or the flags gave everything): the pull
  // across the model (acrossModel) when neither keyframes nor --from / --to were given, or the
  // points that at:X,Y picked.
  std::string note;
};

// `input`: a scene file or model (empty: the embedded default scene); its keyframes, else the
// quick form's two foci, else the pull across the model over quick.seconds at quick.fps. Errors
// name the flag or the file line.
Result<PullScene> loadPull(const std::filesystem::path& input, std::optional<scene::UpAxis> up, const QuickPull& quick,
                           const frame::Overrides& over, const PickFn& pick = {});

// The pull as a scene file (version 2), for `pull --save-scene`: the scene with the command
// line's style, size and overrides (frame::resolvedSceneFile: the model and a style file as
// absolute paths) and the animation the pull draws — the quick form's two keys, at:X,Y as the
// points it picked, or the pull across the model. Loaded back, it draws the same frames.
io::SceneFile pullSceneFile(const PullScene& p);

}  // namespace sf::anim
