// The handlers behind applyAction (sf/studio/actions.h), grouped by what they edit: one
// function per action type, each applied to a copy of the document (issue 14; beyond the papers).
#pragma once

#include <vector>

#include "model_checks.h"
#include "sf/studio/document.h"

namespace sf::studio::detail {

using ActionFn = Status (*)(Document& d, const Args& a);
struct ActionHandler {
  const char* type;
  ActionFn apply;
};

const std::vector<ActionHandler>& sceneActionHandlers();     // params, style, focus, camera, time, mode
const std::vector<ActionHandler>& keyframeActionHandlers();  // add/move/delete_key, set_easing
const std::vector<ActionHandler>& imageActionHandlers();     // input, importance, strokes, styles, levels

}  // namespace sf::studio::detail
