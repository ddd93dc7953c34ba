// Beyond the paper (issue 13): coherence in time as well as in space. Cole et al. 2006 §3.3 make
// the degree of visibility coherent in space (the w×w window instead of the binary test); here
// each static path's visibility also moves towards its new value by at most `maxStep` per frame
// (lines.temporal_rate), so a line fades over frames instead of popping: per sample where the
// frames of the window share their samples (a camera held still), else per path (its mean).
//
// The state at frame t is a function of the last windowFrames() frames' path means alone: it is
// started afresh at the oldest frame of that window and stepped through to t. So a render split
// anywhere (render-farm shards, chunks, a resumed run) gets the state of a sequential run once it
// replays lookBackFrames() frames before its first. Lag bound: after a path's value settles, its
// state reaches it within lagBoundFrames() = ceil(1 / maxStep) frames, whatever it was before.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <vector>

#include "sf/lines/screen_samples.h"

namespace sf::lines {

struct TemporalVisibility {
  std::vector<float> state;  // per static path, after the last apply (its path mean of v)
  float maxStep = 0.25f;

  static int lagBoundFrames(float maxStep);
  static int windowFrames(float maxStep) { return lagBoundFrames(maxStep) + 1; }
  static int lookBackFrames(float maxStep) { return windowFrames(maxStep) - 1; }

  // Scales each of the first `staticPaths` paths' v so that its mean is the path's new state; a
  // path whose v fell to 0 everywhere fades out instead, at its state, over its `visible`
  // (item-test) samples. The other paths (silhouettes, new every frame) are left as they are.
  // Call once per frame.
  void apply(const ScreenSamples& samples, std::size_t staticPaths, std::span<const std::uint8_t> visible,
             std::span<float> v);
  void reset() {
    state.clear();
    recent_.clear();
  }

 private:
  struct Recent {
    std::vector<float> mean;             // raw path means
    std::vector<std::uint32_t> layout;   // the static paths' sample offsets
    std::vector<float> v;                // raw v of the static samples
  };
  std::deque<Recent> recent_;  // the frames in the window, oldest first
};

}  // namespace sf::lines
