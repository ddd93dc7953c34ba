// When the studio's UI thread draws (sf/studio/frame_pacer.h).
#include "sf/studio/frame_pacer.h"

#include <algorithm>
#include <cmath>

namespace sf::studio {

double caretBlinkChangeIn(float cursorAnim) {
  constexpr double kOn = 0.8, kPeriod = 1.2, kPast = 0.01;
  if (cursorAnim <= 0.f) return -static_cast<double>(cursorAnim) + kOn + kPast;
  const double phase = std::fmod(static_cast<double>(cursorAnim), kPeriod);
  return (phase <= kOn ? kOn - phase : kPeriod - phase) + kPast;
}

double FramePacer::waitAfter(const FrameNeeds& needs, double frameSeconds) {
  // Work in flight first: its result wakes the wait (the render worker posts a wake-up) and the
  // UI's own frames would take the cores it runs on; a script or playback steps with its results.
  double interval = std::numeric_limits<double>::infinity();
  if (needs.working) {
    interval = kWorkingInterval;
  } else if (needs.continuous || settle_ > 0) {
    interval = kMinInterval;
  } else if (needs.progress) {
    interval = kProgressInterval;
  }
  if (settle_ > 0) --settle_;
  // A change due on its own: drawn when it comes (never sooner than the frame rate allows).
  interval = std::min(interval, std::max(needs.nextChangeIn + frameSeconds, kMinInterval));
  return std::max(0.0, interval - frameSeconds);
}

void FramePacer::woke(bool early) {
  if (early) settle_ = kSettleFrames;
}

}  // namespace sf::studio
