// A focus as the scene file holds it, read and written in one place for the scene's "focus", each
// keyframe's "focus" and the studio's set_focus action (Cole et al. 2006 §3.1's four models):
//   {"model": "3d", "point": [x, y, z]}   {"model": "plane", "point": [x, y, z]}
//   {"model": "2d", "point": [u, v]}      (fractions of the image from the top left)
//   {"model": "segment", "values": [{"pattern": "IfcDoor*", "value": 1}, ...], "default": 0}
#pragma once

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "sf/base/result.h"
#include "sf/focus/focus.h"

namespace sf::io {

// The error for a field of the focus object ("" for the object itself; "model", "point",
// "values", "default" or an unknown key's name): the caller knows its file's line and context.
using FocusFieldError = std::function<Error(const std::string& field, const std::string& message)>;

// Reads a focus object; messages name fields as "focus.point", "focus.values" and so on.
Result<focus::Focus> focusFromJson(const nlohmann::json& f, const FocusFieldError& error);

// The same object back, lossless: focusFromJson(focusToJson(f)) == f.
nlohmann::json focusToJson(const focus::Focus& f);

}  // namespace sf::io
