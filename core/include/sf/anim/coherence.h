// Temporal coherence of the lines over an animation, measured exactly from the line passes'
// per-sample results (issue 13; Cole et al. 2006 §3.3 ask that lines not "pop" and give the
// w×w window as the answer to the binary test's weak temporal coherence — here it is measured):
//   popping score: Σ over static paths of |Δ opacity| × visible length, px, per frame. Opacity
//     varies along a path, so this is the integral along each path of |Δ opacity(s)| ds: per
//     sample, each weighted by the length it stands for along its path. Where the frames share
//     their samples (a fixed camera) sample i is compared with sample i; where the camera moves,
//     each sample with the other frame's value at the same point of the path (linear between
//     that frame's samples around it, ScreenSamples::along; not drawn where that frame has
//     none), half its length from each frame. A sample's opacity is
//     line_opacity(E) × v where it is drawn, 0 where not;
//   popping of v: the same for v alone — the density decisions, without the emphasis's own
//     change of opacity that the pull is made of (the paper's popping is lines appearing and
//     disappearing; the targets are taken on this one, docs/focus.md). With a moving camera it is
//     taken where the point is in front of the polygons in both frames: a line going behind a
//     wall is not a density decision;
//   the old score, kept for the record: per path, the difference of the path means;
//   abrupt: the length whose drawn v changes by more than 0.5 from one frame to the next (a
//     diagnostic of pops proper; no target);
//   toggle rate: the share of the visible stroke length that appears or disappears (crosses the
//     drawing threshold, or leaves what is stroked) between consecutive frames (per sample,
//     matched as for the popping score); and, beside it, the share whose v
//     crosses the drawing threshold (minVisibility) before the run filter closes gaps and drops
//     slivers;
//   flicker: the mean |Δ| of consecutive line layers (ink coverage, 0..255);
//   near/far density at the last frame: the line ink of the model's third nearest the end of the
//     pull over that of the third farthest from it (thirds of the model's screen extent along the
//     pull's direction on screen).
// For three line settings: the binary priority test (w = 1, the paper's baseline), the paper's
// w = 5 window, and that window with temporal coherence (sf/lines/temporal_visibility.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <opencv2/core.hpp>

#include "sf/anim/pull.h"
#include "sf/base/result.h"
#include "sf/frame/frame_spec.h"

namespace sf::anim {

// What a frame's lines were, for comparing with the next.
struct LineSnapshot {
  std::vector<float> opacity, lengthPx;         // per static path: mean opacity, drawn length
  std::vector<float> visibility;                // per static path: its mean v over the drawn length
  std::vector<std::uint32_t> pathSampleStart;   // the static samples' layout
  std::vector<float> drawnPx;                   // per static sample: the length it drew (0: none)
  std::vector<float> sampleOpacity, sampleV;    // per static sample: as drawn (0 where not drawn)
  std::vector<float> samplePx;                  // per static sample: the length it stands for on its path
  std::vector<std::uint8_t> aboveThreshold;     // per static sample: visible and v > minVisibility
  std::vector<std::uint8_t> inFront;            // per static sample: in front of the polygons
  std::shared_ptr<const lines::ScreenSamples> samples;  // where they are on their paths, to match a moved view's
  cv::Mat coverage;
};
LineSnapshot snapshotOf(const frame::LineResult& lines, const style::Style& st);

struct CoherenceStep {
  double poppingPx = 0;  // Σ |Δ opacity| × visible length, per sample
  double poppingVPx = 0; // the same for v alone (the density's share, without emphasis)
  double poppingPathMeanPx = 0;  // the old score: the paths' mean opacities differenced
  double toggledPx = 0;  // stroke length that appeared or disappeared
  double crossedPx = 0;  // length whose v crossed the drawing threshold (before the run filter)
  double abruptPx = 0;   // length whose drawn v changed by more than 0.5 in one frame (pops)
  double visiblePx = 0;  // stroke length drawn in this frame
  double flicker = 0;    // mean |Δ coverage|, 0..255
  double togglePercent() const { return visiblePx > 0 ? 100.0 * toggledPx / visiblePx : 0.0; }
  double crossedPercent() const { return visiblePx > 0 ? 100.0 * crossedPx / visiblePx : 0.0; }
};
CoherenceStep compareFrames(const LineSnapshot& prev, const LineSnapshot& cur);

enum class LineSetting { Binary, Window, Temporal };
const char* lineSettingName(LineSetting s);  // "binary (w = 1)", "w = 5", "w = 5 + temporal"

struct CoherenceRun {
  LineSetting setting = LineSetting::Binary;
  std::vector<CoherenceStep> steps;  // steps[i]: frame first + i + 1 against the frame before
  double totalPoppingPx = 0, meanPoppingPx = 0, meanTogglePercent = 0, meanFlicker = 0, totalPoppingVPx = 0;
  double totalPoppingPathMeanPx = 0, meanCrossedPercent = 0, totalAbruptPx = 0;
  // The last frame against the first: the net change the pull makes, which no filter that lets
  // density follow emphasis can go below (a floor for the totals of popping and toggles).
  CoherenceStep net;
  double nearInk = 0, farInk = 0;  // the last frame's thirds (mean line alpha per pixel)
  double nearOverFar() const { return farInk > 0 ? nearInk / farInk : 0.0; }
};

// The ratios the targets are taken on (docs/focus.md), from runs of the three settings in
// LineSetting order (binary, w = 5, w = 5 + temporal); 0 where a denominator is 0. What
// `stylefocus coherence` prints and writes as JSON and `make bench` reports.
struct CoherenceRatios {
  double poppingW5OverBinary = 0, poppingTemporalOverW5 = 0;                // popping of v
  double poppingOpacityW5OverBinary = 0, poppingOpacityTemporalOverW5 = 0;  // with opacity
  double abruptW5OverBinary = 0;                                            // the pops proper
  double toggleRatePercent = 0, toggleRatePercentW5 = 0, nearOverFar = 0;   // the temporal run's (w = 5's)
};
CoherenceRatios coherenceRatios(const std::vector<CoherenceRun>& runs);

// The mean line ink (alpha, 0..1 per pixel) of the third of the model's screen extent farthest
// along `direction` (near) and of the third farthest against it (far): every pixel whose
// projection on the direction falls in that third of the model's (coverage > 0.5) range counts.
struct ThirdsInk {
  double nearInk = 0, farInk = 0;
};
ThirdsInk thirdsInk(const cv::Mat& lineCoverage, const cv::Mat& modelCoverage, glm::vec2 direction);

// Renders `range` of the timeline with each setting (the window of w = 5 at 720 lines, scaled
// with the image as the style's is; history carried frame to frame) and measures it. The pull's
// direction on screen: from the emphasis-weighted centre of the first frame's lines to the
// last's (from the model's centre when those coincide).
Result<CoherenceRun> measureCoherence(frame::Renderer& r, const Timeline& tl, FrameRange range, LineSetting setting,
                                      int msaa);

// A small graph of one value per frame for each run (PNG-ready BGR image).
enum class GraphValue { Popping, PoppingV, TogglePercent };
cv::Mat coherenceGraph(const std::vector<CoherenceRun>& runs, GraphValue value, int width, int height);
// The three graphs stacked: popping of v, popping, toggle rate.
cv::Mat coherenceGraphs(const std::vector<CoherenceRun>& runs, int width, int panelHeight);

}  // namespace sf::anim
