// The animation a pull draws, resolved from a scene file or the quick form (sf/anim/pull_scene.h).
#include "sf/anim/pull_scene.h"

#include "sf/io/view_text.h"
#include "sf/scene/load_model.h"

namespace sf::anim {

namespace {

constexpr const char* kAt = "at:";

bool isPick(const std::string& text) { return text.rfind(kAt, 0) == 0; }

// A quick form's focus that needs no model: nullopt for at:X,Y (picked once the model is loaded).
Result<std::optional<focus::Focus>> parsedFocus(const std::string& text, const std::string& flag) {
  if (isPick(text)) {  // its numbers checked before the model's (slow) load, its size after
    SF_TRY(io::parsePixelNumbers(text.substr(std::string(kAt).size()), flag + " " + text));
    return std::optional<focus::Focus>{};
  }
  auto f = focus::parseFocus(text);
  if (!f) return Error{flag + ": " + f.error().message};
  return std::optional<focus::Focus>{*f};
}

// at:X,Y: a 3D focus at the point under that pixel of the still (the first frame of a quick pull).
Result<focus::Focus> pickedFocus(const std::string& text, const std::string& flag, const PullScene& p, const PickFn& pick) {
  const std::string label = flag + " " + text;
  SF_ASSIGN(io::Pixel px, io::parsePixel(text.substr(std::string(kAt).size()), p.base.width, p.base.height, label));
  if (!pick) return Error{label + ": picking a point needs a renderer"};
  SF_ASSIGN(std::optional<glm::vec3> hit, pick(*p.model, p.base, px.x, px.y));
  if (!hit)
    return Error{label + ": no model under that pixel of the " + std::to_string(p.base.width) + "x" +
                 std::to_string(p.base.height) + " first frame (background)"};
  focus::Focus f;
  f.model = focus::FocusModel::Point3D;
  f.point = *hit;
  return f;
}

}  // namespace

Result<PullScene> loadPull(const std::filesystem::path& input, std::optional<scene::UpAxis> up, const QuickPull& quick,
                           const frame::Overrides& over, const PickFn& pick) {
  PullScene p;
  SF_ASSIGN(p.file, io::sceneOrModel(input, up));
  if (quick.from.empty() != quick.to.empty()) return Error{"the quick form needs both --from and --to"};
  if (!(quick.seconds > 0 && quick.seconds <= 36000)) return Error{"--seconds must lie in (0, 36000]"};
  if (!(quick.fps > 0 && quick.fps <= 1000)) return Error{"--fps must lie in (0, 1000]"};
  io::Animation anim;
  const bool isQuick = !quick.from.empty(), across = !isQuick && !p.file.animation;
  std::optional<focus::Focus> from, to;
  if (isQuick) {
    SF_ASSIGN(from, parsedFocus(quick.from, "--from"));
    SF_ASSIGN(to, parsedFocus(quick.to, "--to"));
  } else if (p.file.animation) {
    anim = *p.file.animation;
  }
  // The style is checked before the (slow) model import.
  SF_TRY(frame::resolveStyle(p.file, over));
  scene::LoadOptions lo;
  lo.upAxis = p.file.up;
  SF_ASSIGN(scene::Scene model, scene::loadModel(p.file.modelPath(), lo));
  p.model = std::make_unique<scene::Scene>(std::move(model));
  SF_ASSIGN(p.base, frame::resolveSetup(p.file, *p.model, over));
  if (isQuick) {
    std::string picked;
    if (!from) {
      SF_ASSIGN(from, pickedFocus(quick.from, "--from", p, pick));
      picked = "--from " + quick.from + " is " + focus::focusToString(*from);
    }
    if (!to) {
      SF_ASSIGN(to, pickedFocus(quick.to, "--to", p, pick));
      picked += (picked.empty() ? "" : ", ") + ("--to " + quick.to + " is " + focus::focusToString(*to));
    }
    if (from->model != to->model)
      picked += (picked.empty() ? "" : "; ") + std::string("--from is a ") + focus::focusModelName(from->model) +
                " focus and --to a " + focus::focusModelName(to->model) +
                " one: the focus does not move between them, it switches at the last frame";
    p.note = picked;
    anim = quickPull(*from, *to, quick.seconds, quick.fps);
  } else if (across) {
    const FocusPair ends = acrossModel(*p.model);
    anim = quickPull(ends.from, ends.to, quick.seconds, quick.fps);
    p.note = (input.empty() ? std::string("the default scene") : input.filename().string()) +
             " has no keyframes: the focus goes across the model, " + focus::focusToString(ends.from) + " to " +
             focus::focusToString(ends.to) + " (--from / --to choose)";
  }
  // Each key's focus resolved against the model once, so that a segment pattern matching no
  // component names its keyframe and line (or its flag), not the first frame that meets it.
  for (std::size_t k = 0; k < anim.keys.size(); ++k) {
    if (!anim.keys[k].focus) continue;
    auto ff = focus::makeFocusFrame(*anim.keys[k].focus, *p.model, p.base.camera, p.base.width, p.base.height);
    if (ff.ok()) continue;
    if (isQuick) return Error{std::string(k == 0 ? "--from: " : "--to: ") + ff.error().message};
    const std::string file = input.empty() ? std::string("the default scene") : input.string();
    const std::string what = "keyframe " + std::to_string(k) + " (animation.keys[" + std::to_string(k) + "]): " + ff.error().message;
    return anim.keys[k].line > 0 ? Error::at(file, anim.keys[k].line, what) : Error::at(file, what);
  }
  p.timeline = std::make_unique<Timeline>(anim, p.base, *p.model);
  for (int f = 0; f < p.timeline->frameCount(); ++f) SF_TRY(p.timeline->setupAt(f));
  p.overrides = over;
  return p;
}

io::SceneFile pullSceneFile(const PullScene& p) {
  io::SceneFile s = frame::resolvedSceneFile(p.file, p.base, p.overrides);
  s.animation = p.timeline->animation();
  return s;
}

}  // namespace sf::anim
