// Temporal coherence of the lines over an animation, measured exactly from the line passes'
// per-sample results (issue 13; Cole et al. 2006 §3.3 ask that lines not "pop" and give the
// w×w window as the answer to the binary test's weak temporal coherence — here it is measured):
//   popping score: Σ over static paths of |Δ opacity| × visible length, px, per frame (a path's
//     opacity: the mean stroke opacity, line_opacity(E) × v, over its drawn length; 0 when not
//     drawn);
//   (and the popping of v alone, the share of the density decisions without the emphasis's own
//   change of opacity that the pull is made of);
//   toggle rate: the share of the visible stroke length that appears or disappears between
//     consecutive frames (per sample where the frames share their samples — a fixed camera —
//     per path otherwise);
//   flicker: the mean |Δ| of consecutive line layers (ink coverage, 0..255).
// For three line settings: the binary priority test (w = 1, the paper's baseline), the paper's
// w = 5 window, and that window with temporal coherence (sf/lines/temporal_visibility.h).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/anim/pull.h"
#include "sf/base/result.h"
#include "sf/frame/frame_spec.h"

namespace sf::anim {

// What a frame's lines were, for comparing with the next.
struct LineSnapshot {
  std::vector<float> opacity, lengthPx;         // per static path
  std::vector<float> visibility;                // per static path: its mean v over the drawn length
  std::vector<std::uint32_t> pathSampleStart;   // the static samples' layout
  std::vector<float> drawnPx;                   // per static sample: the length it drew (0: none)
  cv::Mat coverage;
};
LineSnapshot snapshotOf(const frame::LineResult& lines, const style::Style& st);

struct CoherenceStep {
  double poppingPx = 0;  // Σ |Δ opacity| × visible length
  double poppingVPx = 0; // the same for v alone (the density's share, without emphasis)
  double toggledPx = 0;  // stroke length that appeared or disappeared
  double visiblePx = 0;  // stroke length drawn in this frame
  double flicker = 0;    // mean |Δ coverage|, 0..255
  double togglePercent() const { return visiblePx > 0 ? 100.0 * toggledPx / visiblePx : 0.0; }
};
CoherenceStep compareFrames(const LineSnapshot& prev, const LineSnapshot& cur);

enum class LineSetting { Binary, Window, Temporal };
const char* lineSettingName(LineSetting s);  // "binary (w = 1)", "w = 5", "w = 5 + temporal"

struct CoherenceRun {
  LineSetting setting = LineSetting::Binary;
  std::vector<CoherenceStep> steps;  // steps[i]: frame first + i + 1 against the frame before
  double totalPoppingPx = 0, meanPoppingPx = 0, meanTogglePercent = 0, meanFlicker = 0, totalPoppingVPx = 0;
};

// Renders `range` of the timeline with each setting (the window of w = 5 at 720 lines, scaled
// with the image as the style's is; history carried frame to frame) and measures it.
Result<CoherenceRun> measureCoherence(frame::Renderer& r, const Timeline& tl, FrameRange range, LineSetting setting,
                                      int msaa);

// A small graph of one value per frame for each run (PNG-ready BGR image): popping score.
cv::Mat coherenceGraph(const std::vector<CoherenceRun>& runs, int width, int height);

}  // namespace sf::anim
