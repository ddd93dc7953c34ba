// JSON from a user's file, parsed once the same way everywhere: nesting limited before parsing
// (InputLimits::maxJsonDepth; deep nesting would exhaust the stack of any recursive consumer),
// errors located by line, no exception escaping, numbers checked finite where they are read.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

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

// Where each object element of an array starts in the text (byte offsets), so that messages can
// name an element's line: the array is the value of the last of `keys`, each found after the one
// before it ({"animation", "keys"} for "animation": {"keys": [...]}). Strings are skipped; empty
// when a key is missing.
std::vector<std::size_t> jsonArrayObjectOffsets(std::string_view text, std::initializer_list<std::string_view> keys);
// The 1-based line of a byte offset.
int lineAtOffset(std::string_view text, std::size_t offset);

}  // namespace sf
