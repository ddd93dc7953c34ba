// One stylized-focus frame (Cole et al. 2006, §3): what to draw (FrameSpec) and what came out
// (Frame). One spec flows through every pass; passes take const references to its parts.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/focus/focus.h"
#include "sf/frame/backend.h"
#include "sf/io/svg_lines.h"
#include "sf/lines/continuous_visibility.h"
#include "sf/lines/screen_samples.h"
#include "sf/lines/visibility.h"
#include "sf/scene/camera.h"
#include "sf/style/style.h"

namespace sf::frame {

struct FrameSpec {
  scene::Camera camera;
  focus::FocusFrame focus;  // focus::makeFocusFrame for this camera and size
  style::Style style;
  int width = 1280, height = 720;
  // Anti-aliasing: samples per pixel (Backend::samplesFor: the CPU takes 1, 2 or 4 at GL's
  // standard positions), or FXAA in the composite, which applies at one sample only.
  int msaa = 1;
  bool fxaa = true;
  bool lines = true;  // also needs style.linesEnabled
  // One colour per component; empty: from the style (style::componentColours) and the scene's
  // colour rules (Renderer::setScene).
  std::vector<glm::vec3> componentColours;
  // Samples whose degree of visibility is at or below this are not drawn (v also scales opacity).
  float minVisibility = 0.05f;
  // Extra outputs.
  bool wantLayers = false;       // Frame::colourOnly and Frame::linesRgba
  bool wantStrokes = false;      // Frame::lines.strokes (SVG export)
  bool readEmphasis = false;     // Frame::emphasis and Frame::coverage
  bool readLayers = false;       // Frame::sharp (the composite's inputs)
  bool keepLineBuffers = false;  // Frame::lines.priorityIds
  // Take the line samples on another thread while the colour pass draws. Off: one after the
  // other, so that each part's time is its own (benchmarks).
  bool overlapLineSampling = true;
};

// The line passes' result: the ink coverage plus every per-sample array (tests, SVG, statistics).
struct LineResult {
  cv::Mat coverage;  // CV_8UC1, top row first: ink coverage in [0, 255] (alpha of the line colour)
  // Static paths (ids 1..staticPaths), then silhouettes; shared with the renderer, which keeps
  // them while the view holds (never changed once a frame has them).
  std::shared_ptr<const lines::ScreenSamples> samplesShared;
  const lines::ScreenSamples& samples() const;
  std::size_t staticPaths = 0, silhouettePaths = 0;
  std::vector<std::uint8_t> visible;     // depth test against the polygons, filtered along the paths
  std::vector<float> emphasis;           // E at visible samples (0 elsewhere)
  std::vector<float> priorityWidthPx;    // density transfer of E, px at this image height
  std::vector<float> priority;           // per path of `samples`
  std::vector<std::uint32_t> drawOrder;  // paths with visible samples, lowest priority first
  std::vector<float> v;                  // degree of visibility (after hysteresis)
  std::vector<lines::SampleRun> runs;    // what was stroked (runs of one distinct point are not)
  std::size_t strokeCount = 0;           // the runs stroked: of two distinct points or more
  std::vector<io::SvgStroke> strokes;    // per run, in px (with overshoot), when wanted; empty: not stroked
  cv::Mat priorityIds;                   // CV_32S, top row first, when keepLineBuffers
  std::size_t depthVisible = 0;          // samples in front of the polygons' depth, before the filter
  // Gaps closed and slivers dropped along the paths: in `visible`, and in what is drawn (v).
  lines::RunFilterCounts visibilityFilter, drawFilter;
  std::size_t strokePoints = 0, prioritySegments = 0;  // prioritySegments: capsules drawn
  bool reusedView = false;               // samples and their visibility kept from the last frame
  // Wall times in ms (0 for a stage kept from the last frame).
  double silhouetteMs = 0, sampleMs = 0, visibilityMs = 0, priorityMs = 0, densityMs = 0,
         strokeMs = 0, milliseconds = 0;
};

struct Frame {
  cv::Mat image;       // CV_8UC3 BGR: colour with the lines over it
  cv::Mat colourOnly;  // CV_8UC3 BGR (wantLayers)
  cv::Mat linesRgba;   // CV_8UC4 BGRA, straight alpha over transparent (wantLayers)
  cv::Mat colour;      // CV_8UC3 BGR: the colour pass's image
  cv::Mat emphasis;    // CV_32F: E where the model covers the pixel, the weakest E elsewhere
  cv::Mat coverage;    // CV_32F in [0, 1] (readEmphasis)
  SharpLayers sharp;   // readLayers
  LineResult lines;
  bool drewLines = false;
  // colourMs: the colour pass; linesMs: from its end to the lines' end (with overlapped sampling,
  // what of it outlasted the colour pass); compositeMs: lines over colour.
  double colourMs = 0, linesMs = 0, compositeMs = 0, milliseconds = 0;
  double featureLinesMs = 0;  // the scene's feature lines extracted (the first frame with lines, a new crease angle)
  double visibilityMs = 0, shadeMs = 0, colourCompositeMs = 0;  // parts of colourMs
};

// Lines over colour: colour · (1 − a) + lineColour · a per pixel (coverage CV_8UC1 = a · 255;
// lineColour RGB 0..1), premultiplied alpha with one line colour.
cv::Mat compositeLines(const cv::Mat& colourBgr, const cv::Mat& coverage, const glm::vec3& lineColour);
// The line layer alone: BGRA with straight alpha (colour = lineColour where a > 0).
cv::Mat linesLayerRgba(const cv::Mat& coverage, const glm::vec3& lineColour);

}  // namespace sf::frame
