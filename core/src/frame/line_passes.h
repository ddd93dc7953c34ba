// The line passes of a frame (Cole et al. 2006, §3.2–3.3), backend-independent: what
// sf::frame::Renderer runs between the colour pass and the strokes. Private to core/src/frame.
#pragma once

#include <cstdint>
#include <vector>

#include "sf/frame/backend.h"
#include "sf/frame/frame_spec.h"
#include "sf/frame/renderer.h"
#include "sf/lines/continuous_visibility.h"
#include "sf/lines/feature_edges.h"
#include "sf/lines/silhouettes.h"

namespace sf::frame::detail {

// The style's static kinds (lines.creases, boundaries, borders, authored) as an EdgeKind mask.
std::uint8_t enabledKinds(const style::Style& st);

// The static paths of the enabled kinds, in the order of all paths.
struct ActivePaths {
  lines::LinePaths paths;
  std::vector<std::uint32_t> ofAll;  // index in all paths -> index in `paths` (~0u: off)
  int mask = -1;
};
void selectPaths(const lines::LinePaths& all, std::uint8_t mask, ActivePaths& out);

// What the line passes keep while the view and the line selection hold: the samples and their
// visibility.
struct LineView {
  lines::SilhouetteLines silhouettes;
  std::shared_ptr<const lines::ScreenSamples> samples;  // static paths (ids 1..staticPaths), then silhouettes
  std::uint32_t staticPaths = 0;
  std::vector<std::uint8_t> visible;  // the surface depth test, filtered along the paths
  std::size_t depthVisible = 0;        // samples the depth test passed, before the filter
  lines::RunFilterCounts visibilityFilter;
  double silhouetteMs = 0, sampleMs = 0, visibilityMs = 0;
  // The paths' priority and draw order (visible paths, lowest first) under a priority rule: a
  // function of the view alone, kept for the next frame of this view (dragging a focus parameter
  // then sorts nothing). Filled by drawLines.
  struct Order {
    int rule = -1;
    std::vector<float> priority;
    std::vector<std::uint32_t> drawOrder;
  };
  mutable Order order;
};

// Step 1: this view's silhouettes and every path's screen samples (no backend: may run on
// another thread while the colour pass draws).
void sampleView(const lines::FeatureLines& fl, const ActivePaths& active, const style::Style& st, const View& v,
                LineView& out);
// Step 2: each sample against the polygons' depth (the colour pass's), filtered along the paths.
void testVisibility(Backend& b, const View& v, LineView& lv);
// Steps 3-4: E per visible sample, priority, the priority buffer, degree of visibility,
// hysteresis, runs and strokes.
void drawLines(Backend& b, const LineView& lv, const ActivePaths& active, const FrameSpec& spec,
               LineHistory* history, LineResult& out);

}  // namespace sf::frame::detail
