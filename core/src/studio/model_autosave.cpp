// The autosaved session (issue 14; beyond the papers): History::toJson written atomically
// (temp file + rename) when it changed, on a thread of its own, the newest session only;
// restored on the next start, a damaged file kept aside as session.json.damaged.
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

Autosave::~Autosave() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  if (writer_.joinable()) writer_.join();
}

fs::path Autosave::sessionFile() const { return dir_ / "session.json"; }

Status Autosave::takeError() {
  std::lock_guard lock(mutex_);
  return takeErrorLocked();
}

Status Autosave::takeErrorLocked() {
  if (!error_) return okStatus();
  Error e = std::move(*error_);
  error_.reset();
  return e;
}

Status Autosave::save(const History& h) {
  std::string text = h.toJsonText() + "\n";
  std::lock_guard lock(mutex_);
  Status earlier = takeErrorLocked();
  if (text == lastText_) return earlier;  // unchanged: not written again
  lastText_ = text;
  pending_ = std::move(text);  // replaces one still waiting: only the newest is written
  if (!writer_.joinable()) writer_ = std::thread([this] { writeLoop(); });
  wake_.notify_one();
  return earlier;
}

void Autosave::writeLoop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return pending_ || stop_; });
    if (!pending_) return;  // stopped with nothing left
    std::string text = std::move(*pending_);
    pending_.reset();
    writing_ = true;
    lock.unlock();
    Status st = writeFileAtomic(sessionFile(), text);
    lock.lock();
    writing_ = false;
    if (!st.ok()) {
      error_ = st.error();
      lastText_.clear();  // the file does not hold it: the next save writes again
    }
    done_.notify_all();
  }
}

bool Autosave::idle() const {
  std::lock_guard lock(mutex_);
  return !pending_ && !writing_;
}

Status Autosave::flush() {
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return !pending_ && !writing_; });
  return takeErrorLocked();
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
    std::string held = h->toJsonText() + "\n";  // counts as written
    std::lock_guard lock(mutex_);
    lastText_ = std::move(held);
    return std::optional<History>(std::move(*h));
  }
  fs::path kept = file;
  kept += ".damaged";
  fs::rename(file, kept, ec);
  return Error{"damaged session (" + damage->message + "); " +
               (ec ? "it could not be moved aside: " + ec.message() : "kept as " + kept.string())};
}

Status Autosave::clear() {
  std::unique_lock lock(mutex_);
  pending_.reset();
  done_.wait(lock, [&] { return !writing_; });  // a write on its way would bring the file back
  error_.reset();
  std::error_code ec;
  fs::remove(sessionFile(), ec);
  lastText_.clear();
  if (ec) return Error::at(sessionFile().string(), "could not remove the session: " + ec.message());
  return okStatus();
}

}  // namespace sf::studio
