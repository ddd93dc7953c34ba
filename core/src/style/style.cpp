#include "sf/style/style.h"

#include <algorithm>

#include "sf/base/atomic_file.h"
#include "sf/base/json_input.h"
#include "sf/base/paths.h"
#include "sf/base/strings.h"

namespace sf::style {
namespace fs = std::filesystem;

const ParamTable<Style>& styleParams() {
  static const ParamTable<Style> table = [] {
    ParamTable<Style> t;
#define SF_STYLE_ENTRY_(type, member, key, def, lo, hi, unit, meta, help) \
  t.add(&Style::member, key, def, lo, hi, unit, meta, help);
    SF_STYLE_PARAMS(SF_STYLE_ENTRY_)
#undef SF_STYLE_ENTRY_
    return t;
  }();
  return table;
}

bool isUniform(const Style& s) { return s.e0 == s.e1; }

Result<Style> parseStyle(const std::string& text, const std::string& where) {
  SF_ASSIGN(nlohmann::json j, parseJsonText(text, where));
  if (!j.is_object()) return Error::at(where, "a style file must be a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    static const std::vector<std::string> top{"format", "version", "name", "params"};
    if (std::find(top.begin(), top.end(), it.key()) == top.end()) {
      int line = detail::lineOfKey(text, it.key());
      std::string loc = line > 0 ? where + ":" + std::to_string(line) : where;
      return Error::at(loc, detail::unknownKeyMessage(it.key(), top) +
                                " (parameters go inside \"params\")");
    }
  }
  auto locOf = [&](const std::string& key) {
    int line = detail::lineOfKey(text, key);
    return line > 0 ? where + ":" + std::to_string(line) : where;
  };
  if (j.contains("format") && (!j["format"].is_string() || j["format"] != "stylefocus-style"))
    return Error::at(locOf("format"), "\"format\" must be \"stylefocus-style\"");
  // Compared as JSON numbers (a huge integer must not wrap to 1 on conversion).
  if (j.contains("version") && (!j["version"].is_number_integer() || !(j["version"] >= 0) || !(j["version"] <= 1)))
    return Error::at(locOf("version"), "unsupported style version " + detail::shortDump(j["version"]) + " (this build reads 1)");
  Style s;
  if (j.contains("name")) {
    if (!j["name"].is_string()) return Error::at(locOf("name"), "\"name\" must be a string");
    s.name = j["name"].get<std::string>();
  }
  if (j.contains("params")) SF_TRY(styleParams().fromJson(s, j["params"], where, text));
  if (s.d1 < s.d0) return Error::at(where, "focus.d1 (" + std::to_string(s.d1) + ") must be >= focus.d0 (" + std::to_string(s.d0) + ")");
  return s;
}

Result<Style> loadStyleFile(const fs::path& path) {
  SF_ASSIGN(std::string text, readFileText(path));
  return parseStyle(text, path.string());
}

std::string styleToJson(const Style& s) {
  nlohmann::json j;
  j["format"] = "stylefocus-style";
  j["version"] = 1;
  j["name"] = s.name;
  j["params"] = styleParams().toJson(s);
  return j.dump(2) + "\n";
}

Status saveStyleFile(const fs::path& path, const Style& s) {
  return writeFileAtomic(path, styleToJson(s));
}

std::vector<std::string> builtinStyleNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(assetDir() / "styles", ec))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

Result<Style> resolveStyle(const std::string& nameOrPath) {
  fs::path builtin = assetDir() / "styles" / (nameOrPath + ".json");
  std::error_code ec;
  if (nameOrPath.find('/') == std::string::npos && nameOrPath.find(".json") == std::string::npos) {
    if (fs::exists(builtin, ec)) return loadStyleFile(builtin);
    auto names = builtinStyleNames();
    auto near = nearestWord(nameOrPath, names);
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
    return Error{"unknown style \"" + nameOrPath + "\"" +
                 (near ? " (did you mean \"" + *near + "\"?)" : "") + "; built-in styles: " + all +
                 "; or give a .json file"};
  }
  return loadStyleFile(nameOrPath);
}

}  // namespace sf::style
