// The session autosaved (issue 14): after each edit the whole History (sf/studio/history.h) is
// written atomically to a session folder, so a crash or a SIGKILL loses nothing; the next start
// restores it, the undo history's current state included. A clean quit removes it.
//
// The caller (the UI thread) only serialises the history; the file is written on the autosave's
// own thread, so no edit waits on the disk (a slow or network home folder, ext4's flush on a
// rename over the old file). Writes coalesce: while one is on its way, a newer session replaces
// any that waits, and only the newest is written. A SIGKILL loses at most the edits of the write
// in flight; the file on disk is always a complete session (temp file + rename).
#pragma once

#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "sf/base/result.h"
#include "sf/studio/history.h"

namespace sf::studio {

// $STYLEFOCUS_STUDIO_STATE, else $XDG_STATE_HOME/stylefocus-studio, else
// ~/.local/state/stylefocus-studio.
std::filesystem::path defaultSessionDir();

class Autosave {
 public:
  explicit Autosave(std::filesystem::path dir = defaultSessionDir());
  ~Autosave();  // writes what waits, then stops
  Autosave(const Autosave&) = delete;
  Autosave& operator=(const Autosave&) = delete;
  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path sessionFile() const;  // dir/session.json

  // Hands the history to the writer when it changed since the last one handed over; returns at
  // once. The error is that of an earlier write that failed (naming the file), if one did.
  Status save(const History& h);
  // Nothing waits to be written and no write is on its way.
  bool idle() const;
  // Waits until all that save() was given is on disk; the error of a write since the last report.
  Status flush();
  // The error of a write since the last report, without waiting (a UI polls it every frame).
  Status takeError();
  // The session a previous run left (crashed or killed), if any; called before the first save().
  // A damaged file is an error naming it (the caller reports it and starts fresh; the file is
  // kept, renamed *.damaged).
  Result<std::optional<History>> restore();
  // A clean quit: what waits is dropped and the session file is removed.
  Status clear();

 private:
  void writeLoop();
  Status takeErrorLocked();  // with mutex_ held

  std::filesystem::path dir_;
  std::string lastText_;  // what the file holds once the writer is done (the caller's side)

  mutable std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::optional<std::string> pending_;  // the newest session not yet being written
  bool writing_ = false, stop_ = false;
  std::optional<Error> error_;  // of a write, until reported
  std::thread writer_;          // started by the first save()
};

}  // namespace sf::studio
