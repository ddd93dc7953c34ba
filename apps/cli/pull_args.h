// The options `stylefocus pull` and `stylefocus coherence` share: what to animate (a scene
// file's keyframes or the quick form), its style and size, the backend, the frames.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sf/anim/pull.h"
#include "sf/anim/pull_scene.h"
#include "sf/frame/renderer.h"

namespace sf::cli {

struct PullSceneArgs {
  std::string input;
  anim::QuickPull quick;
  std::string frames, size, style, up, backend = "auto";
  std::vector<std::string> set;
  int msaa = 4;
};

void addPullSceneOptions(CLI::App* cmd, PullSceneArgs& a);
// The animation, resolved and checked (the model loaded).
Result<anim::PullScene> loadPullScene(const PullSceneArgs& a);
// --frames, or every frame.
Result<anim::FrameRange> framesArg(const PullSceneArgs& a, const anim::Timeline& tl);
// A renderer on the chosen backend with the pull's scene.
Result<std::unique_ptr<frame::Renderer>> pullRenderer(const PullSceneArgs& a, const anim::PullScene& p);

}  // namespace sf::cli
