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

// True for a JSON number that is finite (a value computed or built in code can hold NaN or
// infinity even though parseJsonText refuses them in text).
bool isFiniteNumber(const nlohmann::json& j);

// What a JSON value is, for messages: "must be a number, got a string".
std::string jsonKind(const nlohmann::json& j);

}  // namespace sf
