// The values a key added at the playhead keeps (sf/studio/key_at_playhead.h).
#include "sf/studio/key_at_playhead.h"

#include "sf/io/focus_json.h"
#include "sf/style/style.h"
#include "sf/studio/view.h"

namespace sf::studio {
using nlohmann::json;

json addKeyArgs(const Document& d, const frame::RenderSetup& shown, const scene::Scene& s) {
  json args = {{"time", d.time}};
  if (!d.scene.animation) return args;
  bool focusKeyed = false, cameraKeyed = false;
  json params = json::object();
  for (const auto& k : d.scene.animation->keys) {
    focusKeyed = focusKeyed || k.focus.has_value();
    cameraKeyed = cameraKeyed || k.camera.has_value();
    for (auto it = k.set.begin(); it != k.set.end(); ++it) params[it.key()] = true;
  }
  if (focusKeyed) {
    focus::Focus f = shown.focus;
    if (f.model == focus::FocusModel::Segmentation) {
      // Between two segmentation keys the frame's values are a cross-fade no pattern list holds:
      // each component by its name, with its value.
      auto own = focus::makeFocusFrame(f, s, shown.camera, shown.width, shown.height);
      if (own.ok() && own->componentFocus != shown.focusFrame.componentFocus &&
          shown.focusFrame.componentFocus.size() == s.components.size()) {
        f.segments.clear();
        for (std::size_t i = 0; i < s.components.size(); ++i)
          f.segments.push_back({s.components[i].name, shown.focusFrame.componentFocus[i]});
      }
    }
    args["focus"] = io::focusToJson(f);
  }
  if (cameraKeyed) args["camera"] = cameraJson(shown.camera);
  if (!params.empty()) {
    const auto& table = style::styleParams();
    json set = json::object();
    for (auto it = params.begin(); it != params.end(); ++it)
      if (const auto* e = table.find(it.key())) set[it.key()] = table.get(shown.style, *e);
    args["set"] = set;
  }
  return args;
}

}  // namespace sf::studio
