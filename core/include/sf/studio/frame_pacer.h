// When the studio's UI thread draws (issue 14: "the UI never waits on a render"; and an idle
// window must not take the cores the renders need). On a software rasteriser a UI frame of the
// whole window costs milliseconds of CPU; drawn 60 times a second while nothing changes, an idle
// studio took a third of one of this machine's two cores. The pacer draws only when something may
// have changed: after an event (and a few frames more, which ImGui takes to settle a layout or a
// hover), while work whose results the window shows is on its way, while something plays, and at
// the moment something on screen changes by itself. No GLFW or ImGui here.
#pragma once

#include <limits>

namespace sf::studio {

// What the window needs over the next frames, gathered once per UI frame.
struct FrameNeeds {
  bool continuous = false;  // a script, a video or a pull playing: draw every frame
  // A render, a composition, an export, a load on its way: poll for it, at the working rate even
  // while something plays (the render worker's finished frame wakes the wait at once).
  bool working = false;
  // Work whose only sign in the window is its progress (an export): a few frames a second.
  bool progress = false;
  // Seconds until something on screen changes by itself (a notification's end, a text caret's
  // blink); infinity when nothing will.
  double nextChangeIn = std::numeric_limits<double>::infinity();
};

// Seconds until a focused text field's caret next appears or disappears, from Dear ImGui's blink
// timer (ImGuiInputTextState::CursorAnim: it runs with the frames' time, is set below 0 by each
// key, and the caret shows while it is <= 0 and then for 0.8 s of every 1.2 s), a hundredth of a
// second after, so the frame lands past the change. Waiting for that, rather than polling, keeps
// an idle window with a field focused at under two frames a second.
double caretBlinkChangeIn(float cursorAnim);

class FramePacer {
 public:
  static constexpr double kMinInterval = 1.0 / 60;     // at most 60 UI frames a second
  static constexpr double kWorkingInterval = 1.0 / 30;  // polling for results
  static constexpr double kProgressInterval = 0.1;      // a progress bar's updates
  static constexpr int kSettleFrames = 3;               // drawn after each wake-up

  // After a frame that took `frameSeconds`: how long the loop may wait for an event before it
  // draws the next frame (0: at once; infinity: until an event or a posted wake-up).
  double waitAfter(const FrameNeeds& needs, double frameSeconds);
  // After the wait: `early` when it ended before its time (an event, or a wake-up posted by a
  // finished render); the next kSettleFrames frames are then drawn whatever the needs.
  void woke(bool early);
  bool settling() const { return settle_ > 0; }

 private:
  int settle_ = kSettleFrames;  // the first frames build fonts and the layout
};

}  // namespace sf::studio
