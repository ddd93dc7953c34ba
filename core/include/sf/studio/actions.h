// Every edit the studio makes is an Action (issue 14): a type and its JSON arguments, applied to
// a Document as a pure function. The undo history is a list of them, the autosave writes them, a
// recorded script replays the UI steps that produced them. Picking (a click → the 3D point under
// it) needs the renderer, so the UI resolves a click first and records the resolved action.
//
// Types and arguments (every argument checked; an error names the action and the field):
//   "set_param"      {"key": "focus.d1", "value": 0.4}    a style parameter (Scene mode) or a
//                                                         compose parameter (Image mode), by table
//   "reset_param"    {"key": ...}                         back to the style's value (removes the override)
//   "set_style"      {"name": "blueprint"}                 built-in name or style file (Scene)
//   "set_focus"      {"focus": <scene-file focus JSON>}    model and point (Scene)
//   "set_camera"     {"camera": <scene-file camera JSON>}  orbit, pan, zoom, frame-all (Scene)
//   "set_time"       {"time": 1.5}                         the playhead (not undoable: see History):
//                                                         the pull's time, or a video's in Image mode
//   "add_key"        {"time": t}                           a keyframe of the current focus, camera
//                                                         and overridden parameters at t (replaces
//                                                         a key at the same time); optional
//                    "focus", "camera", "set"              values in their place (the studio gives
//                                                         what it shows between keys)
//   "move_key"       {"index": i, "time": t}               keeps the keys sorted
//   "delete_key"     {"index": i}
//   "set_easing"     {"index": i, "easing": "smooth"}
//   "set_mode"       {"mode": "image"}
//   "open_image"     {"path": ...}                         Image mode's input (absolute path);
//                                                         switches to Image mode, playhead at 0
//   "add_importance" {"source": "radial:0.5,0.5,0.9,0.5"}  "remove_importance" {"index": i}
//   "set_importance_options" {"combine": "min", "refine": "cbf", "centre_prior": 0.3}  (any of them)
//   "add_stroke"     {"points": [[x,y],...], "radius_px": r, "style": i}   "remove_stroke" {"index": i}
//   "add_style"      {"name": "quantize", "at": i}         "remove_style" {"index": i}
//   "move_style"     {"from": i, "to": j}                  "set_level" {"index": i, "value": E}
//   "set_levels"     {"levels": [...]}                     ([] = evenly spaced)
// Styles and what refers to them: a stroke keeps its style through add/move/remove_style (a
// removed style's strokes go with it); explicit levels stay by position (E_0 > E_1 > ...), a new
// style's level is put midway between its neighbours' (when there is no room between them, the
// levels go back to evenly spaced), a removed style's level is dropped.
// Opening a scene or model replaces the whole document (History::reset), not an Action.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sf/base/result.h"
#include "sf/studio/document.h"

namespace sf::studio {

struct Action {
  std::string type;
  nlohmann::json args = nlohmann::json::object();
  bool operator==(const Action&) const = default;
};

nlohmann::json actionToJson(const Action& a);  // {"type": ..., "args": {...}}
Result<Action> actionFromJson(const nlohmann::json& j, const std::string& where);

// The document after `a`; `d` is unchanged. Errors name the action and the field:
// "set_param: focus.d1: value 7 is out of range [0, 2]", "move_key: index: 3 is outside 0 … 1".
Result<Document> applyAction(const Document& d, const Action& a);

// The action types, for docs and "did you mean".
const std::vector<std::string>& actionTypes();

}  // namespace sf::studio
