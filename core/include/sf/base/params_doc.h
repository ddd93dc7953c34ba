// Reference documentation of parameter tables, printed from their ParamInfo (one printer for the
// Cole style table and the composition styles' tables): Markdown for docs/params.md and plain
// text for `stylefocus params`. Parameters are grouped by ParamInfo::group, groups in order of
// first appearance, parameters in table order within each.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sf/base/params.h"

namespace sf {

struct ParamDocOptions {
  bool invalidates = true;  // show what a change redoes (off for tables no live renderer reads)
  int headingLevel = 3;     // Markdown: the level of each group's heading (### Focus)
};

// Markdown: per group a heading and a table of key, type, default, range (hard range, choices
// or true / false), slider (soft range, "(log)" on a log scale), unit, redoes, meaning.
std::string paramsMarkdown(const std::vector<ParamInfo>& params, const ParamDocOptions& o = {});
// Plain text: per group its name, then "key  (type, default, range, slider, redoes)" and the help.
std::string paramsText(const std::vector<ParamInfo>& params, const ParamDocOptions& o = {});

// The shortest decimal text that reads back as the same float: 0.05f -> "0.05", 1.f -> "1".
std::string shortestFloat(float v);
// A value of this parameter as the docs show it: floats (and colour channels) in shortest form,
// strings and enums quoted as in JSON.
std::string paramValueText(const ParamInfo& info, const nlohmann::json& v);

}  // namespace sf
