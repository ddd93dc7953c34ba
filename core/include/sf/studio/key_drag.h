// A keyframe dragged along the studio's timeline (issue 14: "keyframes (add, move, delete,
// easing)"): one undo step per drag. The drag's moves are merged into one step, and a merged
// step is applied to the document from before the drag (History::apply), so every move names
// the key by its index *then*, not by where it has moved among the others since. A time another
// key holds is passed over, not refused.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "sf/studio/actions.h"
#include "sf/studio/document.h"

namespace sf::studio {

class KeyDrag {
 public:
  // `atStart`: the document when the key was pressed; `index`: the key's index in it (< its
  // number of keys).
  KeyDrag(const Document& atStart, std::size_t index);

  // The move that puts the dragged key at time t (seconds) — the same action for every step of
  // the drag, and for a recording of the whole drag; nullopt where another key is at t.
  std::optional<Action> moveTo(double t) const;
  double startTime() const { return startTimes_[index_]; }
  // (Where the dragged key is once moved to t: io::Animation::keyAt(t).)

 private:
  std::vector<double> startTimes_;  // every key's time when the drag began
  std::size_t index_;
};

}  // namespace sf::studio
