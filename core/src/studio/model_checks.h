// The checks the studio's document and actions share (issue 14; beyond the papers): an action's
// arguments read field by field with errors naming the action and the field, parameter values
// through their tables, focus and camera through the scene-file parser, an image document's
// styles, levels and importance sources through compose's and importance's own parsers.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sf/base/result.h"
#include "sf/io/scene_file.h"
#include "sf/studio/document.h"

namespace sf::studio::detail {

// " (did you mean \"x\"?)" for the name nearest `word`, or "" when none is near.
std::string didYouMean(const std::string& word, const std::vector<std::string>& names);

// An action's (or a document part's) arguments: errors read "<what>: <field>: <problem>".
class Args {
 public:
  Args(std::string what, const nlohmann::json& j) : what_(std::move(what)), j_(j) {}
  // Every field is one of `allowed`; "did you mean" otherwise.
  Status only(const std::vector<std::string>& allowed) const;
  bool has(const std::string& field) const { return j_.contains(field); }
  Result<const nlohmann::json*> need(const std::string& field) const;
  Result<double> number(const std::string& field, double lo, double hi) const;
  // A whole number in [0, size): an index into a list of `size`.
  Result<std::size_t> index(const std::string& field, std::size_t size) const;
  Result<std::string> text(const std::string& field) const;  // a non-empty string
  Error error(const std::string& field, const std::string& problem) const;
  const std::string& what() const { return what_; }
  const nlohmann::json& fields() const { return j_; }

 private:
  std::string what_;
  const nlohmann::json& j_;
};

// A style parameter's value (Scene mode) or a compose parameter's (Image mode), checked by its
// table, in the form saved files write (floats as their shortest decimal). Errors name the key.
// The key names a parameter of the style table (Scene mode) or a compose table (Image mode);
// "unknown key ... (did you mean ...)" otherwise.
Status knownParamKey(Mode mode, const std::string& key);
Result<nlohmann::json> checkedStyleValue(const std::string& key, const nlohmann::json& value);
Result<nlohmann::json> checkedComposeValue(const std::string& key, const nlohmann::json& value);

// `fields` ({"focus": ...} or {"camera": ...}) read by io::parseSceneFile, as a scene file
// holding them would be; errors start "<what>: ".
Result<io::SceneFile> parseSceneFields(const nlohmann::json& fields, const std::string& what);

// A built-in style name, or a style file's path (not read here).
Status checkSceneStyle(const std::string& name);
// A compose style's name (aliases allowed), as its canonical name.
Result<std::string> composeStyleName(const std::string& name);
// Every part of an image document, as the actions check them; errors start "<where>: ".
Status checkImageDoc(const ImageDoc& d, const std::string& where);
// A JSON list of numbers as floats (finite, within [lo, hi]).
Result<std::vector<float>> floatList(const Args& a, const std::string& field, double lo, double hi);
// [[x, y], ...] in pixels.
Result<std::vector<glm::vec2>> pointList(const Args& a, const std::string& field);

}  // namespace sf::studio::detail
