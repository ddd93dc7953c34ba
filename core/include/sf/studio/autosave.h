// The session autosaved (issue 14): after each edit the whole History (sf/studio/history.h) is
// written atomically to a session folder, so a crash or a SIGKILL loses nothing; the next start
// restores it, the undo history's current state included. A clean quit removes it.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

#include "sf/base/result.h"
#include "sf/studio/history.h"

namespace sf::studio {

// $STYLEFOCUS_STUDIO_STATE, else $XDG_STATE_HOME/stylefocus-studio, else
// ~/.local/state/stylefocus-studio.
std::filesystem::path defaultSessionDir();

class Autosave {
 public:
  explicit Autosave(std::filesystem::path dir = defaultSessionDir());
  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path sessionFile() const;  // dir/session.json

  // Writes the history when it changed since the last write (temp file + rename: the file on disk
  // is always a complete session). Errors name the file.
  Status save(const History& h);
  // The session a previous run left (crashed or killed), if any. A damaged file is an error
  // naming it (the caller reports it and starts fresh; the file is kept, renamed *.damaged).
  Result<std::optional<History>> restore();
  // A clean quit: the session file is removed.
  Status clear();

 private:
  std::filesystem::path dir_;
  std::string lastText_;  // what the file holds, as this object last wrote or read it
};

}  // namespace sf::studio
