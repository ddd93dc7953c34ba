// The autosaved session (issue 14; beyond the papers): History::toJson written atomically
// (temp file + rename) when it changed, restored on the next start, a damaged file kept aside
// as session.json.damaged.
#include "sf/studio/autosave.h"

#include <cstdlib>
#include <system_error>

#include "sf/base/atomic_file.h"
#include "sf/base/json_input.h"

namespace sf::studio {
namespace fs = std::filesystem;

fs::path defaultSessionDir() {
  if (const char* s = std::getenv("STYLEFOCUS_STUDIO_STATE"); s && *s) return s;
  if (const char* x = std::getenv("XDG_STATE_HOME"); x && *x) return fs::path(x) / "stylefocus-studio";
  const char* home = std::getenv("HOME");
  return fs::path(home && *home ? home : ".") / ".local" / "state" / "stylefocus-studio";
}

Autosave::Autosave(fs::path dir) : dir_(std::move(dir)) {}

fs::path Autosave::sessionFile() const { return dir_ / "session.json"; }

Status Autosave::save(const History& h) {
  std::string text = h.toJson().dump() + "\n";
  if (text == lastText_) return okStatus();  // unchanged: not written again
  SF_TRY(writeFileAtomic(sessionFile(), text));
  lastText_ = std::move(text);
  return okStatus();
}

Result<std::optional<History>> Autosave::restore() {
  const fs::path file = sessionFile();
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::optional<History>{};
  SF_ASSIGN(std::string text, readFileText(file));
  auto j = parseJsonText(text, file.string());
  std::optional<Error> damage;
  if (!j.ok()) {
    damage = j.error();
  } else if (auto h = History::fromJson(*j, file.string()); !h.ok()) {
    damage = h.error();
  } else {
    lastText_ = h->toJson().dump() + "\n";
    return std::optional<History>(std::move(*h));
  }
  fs::path kept = file;
  kept += ".damaged";
  fs::rename(file, kept, ec);
  return Error{"damaged session (" + damage->message + "); " +
               (ec ? "it could not be moved aside: " + ec.message() : "kept as " + kept.string())};
}

Status Autosave::clear() {
  std::error_code ec;
  fs::remove(sessionFile(), ec);
  lastText_.clear();
  if (ec) return Error::at(sessionFile().string(), "could not remove the session: " + ec.message());
  return okStatus();
}

}  // namespace sf::studio
