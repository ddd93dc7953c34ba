// Edits at the playhead shown before they are keyed (sf/studio/unkeyed_edits.h).
#include "sf/studio/unkeyed_edits.h"

#include <algorithm>

#include "sf/frame/frame_setup.h"
#include "sf/style/style.h"

namespace sf::studio {

namespace {
bool hasKeys(const Document& d) { return d.scene.animation && !d.scene.animation->keys.empty(); }
}  // namespace

void UnkeyedEdits::note(const Action& a, const Document& after) {
  if (!hasKeys(after)) {
    clear();
    return;
  }
  if (a.type == "set_focus") focus = true;
  else if (a.type == "set_camera") camera = true;
  else if ((a.type == "set_param" || a.type == "reset_param") && a.args.contains("key") && a.args["key"].is_string())
    params.insert(a.args["key"].get<std::string>());
  else if (a.type == "set_time" || a.type == "add_key" || a.type == "move_key" || a.type == "delete_key" ||
           a.type == "set_mode" || a.type == "open_image")
    clear();
}

Document withUnkeyedEdits(const Document& d, const UnkeyedEdits& e, double t) {
  if (e.empty() || !hasKeys(d)) return d;
  Document out = d;
  io::Keyframe k;
  k.time = t;
  if (e.focus) k.focus = d.scene.focus;
  if (e.camera && !d.scene.camera.automatic) {
    const auto& c = d.scene.camera.camera;
    k.camera = io::CameraKey{c.eye, c.target, c.up, c.fovYDeg};
  }
  if (!e.params.empty()) {
    // The parameter's value in the document's style as it stands (a reset one: the style's own).
    auto st = frame::resolveStyle(d.scene, {});
    const auto& table = style::styleParams();
    for (const auto& key : e.params) {
      if (d.scene.styleOverrides.contains(key)) k.set[key] = d.scene.styleOverrides[key];
      else if (const auto* entry = table.find(key); entry && st.ok()) k.set[key] = table.get(*st, *entry);
    }
  }
  auto& keys = out.scene.animation->keys;
  if (const auto i = out.scene.animation->keyAt(t)) {
    io::Keyframe* at = &keys[*i];
    // A key at the playhead already: the edits replace its tracks' values there.
    if (k.focus) at->focus = k.focus;
    if (k.camera) at->camera = k.camera;
    for (auto it = k.set.begin(); it != k.set.end(); ++it) at->set[it.key()] = it.value();
  } else {
    keys.insert(std::upper_bound(keys.begin(), keys.end(), t, [](double x, const io::Keyframe& y) { return x < y.time; }), k);
  }
  return out;
}

}  // namespace sf::studio
