// Beyond the paper (issue 13): coherence in time as well as in space. Cole et al. 2006 §3.3 make
// the degree of visibility coherent in space (the w×w window instead of the binary test); here
// it is also made coherent in time, so that lines neither flicker nor pop:
//   - a low-pass: each static sample's v is the mean of its raw v over the last K frames
//     (K = windowFrames(rate) = ceil(1 / rate), lines.temporal_rate): an oscillation of v is
//     damped (one of period 2 to at most 1/K of its swing), and a step becomes a fade of K
//     frames that moves at most 1/K <= rate per frame;
//   - a hysteresis around the drawing threshold (drawThreshold, the frame spec's minVisibility),
//     within the same window: above threshold + toggleBand a sample is drawn, at or below
//     threshold - toggleBand it is not, and in the band it is drawn only if it was clearly drawn
//     (raw v above the band) in one of the window's frames or above the threshold in all of them,
//     so a v dithering across the threshold is not switched on and off from frame to frame.
// Frames before the oldest of the window (a run's first frames) count as that oldest frame.
// Per sample, at the same point of its path: where the camera holds still the frames share their
// samples; where it moves, each sample's values over the window are carried from the frame
// before's samples at the same point of the path (sf/lines/path_matching.h, linear between them:
// where v changes along a path the older values blur by up to a sample's spacing a frame), and a
// point that frame did not have (it came into view) starts afresh, as a run's first frame does.
// Samples without path coordinates (none to match) are filtered per path instead: each path's
// samples scaled so that its mean is the low-pass of its means.
//
// The state at frame t is a function of the last windowFrames() frames' raw values alone (the
// hysteresis is replayed from the oldest frame of the window), so a render split anywhere
// (render-farm shards, chunks, a resumed run) gets the state of a sequential run once it replays
// lookBackFrames() frames before its first (a carried value of frame s depends only on frame s's
// raw v and the samples of the frames from s on). Lag bound: once a value has settled, the filtered
// value equals it from the lagBoundFrames()-th frame at the new value on (that frame counted),
// whatever came before; the hysteresis never outlasts that either (a window of equal values
// decides the drawn state as the unfiltered value would). Note what a low-pass cannot do: a
// monotone change of v keeps its total variation (it is only delayed), so the popping it removes
// is the part of v's change that goes back and forth within the window.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <vector>

#include "sf/lines/screen_samples.h"

namespace sf::lines {

struct TemporalVisibility {
  std::vector<float> state;  // per static path, after the last apply (the low-pass of its mean v)
  float maxStep = 0.084f;    // lines.temporal_rate: sets the window, K = ceil(1 / maxStep) frames
  // What line_passes draws: v > the frame spec's minVisibility (default 0.05; a test keeps the
  // two equal). The band: half the width of the hysteresis around it.
  float drawThreshold = 0.05f;
  float toggleBand = 0.02f;

  static int lagBoundFrames(float maxStep);
  static int windowFrames(float maxStep) { return lagBoundFrames(maxStep); }
  static int lookBackFrames(float maxStep) { return windowFrames(maxStep) - 1; }

  // Filters the first `staticPaths` paths' v as above; a path whose v fell to 0 everywhere fades
  // out instead, over its `visible` (item-test) samples. Samples the item test hides stay 0. The
  // other paths (silhouettes, new every frame) are left as they are. Call once per frame.
  void apply(const ScreenSamples& samples, std::size_t staticPaths, std::span<const std::uint8_t> visible,
             std::span<float> v);
  void reset() {
    state.clear();
    means_.clear();
    window_.clear();
    windowLength_ = 0;
    newest_ = 0;
    layout_.clear();
    along_.clear();
    flags_.clear();
  }

 private:
  void resizeWindow(int length);  // the rings to `length` values (the newest kept)
  std::deque<std::vector<float>> means_;  // the window's frames' raw path means (-1: no samples), oldest first
  // Per static sample of the newest frame, its raw v over the window's frames, oldest first
  // (windowLength_ values each, a ring: the newest at newest_, the oldest after it), and where
  // those samples are, to carry them to the next frame's.
  std::vector<float> window_, spare_;  // spare_: the next frame's, while the camera moves (kept)
  int windowLength_ = 0, newest_ = 0;
  std::vector<std::uint32_t> layout_;  // the static paths' sample offsets
  std::vector<double> along_;          // their coordinates on their paths (empty: none given)
  std::vector<std::uint8_t> flags_;    // their flags (the stretches' breaks)
};

}  // namespace sf::lines
