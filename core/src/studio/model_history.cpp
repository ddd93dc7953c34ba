// Undo and redo (issue 14; beyond the papers): the initial document, the actions since and a
// cursor. A checkpoint is kept every kCheckpointEvery steps, so any state is at most that many
// replays away (a 500-step history: 0.3 ms an undo on average, 6 ms at worst on a loaded 2-core
// machine; well inside a frame, not 500 replays). The playhead
// (set_time) is no step: it keeps its place through undo and redo.
#include "sf/studio/history.h"

#include <algorithm>

#include "sf/base/check.h"

namespace sf::studio {
using nlohmann::json;

namespace {
constexpr std::size_t kCheckpointEvery = 8;
constexpr const char* kFormat = "stylefocus-studio-history";
}  // namespace

History::History(Document initial) : initial_(initial), current_(initial), checkpoints_{std::move(initial)} {}

Document History::docAt(std::size_t steps) const {
  SF_CHECK(steps <= actions_.size());
  const std::size_t k = steps / kCheckpointEvery;
  SF_CHECK(k < checkpoints_.size());
  Document d = checkpoints_[k];
  for (std::size_t i = k * kCheckpointEvery; i < steps; ++i) {
    auto next = applyAction(d, actions_[i]);
    SF_CHECK(next.ok());  // every recorded step applied once, and actions are pure
    d = std::move(*next);
  }
  d.time = current_.time;
  d.path = current_.path;
  return d;
}

void History::dropRedo() {
  actions_.resize(cursor_);
  mergeFloor_ = std::min(mergeFloor_, cursor_);
  mergeKeys_.resize(cursor_);
  if (stepText_.size() > cursor_) stepText_.resize(cursor_);
  checkpoints_.resize(cursor_ / kCheckpointEvery + 1);
  if (savedAt_ > static_cast<long>(cursor_)) savedAt_ = -1;  // the saved state is gone
}

Status History::apply(const Action& a, const std::string& mergeKey) {
  if (a.type == "set_time") {
    SF_ASSIGN(current_, applyAction(current_, a));
    return okStatus();
  }
  const bool merge = !mergeKey.empty() && cursor_ > mergeFloor_ && mergeKeys_[cursor_ - 1] == mergeKey;
  // A merged step replaces the last: applied to the state before it, as a replay would.
  Document base = merge ? (mergeBase_ ? *mergeBase_ : docAt(cursor_ - 1)) : current_;
  base.time = current_.time;
  SF_ASSIGN(Document next, applyAction(base, a));
  dropRedo();
  if (mergeKey.empty()) mergeBase_.reset();
  else mergeBase_ = std::move(base);
  if (merge) {
    actions_[cursor_ - 1] = a;
    if (stepText_.size() >= cursor_) stepText_.resize(cursor_ - 1);
    if (savedAt_ == static_cast<long>(cursor_)) savedAt_ = -1;
    if (cursor_ % kCheckpointEvery == 0) checkpoints_.back() = next;
  } else {
    actions_.push_back(a);
    mergeKeys_.push_back(mergeKey);
    ++cursor_;
    if (cursor_ % kCheckpointEvery == 0) checkpoints_.push_back(next);
  }
  current_ = std::move(next);
  return okStatus();
}

bool History::undo() {
  if (!canUndo()) return false;
  mergeBase_.reset();
  current_ = docAt(--cursor_);
  return true;
}

bool History::redo() {
  if (!canRedo()) return false;
  mergeBase_.reset();
  auto next = applyAction(current_, actions_[cursor_]);
  SF_CHECK(next.ok());
  current_ = std::move(*next);
  ++cursor_;
  return true;
}

void History::reset(Document initial) { *this = History(std::move(initial)); }

void History::markSaved(const std::filesystem::path& path) {
  savedAt_ = static_cast<long>(cursor_);
  if (!path.empty()) current_.path = path;
}
bool History::dirty() const { return savedAt_ != static_cast<long>(cursor_); }

json History::toJson() const {
  json steps = json::array();
  for (std::size_t i = 0; i < actions_.size(); ++i)
    steps.push_back({{"action", actionToJson(actions_[i])}, {"merge_key", mergeKeys_[i]}});
  return {{"format", kFormat},
          {"version", 1},
          {"initial", documentToJson(initial_)},
          {"steps", steps},
          {"cursor", cursor_},
          {"saved_at", savedAt_},
          {"path", current_.path.string()},
          {"time", current_.time}};
}

std::string History::toJsonText() const {
  // The keys in nlohmann's order (sorted), no spaces: what dump() writes.
  if (initialText_.empty()) initialText_ = documentToJson(initial_).dump();
  for (std::size_t i = stepText_.size(); i < actions_.size(); ++i)
    stepText_.push_back(json{{"action", actionToJson(actions_[i])}, {"merge_key", mergeKeys_[i]}}.dump());
  std::size_t size = initialText_.size() + 160;
  for (const auto& t : stepText_) size += t.size() + 1;
  std::string out;
  out.reserve(size);
  out += "{\"cursor\":" + json(cursor_).dump() + ",\"format\":" + json(kFormat).dump() + ",\"initial\":";
  out += initialText_;
  out += ",\"path\":" + json(current_.path.string()).dump();
  out += ",\"saved_at\":" + json(savedAt_).dump() + ",\"steps\":[";
  for (std::size_t i = 0; i < stepText_.size(); ++i) {
    if (i) out += ',';
    out += stepText_[i];
  }
  out += "],\"time\":" + json(current_.time).dump() + ",\"version\":1}";
  return out;
}

Result<History> History::fromJson(const json& j, const std::string& where) {
  if (!j.is_object() || j.value("format", json()) != kFormat)
    return Error::at(where, std::string("not a studio history (\"format\": \"") + kFormat + "\" is missing)");
  if (j.value("version", json()) != 1) return Error::at(where, "\"version\" must be 1");
  for (const char* k : {"initial", "steps", "cursor", "saved_at", "time"})
    if (!j.contains(k)) return Error::at(where, std::string("missing \"") + k + "\"");
  SF_ASSIGN(Document initial, documentFromJson(j["initial"], where + ": initial"));
  History h(std::move(initial));
  const json& steps = j["steps"];
  if (!steps.is_array()) return Error::at(where, "\"steps\" must be a list");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string at = where + ": steps[" + std::to_string(i) + "]";
    const json& s = steps[i];
    if (!s.is_object() || !s.contains("action") || !s.value("merge_key", json()).is_string())
      return Error::at(at, "a step is {\"action\": {...}, \"merge_key\": \"...\"}");
    SF_ASSIGN(Action a, actionFromJson(s["action"], at));
    auto next = applyAction(h.current_, a);
    if (!next.ok()) return Error::at(at, next.error().message);
    h.current_ = std::move(*next);
    h.actions_.push_back(std::move(a));
    h.mergeKeys_.push_back(s["merge_key"].get<std::string>());
    if (h.actions_.size() % kCheckpointEvery == 0) h.checkpoints_.push_back(h.current_);
  }
  const json& c = j["cursor"];
  if (!c.is_number_unsigned() && !(c.is_number_integer() && c >= 0)) return Error::at(where, "\"cursor\" must be a whole number");
  if (!(c <= h.actions_.size())) return Error::at(where, "\"cursor\" is past the last step");
  const json& saved = j["saved_at"];
  if (!saved.is_number_integer() || !(saved >= -1) || !(saved <= h.actions_.size()))
    return Error::at(where, "\"saved_at\" must be -1 or a step number");
  const json& t = j["time"];
  if (!t.is_number() || !(t.get<double>() >= 0 && t.get<double>() <= 1e9))
    return Error::at(where, "\"time\" must be a number of seconds");
  h.cursor_ = c.get<std::size_t>();
  h.savedAt_ = saved.get<long>();
  h.current_.time = t.get<double>();
  // Where it was last saved (histories written before "save as" kept it have none: the initial's).
  if (j.contains("path")) {
    if (!j["path"].is_string()) return Error::at(where, "\"path\" must be a path (a string)");
    h.current_.path = j["path"].get<std::string>();
  }
  h.current_ = h.docAt(h.cursor_);
  h.mergeFloor_ = h.cursor_;
  return h;
}

}  // namespace sf::studio
