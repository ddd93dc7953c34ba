// A composition file (sf/studio/composition_file.h; issue 14, beyond the papers): image mode's
// document (Chen et al. §III–IV) written and read as the session writes its "image" object, with
// a format tag, a version and the input relative to the file.
#include "sf/studio/composition_file.h"

#include <cctype>

#include "sf/base/atomic_file.h"
#include "sf/base/input_file.h"
#include "sf/base/json_input.h"
#include "sf/base/params.h"
#include "sf/base/strings.h"

namespace sf::studio {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// "<where>: FIELD..." as "<where>:LINE: FIELD..." where the field's line is found in `text`.
Error located(const Error& e, const std::string& text, const std::string& where) {
  const std::string prefix = where + ": ";
  if (e.message.rfind(prefix, 0) != 0) return e;
  const std::string rest = e.message.substr(prefix.size());
  std::string field;
  if (const std::string unknown = "unknown field \""; rest.rfind(unknown, 0) == 0) {
    field = rest.substr(unknown.size(), rest.find('"', unknown.size()) - unknown.size());
  } else if (rest.rfind("missing \"", 0) == 0) {
    return e;  // not in the file: no line to name
  } else {
    for (char c : rest) {
      if (!(std::islower(static_cast<unsigned char>(c)) || c == '_')) break;
      field += c;
    }
  }
  const int line = field.empty() ? 0 : detail::lineOfKey(text, field);
  if (line <= 0) return e;
  return Error{where + ":" + std::to_string(line) + ": " + rest};
}

}  // namespace

bool isCompositionFile(const fs::path& path) {
  if (toLower(path.extension().string()) != ".json") return false;
  auto t = readFileText(path);
  return t.ok() && t->find(kCompositionFormat) != std::string::npos;
}

std::string compositionFileText(const ImageDoc& d, const fs::path& file) {
  json body = imageDocToJson(d);
  json j = json::object();
  j["format"] = kCompositionFormat;
  j["version"] = 1;
  j["input"] = pathRelativeTo(d.input, file.parent_path());
  for (auto it = body.begin(); it != body.end(); ++it)
    if (it.key() != "input") j[it.key()] = it.value();
  return j.dump(2) + "\n";
}

Status saveCompositionFile(const fs::path& file, const ImageDoc& d) {
  if (d.input.empty()) return Error::at(file.string(), "nothing to save: no photo or video is open");
  return writeFileAtomic(file, compositionFileText(d, file));
}

Result<ImageDoc> parseCompositionFile(const std::string& text, const std::string& where, const fs::path& baseDir) {
  SF_ASSIGN(json j, parseJsonText(text, where));
  if (!j.is_object()) return Error::at(where, "a composition file must be a JSON object, got " + detail::shortDump(j));
  auto at = [&](const std::string& key, const std::string& problem) {
    const int line = detail::lineOfKey(text, key);
    return Error::at(line > 0 ? where + ":" + std::to_string(line) : where, problem);
  };
  if (!j.contains("format") || j["format"] != kCompositionFormat)
    return at("format", std::string("\"format\" must be \"") + kCompositionFormat + "\"");
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"] != 1)
    return at("version", "\"version\" must be 1");
  if (!j.contains("input")) return Error::at(where, "\"input\" (the photo or video, relative to the file) is required");
  if (!j["input"].is_string() || j["input"].get<std::string>().empty())
    return at("input", "\"input\" must be the photo's or video's path (a non-empty string)");
  // The fields left out take the studio's defaults; the rest is read as the session reads it.
  json body = imageDocToJson(ImageDoc{});
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "format" && it.key() != "version") body[it.key()] = it.value();
  auto d = imageDocFromJson(body, where);
  if (!d) return located(d.error(), text, where);
  const fs::path input(d->input);
  std::error_code ec;
  d->input = (input.is_absolute() ? input : fs::absolute(baseDir / input, ec)).lexically_normal().string();
  return d;
}

Status checkCompositionInput(const fs::path& file, const ImageDoc& d) {
  const Status st = checkInputFile(d.input);
  if (st.ok()) return st;
  // checkInputFile's "<path>: <problem>", said of the composition's input.
  const std::string& m = st.error().message;
  const std::string problem = m.rfind(d.input + ": ", 0) == 0 ? m.substr(d.input.size() + 2) : m;
  return Error{file.string() + ": input \"" + d.input + "\": " + problem};
}

Result<ImageDoc> loadCompositionFile(const fs::path& file) {
  SF_ASSIGN(std::string text, readFileText(file));
  return parseCompositionFile(text, file.string(), file.parent_path());
}

}  // namespace sf::studio
