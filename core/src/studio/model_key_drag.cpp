// A keyframe dragged along the timeline as one undo step (sf/studio/key_drag.h).
#include "sf/studio/key_drag.h"

#include <cmath>

#include "sf/base/check.h"

namespace sf::studio {

KeyDrag::KeyDrag(const Document& atStart, std::size_t index) : index_(index) {
  if (atStart.scene.animation)
    for (const auto& k : atStart.scene.animation->keys) startTimes_.push_back(k.time);
  SF_CHECK(index < startTimes_.size());
}

std::optional<Action> KeyDrag::moveTo(double t) const {
  for (std::size_t j = 0; j < startTimes_.size(); ++j)
    if (j != index_ && std::fabs(startTimes_[j] - t) < io::kSameKeyTime) return std::nullopt;
  return Action{"move_key", {{"index", index_}, {"time", t}}};
}

}  // namespace sf::studio
