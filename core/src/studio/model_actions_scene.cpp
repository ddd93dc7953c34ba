// The actions that edit the scene and the view (issue 14; Cole et al. 2006 §3.1 for what focus
// and style mean): parameters (a style's in Scene mode, a compose style's in Image mode), the
// style, the focus, the camera, the playhead and the mode.
#include "model_action_handlers.h"


namespace sf::studio::detail {
using nlohmann::json;

namespace {

Status setParam(Document& d, const Args& a) {
  SF_TRY(a.only({"key", "value"}));
  SF_ASSIGN(std::string key, a.text("key"));
  SF_ASSIGN(const json* value, a.need("value"));
  auto v = d.mode == Mode::Scene ? checkedStyleValue(key, *value) : checkedComposeValue(key, *value);
  if (!v.ok()) return Error{a.what() + ": " + v.error().message};
  (d.mode == Mode::Scene ? d.scene.styleOverrides : d.image.set)[key] = *v;
  return okStatus();
}

// Back to the style's own value: the override goes. The key must still be a parameter's.
Status resetParam(Document& d, const Args& a) {
  SF_TRY(a.only({"key"}));
  SF_ASSIGN(std::string key, a.text("key"));
  if (Status st = knownParamKey(d.mode, key); !st.ok()) return Error{a.what() + ": " + st.error().message};
  (d.mode == Mode::Scene ? d.scene.styleOverrides : d.image.set).erase(key);
  return okStatus();
}

Status setStyle(Document& d, const Args& a) {
  SF_TRY(a.only({"name"}));
  SF_ASSIGN(std::string name, a.text("name"));
  if (Status st = checkSceneStyle(name); !st.ok()) return a.error("name", st.error().message);
  d.scene.style = name;
  return okStatus();
}

Status setFocus(Document& d, const Args& a) {
  SF_TRY(a.only({"focus"}));
  SF_ASSIGN(const json* f, a.need("focus"));
  SF_ASSIGN(io::SceneFile s, parseSceneFields({{"focus", *f}}, a.what()));
  d.scene.focus = s.focus;
  return okStatus();
}

Status setCamera(Document& d, const Args& a) {
  SF_TRY(a.only({"camera"}));
  SF_ASSIGN(const json* c, a.need("camera"));
  SF_ASSIGN(io::SceneFile s, parseSceneFields({{"camera", *c}}, a.what()));
  d.scene.camera = s.camera;
  return okStatus();
}

Status setTime(Document& d, const Args& a) {
  SF_TRY(a.only({"time"}));
  SF_ASSIGN(d.time, a.number("time", 0, 1e9));
  return okStatus();
}

Status setMode(Document& d, const Args& a) {
  SF_TRY(a.only({"mode"}));
  SF_ASSIGN(std::string mode, a.text("mode"));
  if (mode != "scene" && mode != "image") {
    return a.error("mode", "\"" + mode + "\" is not scene or image" + didYouMean(mode, {"scene", "image"}));
  }
  const Mode m = mode == "image" ? Mode::Image : Mode::Scene;
  // The document's file is a scene file or a composition, the mode's own: after a switch, a save
  // asks where (so a scene is never written over the composition it came from, or back).
  if (m != d.mode) d.path.clear();
  d.mode = m;
  return okStatus();
}

}  // namespace

const std::vector<ActionHandler>& sceneActionHandlers() {
  static const std::vector<ActionHandler> h{
      {"set_param", setParam},   {"reset_param", resetParam}, {"set_style", setStyle}, {"set_focus", setFocus},
      {"set_camera", setCamera}, {"set_time", setTime},       {"set_mode", setMode}};
  return h;
}

}  // namespace sf::studio::detail
