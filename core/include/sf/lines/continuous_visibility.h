// Continuous line visibility (beyond Cole et al. 2006; after Cole & Finkelstein 2010, "Two fast
// methods for high-quality line visibility"): each sample is depth-tested against the polygons'
// depth buffer alone — lines do not hide lines, so near-coincident or converging paths no longer
// take pixels from each other in an item buffer and come out as dashes — and the visibility bits
// are then filtered along each path, so that a line survives as runs: short gaps that the depth
// test says are only just hidden are closed, and slivers shorter than a few pixels are dropped.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/lines/screen_samples.h"

namespace sf::lines {

struct SurfaceTestOptions {
  // A sample is pulled toward the eye by this fraction of its view depth before the test (a line
  // lies on its own faces). The polygons' depth carries glPolygonOffset(1, 1) besides — a
  // slope-scaled offset of one pixel's depth change, which keeps a crease visible against faces
  // that rise toward the eye from it (concave creases, the inner side of a silhouette).
  float depthBias = 2e-3f;
  // Hidden samples within this fraction of their view depth behind the nearest surface of their
  // footprint are "only just hidden": a gap made of them may be closed (closeGapsAndDropSlivers).
  // A real occluder standing further in front than this is never bridged.
  float closableDepth = 1e-2f;
};

// Per sample: 2 = visible, 1 = hidden but closable (within closableDepth), 0 = hidden (or outside
// the image). A sample is visible when some pixel of its footprint — the 2 x 2 pixels whose
// centres surround it — holds polygon window depth at or beyond the sample's biased depth (or no
// polygon): one of the faces meeting at a crease, or what lies beyond a silhouette, is then at
// the line's depth, and an occluder must cover the whole footprint (a line shows at most about a
// pixel past an occluder's edge). `depth`: CV_32F window depth at pixel centres, top row first,
// 1 = no polygon; zNear/zFar the camera's planes.
std::vector<std::uint8_t> testSurfaceDepth(const ScreenSamples& samples, const cv::Mat& depth, float zNear,
                                           float zFar, const SurfaceTestOptions& opt = {});

struct RunFilterOptions {
  float maxGapPx = 6.f;  // close gaps of at most this screen arc length between two visible samples
  float minRunPx = 3.f;  // then drop runs shorter than this (unless the run is its whole path)
};

// Filters `flags` (1 = set) along each path in place: a gap between two set samples of the same
// stretch (no kSampleBreakBefore between them) whose arc length is at most maxGapPx is set when
// every sample in it is `closable` (empty span: all are); then runs shorter than minRunPx of arc
// length are cleared, unless they span their whole path (a short path fully visible is a detail,
// not a sliver). Returns the number of gaps closed and runs dropped.
struct RunFilterCounts {
  std::size_t gapsClosed = 0, runsDropped = 0;
};
RunFilterCounts closeGapsAndDropSlivers(const ScreenSamples& samples, std::span<std::uint8_t> flags,
                                        std::span<const std::uint8_t> closable, const RunFilterOptions& opt = {});

}  // namespace sf::lines
