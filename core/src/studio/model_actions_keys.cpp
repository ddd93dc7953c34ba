// The keyframe actions (issue 13's focus pull made editable, issue 14; beyond the papers): a key
// captures the current focus (any model), camera and overridden parameters; keys stay sorted, each
// time once, and the animation is checked by io::parseAnimation's rules after every edit.
#include <algorithm>
#include <cmath>

#include "model_action_handlers.h"

namespace sf::studio::detail {
using nlohmann::json;

namespace {


// The keys after an edit, checked as a scene file's would be (sorted, each time once, typed
// values) by writing and reading them back.
Status checkAnimation(const io::Animation& anim, const Args& a) {
  auto back = io::parseAnimation(io::animationToJson(anim), "", a.what());
  if (!back.ok()) return Error{back.error().message};
  return okStatus();
}

io::Keyframe keyOfDocument(const Document& d, double time) {
  io::Keyframe k;
  k.time = time;
  k.focus = d.scene.focus;
  // An automatic camera is resolved only by the renderer: the key leaves the camera out.
  if (!d.scene.camera.automatic) {
    const auto& c = d.scene.camera.camera;
    k.camera = io::CameraKey{c.eye, c.target, c.up, c.fovYDeg};
  }
  k.set = d.scene.styleOverrides;
  return k;
}

void sortKeys(io::Animation& anim) {
  std::stable_sort(anim.keys.begin(), anim.keys.end(),
                   [](const io::Keyframe& x, const io::Keyframe& y) { return x.time < y.time; });
}

std::size_t keyCount(const Document& d) { return d.scene.animation ? d.scene.animation->keys.size() : 0; }

// A key's values given with add_key in place of the document's: what the studio shows at the
// playhead between keys (the keys evaluated there), which the document's own values are not.
Status takeGivenValues(io::Keyframe& k, const Args& a) {
  const json& args = a.fields();
  if (args.contains("focus")) {
    SF_ASSIGN(io::SceneFile s, parseSceneFields({{"focus", args["focus"]}}, a.what()));
    k.focus = s.focus;
  }
  if (args.contains("camera")) {
    SF_ASSIGN(io::SceneFile s, parseSceneFields({{"camera", args["camera"]}}, a.what()));
    if (s.camera.automatic) return a.error("camera", "a key's camera is an eye and a target, not \"auto\"");
    const auto& c = s.camera.camera;
    k.camera = io::CameraKey{c.eye, c.target, c.up, c.fovYDeg};
  }
  if (args.contains("set")) {
    const json& set = args["set"];
    if (!set.is_object()) return a.error("set", "must be an object {\"style.key\": value, ...}");
    for (auto it = set.begin(); it != set.end(); ++it) {
      SF_TRY(knownParamKey(Mode::Scene, it.key()));
      auto v = checkedStyleValue(it.key(), it.value());
      if (!v.ok()) return a.error("set", v.error().message);
      k.set[it.key()] = *v;
    }
  }
  return okStatus();
}

Status addKey(Document& d, const Args& a) {
  SF_TRY(a.only({"time", "focus", "camera", "set"}));
  SF_ASSIGN(double t, a.number("time", 0, 1e9));
  io::Animation anim = d.scene.animation.value_or(io::Animation{});
  io::Keyframe k = keyOfDocument(d, t);
  SF_TRY(takeGivenValues(k, a));
  if (const auto same = anim.keyAt(t)) {
    io::Keyframe& replaced = anim.keys[*same];
    k.time = replaced.time;
    k.easing = replaced.easing;  // replaced: what it eases with stays
    replaced = k;
  } else {
    anim.keys.push_back(k);
    sortKeys(anim);
  }
  SF_TRY(checkAnimation(anim, a));
  d.scene.animation = std::move(anim);
  return okStatus();
}

Status moveKey(Document& d, const Args& a) {
  SF_TRY(a.only({"index", "time"}));
  SF_ASSIGN(std::size_t i, a.index("index", keyCount(d)));  // fails when there are no keys
  SF_ASSIGN(double t, a.number("time", 0, 1e9));
  const auto& keys = d.scene.animation->keys;
  for (std::size_t j = 0; j < keys.size(); ++j)
    if (j != i && std::fabs(keys[j].time - t) < io::kSameKeyTime)
      return a.error("time", "key " + std::to_string(j) + " is already at that time");
  io::Animation anim = *d.scene.animation;
  anim.keys[i].time = t;
  sortKeys(anim);
  SF_TRY(checkAnimation(anim, a));
  d.scene.animation = std::move(anim);
  return okStatus();
}

Status deleteKey(Document& d, const Args& a) {
  SF_TRY(a.only({"index"}));
  SF_ASSIGN(std::size_t i, a.index("index", keyCount(d)));  // fails when there are no keys
  auto& keys = d.scene.animation->keys;
  keys.erase(keys.begin() + static_cast<std::ptrdiff_t>(i));
  if (keys.empty()) d.scene.animation.reset();  // no keys: a plain (version 1) scene again
  return okStatus();
}

Status setEasing(Document& d, const Args& a) {
  SF_TRY(a.only({"index", "easing"}));
  SF_ASSIGN(std::size_t i, a.index("index", keyCount(d)));  // fails when there are no keys
  auto& keys = d.scene.animation->keys;
  SF_ASSIGN(std::string name, a.text("easing"));
  const auto e = io::easingFromName(name);
  if (!e) {
    std::vector<std::string> names;
    for (auto x : {io::Easing::Linear, io::Easing::Smooth, io::Easing::EaseIn, io::Easing::EaseOut})
      names.emplace_back(io::easingName(x));
    return a.error("easing", "unknown easing \"" + name + "\"" + didYouMean(name, names) +
                                 "; linear, smooth, ease-in or ease-out");
  }
  keys[i].easing = *e;
  return okStatus();
}

}  // namespace

const std::vector<ActionHandler>& keyframeActionHandlers() {
  static const std::vector<ActionHandler> h{
      {"add_key", addKey}, {"move_key", moveKey}, {"delete_key", deleteKey}, {"set_easing", setEasing}};
  return h;
}

}  // namespace sf::studio::detail
