// Scripted studio sessions (issue 14): `stylefocus-studio --record FILE` writes the UI steps a
// person makes, `--script FILE` replays them (tests, demos), `--screenshot FILE` saves the window
// after. A script is JSON lines, one step each, in window pixels where a step has a position:
//   {"step": "open", "path": "scene.json"}            (relative to the script's folder)
//   {"step": "open", "path": "b.obj", "ask": true}    as the UI opens: unsaved changes ask first
//   {"step": "answer_unsaved", "choice": "cancel"}    the prompt's answer: save, save_as, discard, cancel
//   {"step": "click", "x": 640, "y": 360, "shift": false}   viewport click: focal point / plane / image point
//   {"step": "drag_param", "key": "focus.d1", "to": 0.6, "frames": 10}   a slider dragged over N frames
//   {"step": "action", "action": {<sf/studio/actions.h>}}  any edit, directly
//   {"step": "orbit", "dx": 40, "dy": 0}  "pan" {...}  "zoom" {"amount": 1.2}  "frame_all" {}
//       (orbit and pan: one mouse drag's steps carry its "gesture": N, and replay as one undo
//       step, as the drag was one; without it, consecutive steps of one kind are one drag)
//   {"step": "predicted_gaze", "on": true}   View > Predicted gaze (a saliency model's density)
//   {"step": "undo"}  {"step": "redo"}
//   {"step": "save", "path": "out.json"}   {"step": "export", "path": "out.png"}
//   {"step": "wait_frames", "count": 5}    {"step": "wait_idle"}   (the newest frame rendered)
//   {"step": "screenshot", "path": "step1.png"}
//   {"step": "quit"}
// Lines starting with '#' and blank lines are comments. Errors name the file, line and field.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sf/base/result.h"

namespace sf::studio {

struct ScriptStep {
  std::string step;                               // one of scriptStepNames()
  nlohmann::json args = nlohmann::json::object(); // the rest of the line's object
  int line = 0;                                   // in the file
};

const std::vector<std::string>& scriptStepNames();

// The unsaved-changes prompt's answers (the studio asks before a quit or an open would drop
// unsaved edits): save to the document's file, save as (the file dialog), discard them, cancel.
enum class UnsavedChoice { Save, SaveAs, Discard, Cancel };
// "save", "save_as", "discard", "cancel"; anything else is an error listing them.
Result<UnsavedChoice> parseUnsavedChoice(const std::string& name);

Result<std::vector<ScriptStep>> parseScript(const std::string& text, const std::string& where);
Result<std::vector<ScriptStep>> loadScript(const std::filesystem::path& path);
// The undo step each step joins when replayed (History::apply's merge key): a mouse drag is
// one undo step in the UI, so its orbit or pan steps share a key — the kind and the recorded
// "gesture", or, for steps written without one, the run of consecutive steps of that kind.
// Every other step gets "" (a step of its own; drag_param merges its frames itself).
std::vector<std::string> replayMergeKeys(const std::vector<ScriptStep>& steps);
// The merge key of one mouse drag's camera steps (kind "orbit" or "pan", the drag's number), the
// same in the UI and in a replay of its recording, so that both histories are equal.
std::string cameraDragKey(const std::string& kind, long gesture);

// One line of a recording (no newline).
std::string scriptLine(const ScriptStep& s);

// Appends steps to a recording as they happen, flushed per line (a killed studio keeps them).
class ScriptRecorder {
 public:
  static Result<ScriptRecorder> open(const std::filesystem::path& path);
  Status record(const ScriptStep& s);
 private:
  std::filesystem::path path_;
};

}  // namespace sf::studio
