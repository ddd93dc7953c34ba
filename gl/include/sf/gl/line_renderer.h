// Feature lines on OpenGL 4.5 (Cole et al. 2006, §3.2–3.3; DESIGN.md 3D pipeline steps 2, 3, 5, 6):
//   1. samples: static paths (once-per-model feature lines) and this view's silhouettes, walked at
//      a fixed screen spacing on the CPU (sf::lines::sampleScreenPaths);
//   2. item buffer (R32UI): polygons as ID 0 with polygon offset, then the paths as 1-px line
//      strips through their samples with their IDs, depth-tested with a relative view-depth bias;
//      read back, and a sample is visible where its ID lies in its 3x3 neighbourhood
//      (lines::testItemBuffer, radius 1). Only the pieces of path next to a sample that lies in
//      front of the polygons' depth are drawn: the others can neither be seen nor hide a line;
//   3. priority buffer (R32UI, no depth test): the visible segments as capsules of the width the
//      density transfer gives E, lowest priority first; read back; degree of visibility v per
//      sample in a w x w window (lines::degreeOfVisibility), with per-path hysteresis;
//   4. strokes: the runs with v above a threshold as anti-aliased triangle strips: width, opacity
//      (x v), texture (two layers of a texture array mixed by E, along the arc length) and
//      overshoot (path ends extended along their tangent), each a transfer function of E.
// Steps 2-4 rasterise on GL or on the CPU (Raster, sf/gl/raster.h; the CPU on a software GL, where it is
// faster). Step 1 uses no GL and may run on another thread (sample()).
// The result is a one-channel ink-coverage layer (premultiplied by construction: the line colour
// is one colour) plus every per-sample array, for the tests, the SVG export and the compositor.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/base/result.h"
#include "sf/gl/raster.h"
#include "sf/focus/focus.h"
#include "sf/io/svg_lines.h"
#include "sf/lines/feature_edges.h"
#include "sf/lines/screen_samples.h"
#include "sf/lines/silhouettes.h"
#include "sf/lines/stroke_raster.h"
#include "sf/lines/visibility.h"
#include "sf/scene/camera.h"
#include "sf/scene/scene.h"
#include "sf/style/style.h"

namespace sf::gl {

class GpuScene;
class Program;
class Framebuffer;

// LineFrameSpec::idRaster: where the item buffer's lines, the priority buffer and the strokes
// are rasterised (sf/gl/raster.h): by the GL passes or by the CPU (lines::drawDepthTestedLines,
// drawCapsules, drawStrokes — the passes' CPU references, banded over threads). tests/gl_lines
// checks the two agree.

struct LineFrameSpec {
  scene::Camera camera;
  focus::FocusFrame focus;
  style::Style style;  // lines.* and line_* parameters
  int width = 1280;
  int height = 720;
  // Samples whose degree of visibility is at or below this are not drawn (v also scales opacity).
  float minVisibility = 0.05f;
  // Apply the style's lines.hysteresis (per-path v remembered between render() calls).
  bool temporal = true;
  bool keepBuffers = false;  // fill LineFrameResult::itemIds / priorityIds (CV_32S, top row first)
  bool wantStrokes = false;  // fill LineFrameResult::strokes (for SVG export)
  // A single-sample framebuffer of this size whose depth already holds the scene (drawn with
  // glPolygonOffset(1, 1) by the same scene.vert): copied instead of drawing the polygons again.
  unsigned sceneDepthFramebuffer = 0;
  // Or the same depth on the CPU (width * height window depths, top row first: the colour pass's
  // CPU visibility buffer). Used by the CPU rasterisers; the GL ones draw the polygons instead.
  const float* sceneDepth = nullptr;
  Raster idRaster = Raster::Auto;
};

struct LineFrameResult {
  cv::Mat coverage;  // CV_8UC1, top row first: ink coverage in [0, 255] (alpha of the line colour)
  lines::ScreenSamples samples;         // static paths (ids 1..staticPaths), then silhouettes
  std::size_t staticPaths = 0, silhouettePaths = 0;
  std::vector<std::uint8_t> visible;    // item-buffer test
  std::vector<float> emphasis;          // E at visible samples (0 elsewhere)
  std::vector<float> priorityWidthPx;   // density transfer of E, px at this image height
  std::vector<float> priority;          // per path of `samples`
  std::vector<std::uint32_t> drawOrder; // indices of the paths with visible samples, lowest priority first
  std::vector<float> v;                 // degree of visibility (after hysteresis)
  std::vector<lines::SampleRun> runs;   // what was stroked
  std::vector<io::SvgStroke> strokes;   // the stroked runs in px (with overshoot), when wanted
  cv::Mat itemIds, priorityIds;         // when keepBuffers
  bool cpuRaster = false;               // item lines, priority buffer and strokes were drawn on the CPU (Raster)
  std::size_t itemPaths = 0;            // paths drawn into the item buffer (not culled by depth)
  std::size_t itemSegments = 0;         // sample-to-sample segments drawn into the item buffer
  std::size_t itemCandidates = 0;       // samples in front of the polygons' depth (the rest are hidden)
  std::size_t strokeVertices = 0, prioritySegments = 0;  // prioritySegments: capsules drawn
  // Wall times in ms (each GL pass ends with its read-back, so they are synchronous).
  double silhouetteMs = 0, sampleMs = 0, itemMs = 0, itemTestMs = 0, priorityMs = 0, densityMs = 0,
         strokeMs = 0, milliseconds = 0;
  double itemFillMs = 0, itemCullMs = 0, itemLinesMs = 0;  // parts of itemMs: polygons + depth read, cull, lines + id read
};

// Step 1 of a frame, CPU only: this view's silhouettes and every path's screen samples.
struct LineSamples {
  lines::SilhouetteLines silhouettes;
  lines::ScreenSamples samples;  // static paths (ids 1..staticPaths), then silhouettes
  std::uint32_t staticPaths = 0;
  int width = 0, height = 0;     // the image they were taken for
  double silhouetteMs = 0, sampleMs = 0;
};

class LineRenderer {
 public:
  // Needs a current GL 4.5 context; compiles the shaders and builds the line-texture array.
  static Result<std::unique_ptr<LineRenderer>> create();
  ~LineRenderer();

  // Uploads the polygons (occluders in the item buffer) and extracts the scene's feature lines with
  // this crease angle, through the line cache in `cacheDir` (none when empty).
  void setScene(const scene::Scene& s, float creaseAngleDeg = 35.f,
                const std::filesystem::path& cacheDir = {});
  // The same with feature lines given (tests: synthetic paths over any occluders).
  void setScene(const scene::Scene& s, lines::FeatureLines featureLines);
  bool hasScene() const { return polygons_ != nullptr; }
  const lines::FeatureLines& featureLines() const { return lines_; }
  // Forgets the per-path hysteresis state (a cut, another camera).
  void resetHistory();

  Result<LineFrameResult> render(const LineFrameSpec& spec);
  // The same in two steps. sample() uses no GL, so it may run on another thread while this
  // thread's context draws something else (FrameRenderer overlaps it with the colour pass); call
  // nothing else on this renderer meanwhile. render() then takes its result for the same spec.
  LineSamples sample(const LineFrameSpec& spec);
  Result<LineFrameResult> render(const LineFrameSpec& spec, LineSamples prepared);
  // The context's GL_RENDERER is a software rasteriser (Raster::Auto picks the CPU there).
  bool softwareGl() const { return softwareGl_; }

 private:
  LineRenderer();
  void selectPaths(std::uint8_t kindMask);
  unsigned textureArray();
  const std::vector<lines::StrokeTexture>& cpuTextures();  // the same textures' mip chains, for the CPU

  std::unique_ptr<scene::Scene> polygons_;  // the mesh, for gpu_ (made on first use)
  std::unique_ptr<GpuScene> gpu_;
  lines::FeatureLines lines_;
  lines::LinePaths active_;                 // static paths of the enabled kinds
  std::vector<std::uint32_t> activeOfAll_;  // index in lines_.paths -> index in active_ (~0u: off)
  int activeMask_ = -1;
  lines::PathHysteresis history_;
  std::unique_ptr<Program> itemFill_, itemLine_, priority_, stroke_;
  std::unique_ptr<Framebuffer> itemFbo_, priorityFbo_, strokeFbo_;
  bool softwareGl_ = false;
  std::vector<lines::StrokeTexture> cpuTextures_;
  unsigned itemVbo_ = 0, itemIbo_ = 0, itemVao_ = 0;
  unsigned priVbo_ = 0, priVao_ = 0, strokeVbo_ = 0, strokeIbo_ = 0, strokeVao_ = 0, texArray_ = 0;
};

// The style's static kinds (lines.creases, boundaries, borders, authored) as an EdgeKind mask.
std::uint8_t enabledKinds(const style::Style& st);
// Pixel-sized line parameters are defined at 720 lines: this image's factor.
inline float lineScale(int height) { return static_cast<float>(height) / 720.f; }

}  // namespace sf::gl
