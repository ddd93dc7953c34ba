// What the frame benchmarks share (render_bench.cpp, lines_gl_bench.cpp): a frame::Renderer on
// the backend backends::openBackend picks, the 1280x720 interactive spec, and frames timed either
// as new views or as a focus moved with the camera fixed.
#pragma once

#include <memory>
#include <string>

#include "sf/backends/open_backend.h"
#include "sf/frame/renderer.h"
#include "sf/scene/scene.h"

namespace sf::bench {

// Loads and caches processed scenes and feature lines under the temp folder's
// stylefocus-bench-cache ($STYLEFOCUS_CACHE), so that a second run measures cached loads.
void useBenchCache();

// A renderer on `choice` with scene s (feature lines through the cache), or why there is none.
// `how`: what openBackend chose and why.
Result<std::unique_ptr<frame::Renderer>> openRenderer(backends::Choice choice, const scene::Scene& s,
                                                      std::string* how = nullptr);

// The interactive frame: the framed camera, W x H, msaa 1 + FXAA, lines on, the style's colours.
frame::FrameSpec frameSpec(const scene::Scene& s, const style::Style& st, const focus::Focus& f, int W = 1280,
                           int H = 720);

// Frame k's view: the spec's camera, for odd k with its eye moved by four float steps in x. A
// live renderer keeps nothing of a view it has not drawn, so consecutive frames k, k + 1 each
// cost what a new view costs (visibility, shading, samples, item buffer), not a repeat.
frame::FrameSpec newView(frame::FrameSpec spec, int k);

// Frames with the camera fixed and the focus alternating between a and b (each frame changes
// E), after two frames of warm-up: the median time, and what the renderer and its backend redid.
struct FocusUpdates {
  double medianMs = 0;
  double shadeMs = 0, compositeMs = 0, linesMs = 0;  // medians of the frame's parts
  int frames = 0;
  frame::WorkCounts work;        // over the timed frames
  frame::BackendCounts backend;  // over the timed frames
  // "shade 4.1 + composite 9.0 + lines 30.2 ms; per update: 0 samplings, 0 item buffers, ..."
  // (the counts divided by frames).
  std::string note() const;
};
FocusUpdates measureFocusUpdates(frame::Renderer& r, const frame::FrameSpec& spec, const focus::FocusFrame& a,
                                 const focus::FocusFrame& b, int frames = 9);

}  // namespace sf::bench
