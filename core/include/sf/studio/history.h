// Undo and redo for every edit (issue 14): the document at the start plus the actions applied
// since, and a cursor. A slider drag is one step: an action with the same non-empty merge key as
// the step before it replaces that step. The playhead (set_time) moves without a step.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sf/base/result.h"
#include "sf/studio/actions.h"
#include "sf/studio/document.h"

namespace sf::studio {

class History {
 public:
  explicit History(Document initial = {});

  const Document& current() const { return current_; }
  // Applies `a` and records it (dropping any redo steps). `mergeKey`: a gesture's id (e.g.
  // "drag:focus.d1#3"); the same key as the last step's replaces it. Errors leave all unchanged.
  Status apply(const Action& a, const std::string& mergeKey = {});
  bool canUndo() const { return cursor_ > 0; }
  bool canRedo() const { return cursor_ < actions_.size(); }
  bool undo();
  bool redo();
  // A new document (opened file): the history starts again from it.
  void reset(Document initial);

  std::size_t cursor() const { return cursor_; }     // steps applied
  std::size_t size() const { return actions_.size(); }  // steps recorded (cursor..size: redo)
  const std::vector<Action>& steps() const { return actions_; }

  // Saved state (the unsaved-changes prompt): dirty when the current state is not the one last
  // marked saved. Saved to `path` (a "save as"), the document's path becomes it: like the
  // playhead, no step, kept through undo and redo and in the JSON.
  void markSaved(const std::filesystem::path& path = {});
  bool dirty() const;

  // The whole history (initial document, steps, cursor, saved mark) for the autosave.
  nlohmann::json toJson() const;
  // toJson().dump(), byte for byte, from each step's text kept since it was first written: an
  // edit serialises its own step, not the whole history (a day's session has thousands).
  std::string toJsonText() const;
  static Result<History> fromJson(const nlohmann::json& j, const std::string& where);

 private:  // (the implementation's to choose)
  // The document after `steps` steps (the playhead aside): the nearest checkpoint, then replay.
  Document docAt(std::size_t steps) const;
  void dropRedo();

  Document initial_, current_;
  std::vector<Action> actions_;
  std::vector<std::string> mergeKeys_;
  // checkpoints_[k]: the document after k * kCheckpointEvery steps, for every such k <= size().
  std::vector<Document> checkpoints_;
  // The document before the last step while a gesture (a merge key) goes on: a drag's events
  // replace that step without a replay each.
  std::optional<Document> mergeBase_;
  std::size_t cursor_ = 0;
  // Steps up to here came from an earlier run (fromJson): a new edit never merges into them, as
  // this run's drags number their gestures from 1 again ("orbitmouse#1" would join the restored
  // last step of an earlier run's first drag).
  std::size_t mergeFloor_ = 0;
  long savedAt_ = 0;  // cursor at the last save (-1: none)
  // toJsonText's: the initial document's text, and each step's while it stands (a merge replaces
  // the last step, dropping the redo steps drops theirs).
  mutable std::string initialText_;
  mutable std::vector<std::string> stepText_;
};

}  // namespace sf::studio
