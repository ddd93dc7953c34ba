// The options `stylefocus pull` and `stylefocus coherence` share (pull_args.h).
#include "pull_args.h"

#include "cli_util.h"
#include "sf/base/paths.h"
#include "sf/base/input_file.h"
#include "sf/frame/memory_estimate.h"

namespace sf::cli {

void addPullSceneOptions(CLI::App* cmd, PullSceneArgs& a) {
  cmd->add_option("input", a.input, "Scene file with keyframes, or a model; default: the embedded scene (without keyframes or --from/--to, the focus goes across the model)");
  cmd->add_option("--from", a.quick.from,
                  "Quick form: the focus at the start (3d:X,Y,Z | 2d:U,V | plane:X,Y,Z | segment:P=F,... | at:X,Y, the 3D point "
                  "under that pixel of the first frame)");
  cmd->add_option("--to", a.quick.to, "Quick form: the focus at the end");
  cmd->add_option("--seconds", a.quick.seconds, "Quick form: the pull's length (default 5)");
  cmd->add_option("--fps", a.quick.fps, "Quick form: frames per second (default 24)");
  cmd->add_option("--frames", a.frames, "Only frames A-B (global numbers, inclusive) or N");
  cmd->add_option("--size", a.size, "Image size WIDTHxHEIGHT (default the scene's)");
  cmd->add_option("--style", a.style, "Built-in style name or style file (.json)");
  cmd->add_option("--set", a.set, "Override a style parameter, key=value (repeatable)");
  cmd->add_option("--up", a.up, "Override the model's up axis")->check(CLI::IsMember({"x", "y", "z"}));
  cmd->add_option("--msaa", a.msaa, "MSAA samples; 1 = FXAA instead (default 4)");
  cmd->add_option("--backend", a.backend, "auto, cpu or gl (see `stylefocus render --help`)")
      ->check(CLI::IsMember({"auto", "cpu", "gl"}));
}

Result<anim::PullScene> loadPullScene(const PullSceneArgs& a) {
  if (a.msaa < 1 || a.msaa > 16) return Error{"--msaa " + std::to_string(a.msaa) + ": must lie in 1..16"};
  SF_ASSIGN(frame::Overrides over, frameOverrides(a.style, a.set, a.size));
  // --from / --to at:X,Y: the point under that pixel of the first frame, picked by a renderer of
  // the backend the pull will draw with.
  std::unique_ptr<frame::Renderer> picker;  // one for both ends
  auto pick = [&](const scene::Scene& s, const frame::RenderSetup& setup, int x, int y) -> Result<std::optional<glm::vec3>> {
    if (!picker) {
      SF_ASSIGN(picker, openRenderer(a.backend));
      picker->setScene(s, {{}, cacheDir()});
    }
    frame::FrameSpec spec = frame::frameSpecFor(setup);
    spec.msaa = a.msaa;
    SF_ASSIGN(std::optional<frame::Pick> hit, picker->pick(spec, x, y));
    if (!hit) return std::optional<glm::vec3>{};
    return std::optional<glm::vec3>{hit->position};
  };
  SF_ASSIGN(anim::PullScene p, anim::loadPull(a.input, scene::parseUpAxis(a.up), a.quick, over, pick));
  if (!p.note.empty()) note(p.note);
  SF_TRY(checkMemoryEstimate(frame::estimateFrameBytes(p.base.width, p.base.height, a.msaa, p.model->mesh.triangleCount(), true),
                             "rendering " + std::to_string(p.base.width) + "x" + std::to_string(p.base.height)));
  return p;
}

Result<anim::FrameRange> framesArg(const PullSceneArgs& a, const anim::Timeline& tl) {
  if (a.frames.empty()) return anim::FrameRange{0, tl.frameCount() - 1};
  return anim::parseFrameRange(a.frames, tl.frameCount());
}

Result<std::unique_ptr<frame::Renderer>> pullRenderer(const PullSceneArgs& a, const anim::PullScene& p) {
  SF_ASSIGN(auto r, openRenderer(a.backend));
  r->setScene(*p.model, {p.file.colourRules, cacheDir()});
  return r;
}

}  // namespace sf::cli
