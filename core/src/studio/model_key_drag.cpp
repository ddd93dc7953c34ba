// A keyframe dragged along the timeline as one undo step (sf/studio/key_drag.h).
#include "sf/studio/key_drag.h"

#include <cmath>

#include "sf/base/check.h"

namespace sf::studio {

namespace {
constexpr double kSameTime = 1e-6;  // seconds, as move_key and add_key compare times
}

KeyDrag::KeyDrag(const Document& atStart, std::size_t index) : index_(index) {
  if (atStart.scene.animation)
    for (const auto& k : atStart.scene.animation->keys) startTimes_.push_back(k.time);
  SF_CHECK(index < startTimes_.size());
}

std::optional<Action> KeyDrag::moveTo(double t) const {
  for (std::size_t j = 0; j < startTimes_.size(); ++j)
    if (j != index_ && std::fabs(startTimes_[j] - t) < kSameTime) return std::nullopt;
  return Action{"move_key", {{"index", index_}, {"time", t}}};
}

std::optional<std::size_t> KeyDrag::keyAt(const Document& d, double t) {
  if (!d.scene.animation) return std::nullopt;
  const auto& keys = d.scene.animation->keys;
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (std::fabs(keys[i].time - t) < kSameTime) return i;
  return std::nullopt;
}

}  // namespace sf::studio
