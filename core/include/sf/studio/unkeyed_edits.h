// Edits made at the playhead of a scene with keys (issue 14: the focus pull in the studio). The
// keys decide what a frame shows, so a click on a new focal point, a d1 drag or an orbit at the
// playhead changed the document but not the picture until "Add key". As animation tools show a
// change not yet keyed, the viewport now shows these edits at the playhead until it moves (or a
// key is added, which keeps them); the document itself, what is saved and what a pull exports,
// is unchanged by this.
#pragma once

#include <set>
#include <string>

#include "sf/studio/actions.h"
#include "sf/studio/document.h"

namespace sf::studio {

struct UnkeyedEdits {
  bool focus = false;
  bool camera = false;
  std::set<std::string> params;  // style keys set or reset

  bool empty() const { return !focus && !camera && params.empty(); }
  // Notes what an applied action changed, when `after` (the document it made) has keys: a focus,
  // the camera or a style parameter. Anything else that changes the keys or the playhead clears
  // what was noted (add_key keeps the edits in its key; set_time moves to where the keys rule).
  void note(const Action& a, const Document& after);
  void clear() { *this = UnkeyedEdits{}; }
};

// The document the viewport shows at time t: `d` with the edits as one more key at t holding
// only their tracks (its focus, its camera, its parameters), so that the keys give the rest.
Document withUnkeyedEdits(const Document& d, const UnkeyedEdits& e, double t);

}  // namespace sf::studio
