// The whole stylized frame (Cole et al. 2006, §3.2): the colour pass (ColourRenderer) and the
// line passes (LineRenderer), composited: image = colour · (1 − a) + line colour · a, with a the
// lines' ink coverage (premultiplied alpha; one line colour per style). Optionally the layers
// apart (the lines as straight-alpha RGBA over transparent, for PNG) and the stroked paths for
// SVG export.
#pragma once

#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/gl/colour_renderer.h"
#include "sf/gl/line_renderer.h"

namespace sf::gl {

struct FrameSpec {
  scene::Camera camera;
  focus::FocusFrame focus;
  style::Style style;
  std::vector<glm::vec3> componentColours;
  int width = 1280, height = 720;
  int msaa = 1;      // colour pass anti-aliasing (1 + fxaa: the interactive setting)
  bool fxaa = true;
  bool lines = true;          // also needs style.linesEnabled
  bool wantLayers = false;    // fill Frame::colourOnly and Frame::linesRgba
  bool wantStrokes = false;   // fill Frame::lines.strokes (SVG export)
  bool readEmphasis = false;  // ColourFrameSpec::readEmphasis
  bool temporal = true;       // hysteresis across render() calls (style lines.hysteresis)
  Raster idRaster = Raster::Auto;      // where the item and priority buffers are rasterised
  Raster colourRaster = Raster::Auto;  // where the colour pass's polygons are (ColourFrameSpec::raster)
  // Sample the lines on another thread while the colour pass draws (LineRenderer::sample). Off:
  // one after the other, so that each part's time is its own (benchmarks).
  bool overlapLineSampling = true;
};

struct Frame {
  cv::Mat image;       // CV_8UC3 BGR: colour with the lines over it
  cv::Mat colourOnly;  // CV_8UC3 BGR (wantLayers)
  cv::Mat linesRgba;   // CV_8UC4 BGRA, straight alpha over transparent (wantLayers)
  ColourFrame colour;  // the colour pass (its image is the colour-only layer)
  LineFrameResult lines;
  bool drewLines = false;
  // colourMs: the colour pass alone; linesMs: from its end to the lines' end (with the overlapped
  // sampling, what of it outlasted the colour pass); compositeMs: lines over colour.
  double colourMs = 0, linesMs = 0, compositeMs = 0, milliseconds = 0;
};

class FrameRenderer {
 public:
  static Result<std::unique_ptr<FrameRenderer>> create();
  ~FrameRenderer();

  // Uploads the scene to both renderers and extracts its feature lines (line cache in cacheDir).
  void setScene(const scene::Scene& s, float creaseAngleDeg = 35.f, const std::filesystem::path& cacheDir = {});
  bool hasScene() const { return colour_->hasScene(); }
  Result<Frame> render(const FrameSpec& spec);

  ColourRenderer& colour() { return *colour_; }
  LineRenderer& lines() { return *lines_; }

 private:
  FrameRenderer() = default;
  std::unique_ptr<ColourRenderer> colour_;
  std::unique_ptr<LineRenderer> lines_;
};

// colour · (1 − a) + lineColour · a per pixel (coverage CV_8UC1 = a · 255; lineColour RGB 0..1).
cv::Mat compositeLines(const cv::Mat& colourBgr, const cv::Mat& coverage, const glm::vec3& lineColour);
// The line layer alone: BGRA with straight alpha (colour = lineColour where a > 0).
cv::Mat linesLayerRgba(const cv::Mat& coverage, const glm::vec3& lineColour);

}  // namespace sf::gl
