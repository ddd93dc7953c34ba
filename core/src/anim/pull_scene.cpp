// The animation a pull draws, resolved from a scene file or the quick form (sf/anim/pull_scene.h).
#include "sf/anim/pull_scene.h"

#include "sf/scene/load_model.h"

namespace sf::anim {

Result<PullScene> loadPull(const std::filesystem::path& input, std::optional<scene::UpAxis> up, const QuickPull& quick,
                           const frame::Overrides& over) {
  PullScene p;
  SF_ASSIGN(p.file, io::sceneOrModel(input, up));
  if (quick.from.empty() != quick.to.empty()) return Error{"the quick form needs both --from and --to"};
  if (!(quick.seconds > 0 && quick.seconds <= 36000)) return Error{"--seconds must lie in (0, 36000]"};
  if (!(quick.fps > 0 && quick.fps <= 1000)) return Error{"--fps must lie in (0, 1000]"};
  io::Animation anim;
  const bool across = quick.from.empty() && !p.file.animation;
  if (!quick.from.empty()) {
    auto f0 = focus::parseFocus(quick.from);
    if (!f0) return Error{"--from: " + f0.error().message};
    auto f1 = focus::parseFocus(quick.to);
    if (!f1) return Error{"--to: " + f1.error().message};
    anim = quickPull(*f0, *f1, quick.seconds, quick.fps);
  } else if (p.file.animation) {
    anim = *p.file.animation;
  }
  // The style is checked before the (slow) model import.
  SF_TRY(frame::resolveStyle(p.file, over));
  scene::LoadOptions lo;
  lo.upAxis = p.file.up;
  SF_ASSIGN(scene::Scene model, scene::loadModel(p.file.modelPath(), lo));
  p.model = std::make_unique<scene::Scene>(std::move(model));
  if (across) {
    const FocusPair ends = acrossModel(*p.model);
    anim = quickPull(ends.from, ends.to, quick.seconds, quick.fps);
    p.assumed = (input.empty() ? std::string("the default scene") : input.filename().string()) +
                " has no keyframes: the focus goes across the model, " + focus::focusToString(ends.from) + " to " +
                focus::focusToString(ends.to) + " (--from / --to choose)";
  }
  SF_ASSIGN(p.base, frame::resolveSetup(p.file, *p.model, over));
  // Each key's focus resolved against the model once, so that a segment pattern matching no
  // component names its keyframe and line (or its flag), not the first frame that meets it.
  for (std::size_t k = 0; k < anim.keys.size(); ++k) {
    if (!anim.keys[k].focus) continue;
    auto ff = focus::makeFocusFrame(*anim.keys[k].focus, *p.model, p.base.camera, p.base.width, p.base.height);
    if (ff.ok()) continue;
    if (!quick.from.empty()) return Error{std::string(k == 0 ? "--from: " : "--to: ") + ff.error().message};
    const std::string file = input.empty() ? std::string("the default scene") : input.string();
    const std::string what = "keyframe " + std::to_string(k) + " (animation.keys[" + std::to_string(k) + "]): " + ff.error().message;
    return anim.keys[k].line > 0 ? Error::at(file, anim.keys[k].line, what) : Error::at(file, what);
  }
  p.timeline = std::make_unique<Timeline>(anim, p.base, *p.model);
  for (int f = 0; f < p.timeline->frameCount(); ++f) SF_TRY(p.timeline->setupAt(f));
  return p;
}

}  // namespace sf::anim
