// What "Add key" keeps at the playhead of a keyed scene (issue 14's timeline): the values the
// viewport shows there — the keys evaluated at the playhead, the edits not yet keyed on top — for
// every track the keys hold (the focus, the camera, each parameter), so that a key added between
// two others changes nothing in the picture. The document's own values are not those: the keys
// override them, and they are whatever was last set.
#pragma once

#include <nlohmann/json.hpp>

#include "sf/frame/frame_setup.h"
#include "sf/scene/scene.h"
#include "sf/studio/document.h"

namespace sf::studio {

// The add_key action's arguments at the document's time: {"time": t} and, for the tracks some key
// holds, "focus", "camera" and "set" from `shown` (the setup the viewport draws at that time).
// Between two segmentation keys the focus is each component's cross-faded value by its name.
nlohmann::json addKeyArgs(const Document& d, const frame::RenderSetup& shown, const scene::Scene& s);

}  // namespace sf::studio
