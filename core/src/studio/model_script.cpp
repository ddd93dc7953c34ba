// Scripted studio sessions (issue 14; beyond the papers): JSON lines read with their line
// numbers and each step's fields checked (required, typed, no unknown ones), written back one
// line per step, and recorded with a flush per line so that a killed studio keeps its steps.
#include "sf/studio/script.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "model_checks.h"
#include "sf/base/atomic_file.h"
#include "sf/base/json_input.h"
#include "sf/base/params.h"
#include "sf/base/strings.h"
#include "sf/studio/actions.h"

namespace sf::studio {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

enum class Kind { Number, Positive, Count, Bool, Text, Object };
struct Field {
  const char* name;
  Kind kind;
  bool required;
};
struct StepSpec {
  const char* step;
  std::vector<Field> fields;
};

const std::vector<StepSpec>& stepSpecs() {
  static const std::vector<StepSpec> specs{
      {"open", {{"path", Kind::Text, true}, {"ask", Kind::Bool, false}}},
      {"answer_unsaved", {{"choice", Kind::Text, true}}},
      {"click", {{"x", Kind::Number, true}, {"y", Kind::Number, true}, {"shift", Kind::Bool, false}}},
      {"drag_param", {{"key", Kind::Text, true}, {"to", Kind::Number, true}, {"frames", Kind::Count, false}}},
      {"action", {{"action", Kind::Object, true}}},
      {"orbit", {{"dx", Kind::Number, true}, {"dy", Kind::Number, true}, {"gesture", Kind::Count, false}}},
      {"pan", {{"dx", Kind::Number, true}, {"dy", Kind::Number, true}, {"gesture", Kind::Count, false}}},
      {"zoom", {{"amount", Kind::Positive, true}}},
      {"frame_all", {}},
      {"predicted_gaze", {{"on", Kind::Bool, true}}},
      {"undo", {}},
      {"redo", {}},
      {"save", {{"path", Kind::Text, true}}},
      {"export", {{"path", Kind::Text, true}}},
      {"wait_frames", {{"count", Kind::Count, true}}},
      {"wait_idle", {}},
      {"screenshot", {{"path", Kind::Text, true}}},
      {"quit", {}},
  };
  return specs;
}

Status checkField(const detail::Args& a, const Field& f, const json& v) {
  const auto finite = v.is_number() && std::isfinite(v.get<double>());
  switch (f.kind) {
    case Kind::Number:
      if (!finite) return a.error(f.name, "expected a finite number, got " + sf::detail::shortDump(v));
      break;
    case Kind::Positive:
      if (!finite || !(v.get<double>() > 0)) return a.error(f.name, "expected a number above 0, got " + sf::detail::shortDump(v));
      break;
    case Kind::Count:
      if (!v.is_number_integer() || !(v >= 0) || !(v <= 1000000))
        return a.error(f.name, "expected a whole number in 0 … 1000000, got " + sf::detail::shortDump(v));
      break;
    case Kind::Bool:
      if (!v.is_boolean()) return a.error(f.name, "expected true or false, got " + sf::detail::shortDump(v));
      break;
    case Kind::Text:
      if (!v.is_string() || v.get<std::string>().empty())
        return a.error(f.name, "expected a non-empty string, got " + sf::detail::shortDump(v));
      break;
    case Kind::Object:
      if (!v.is_object()) return a.error(f.name, "expected an object, got " + sf::detail::shortDump(v));
      break;
  }
  return okStatus();
}

Status checkStep(const ScriptStep& s) {
  const auto& specs = stepSpecs();
  const auto spec = std::find_if(specs.begin(), specs.end(), [&](const StepSpec& x) { return s.step == x.step; });
  if (spec == specs.end()) {
    return Error{"unknown step \"" + s.step + "\"" + detail::didYouMean(s.step, scriptStepNames())};
  }
  const detail::Args a(s.step, s.args);
  std::vector<std::string> names;
  for (const auto& f : spec->fields) names.emplace_back(f.name);
  SF_TRY(a.only(names));
  for (const auto& f : spec->fields) {
    if (!a.has(f.name)) {
      if (f.required) return Error{s.step + ": missing \"" + f.name + "\""};
      continue;
    }
    SF_TRY(checkField(a, f, s.args[f.name]));
  }
  if (s.step == "answer_unsaved") {
    if (auto c = parseUnsavedChoice(s.args["choice"].get<std::string>()); !c.ok()) return a.error("choice", c.error().message);
  }
  if (s.step == "action") {
    if (auto act = actionFromJson(s.args["action"], ""); !act.ok()) return a.error("action", act.error().message);
  }
  return okStatus();
}

}  // namespace

const std::vector<std::string>& scriptStepNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& s : stepSpecs()) v.emplace_back(s.step);
    return v;
  }();
  return names;
}

Result<UnsavedChoice> parseUnsavedChoice(const std::string& name) {
  static const std::vector<std::string> names{"save", "save_as", "discard", "cancel"};
  for (std::size_t i = 0; i < names.size(); ++i)
    if (name == names[i]) return static_cast<UnsavedChoice>(i);
  return Error{"expected save, save_as, discard or cancel, got \"" + name + "\"" + detail::didYouMean(name, names)};
}

Result<std::vector<ScriptStep>> parseScript(const std::string& text, const std::string& where) {
  std::vector<ScriptStep> steps;
  int lineNo = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string line = trim(std::string_view(text).substr(pos, end - pos));
    pos = end + 1;
    ++lineNo;
    if (line.empty() || line[0] == '#') continue;
    const std::string at = where + ":" + std::to_string(lineNo);
    auto j = parseJsonText(line, where);
    if (!j.ok()) {
      // The line was parsed alone: its ":1:" is this line's number.
      const std::string one = where + ":1: ";
      const std::string& m = j.error().message;
      return Error::at(at, m.rfind(one, 0) == 0 ? m.substr(one.size()) : m);
    }
    if (!j->is_object() || !j->contains("step") || !(*j)["step"].is_string())
      return Error::at(at, "a step is a JSON object {\"step\": ..., ...}");
    ScriptStep s;
    s.step = (*j)["step"].get<std::string>();
    s.args = *j;
    s.args.erase("step");
    s.line = lineNo;
    if (Status st = checkStep(s); !st.ok()) return Error::at(at, st.error().message);
    steps.push_back(std::move(s));
  }
  return steps;
}

Result<std::vector<ScriptStep>> loadScript(const fs::path& path) {
  SF_ASSIGN(std::string text, readFileText(path));
  return parseScript(text, path.string());
}

std::string cameraDragKey(const std::string& kind, long gesture) { return kind + "mouse#" + std::to_string(gesture); }

std::vector<std::string> replayMergeKeys(const std::vector<ScriptStep>& steps) {
  std::vector<std::string> keys(steps.size());
  std::size_t run = 0;  // numbers the runs of steps without a gesture
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const ScriptStep& s = steps[i];
    if (s.step != "orbit" && s.step != "pan") continue;
    if (s.args.contains("gesture")) {
      keys[i] = cameraDragKey(s.step, s.args["gesture"].get<long>());
      continue;
    }
    const bool continues = i > 0 && steps[i - 1].step == s.step && !steps[i - 1].args.contains("gesture");
    if (!continues) ++run;
    keys[i] = s.step + "script-run#" + std::to_string(run);
  }
  return keys;
}

std::string scriptLine(const ScriptStep& s) {
  std::string line = "{\"step\": " + json(s.step).dump();
  for (auto it = s.args.begin(); it != s.args.end(); ++it) line += ", " + json(it.key()).dump() + ": " + it.value().dump();
  return line + "}";
}

Result<ScriptRecorder> ScriptRecorder::open(const fs::path& path) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  std::ofstream out(path, std::ios::trunc);
  if (!out) return Error::at(path.string(), "cannot write the recording");
  ScriptRecorder r;
  r.path_ = path;
  return r;
}

Status ScriptRecorder::record(const ScriptStep& s) {
  std::ofstream out(path_, std::ios::app);
  out << scriptLine(s) << '\n';
  out.flush();
  if (!out) return Error::at(path_.string(), "cannot append to the recording");
  return okStatus();
}

}  // namespace sf::studio
