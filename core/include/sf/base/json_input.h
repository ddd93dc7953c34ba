// JSON from a user's file, parsed once the same way everywhere: nesting limited before parsing
// (InputLimits::maxJsonDepth; deep nesting would exhaust the stack of any recursive consumer),
// errors located by line, no exception escaping, numbers checked finite where they are read.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "sf/base/result.h"

namespace sf {

// `where` names the file (or option) in errors: "<where>:<line>: invalid JSON: ...".
Result<nlohmann::json> parseJsonText(std::string_view text, const std::string& where);

// A JSON number that is finite (1e999 parses as infinity): the error reads
// "<where>: \"<key>\" must be a finite number".
Result<double> finiteNumber(const nlohmann::json& j, const std::string& where, const std::string& key);

}  // namespace sf
