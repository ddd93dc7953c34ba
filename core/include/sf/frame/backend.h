// Where a stylized-focus frame is rasterised (Cole et al. 2006, §3.2–3.3). The frame's algorithm
// is written once, in sf/frame/renderer.h; it draws through a Backend, chosen once, when it is
// made (sf/backends/open_backend.h): the CPU backend of core (core/src/frame/backend_cpu.cpp: the
// visibility buffer, shading, blur pyramid and composite of core/colour, the id and stroke
// rasterisers of core/lines; no GL, no EGL), or the OpenGL one of gl/ (framebuffers, programs,
// draws and read-backs only). No pass asks which one it runs on.
//
// A backend keeps each stage's result for the next stage and the next frame: a frame whose view
// is unchanged skips stage 1, one whose lighting is unchanged asks stage 2 for emphasis only.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <opencv2/core.hpp>

#include "sf/base/result.h"
#include "sf/focus/focus.h"
#include "sf/lines/id_image.h"
#include "sf/lines/screen_samples.h"
#include "sf/lines/stroke_raster.h"
#include "sf/scene/camera.h"
#include "sf/scene/scene.h"
#include "sf/style/style.h"

namespace sf::frame {

// The view a frame is drawn for: camera, image size and samples per pixel (1, 2 or 4 at GL's
// standard positions; sf/frame/frame_spec.h says how msaa maps to them).
struct View {
  scene::Camera camera;
  int width = 1280, height = 720;
  int samples = 1;
  glm::mat4 viewProjection() const;
  bool operator==(const View&) const;
};

// What stage 2 shades.
enum ShadeParts : std::uint8_t {
  kShadeColour = 1,    // the lit colour (premultiplied by coverage)
  kShadeEmphasis = 2,  // E (Cole §3.1) per pixel
  kShadeAll = 3,
};

struct ShadeInputs {
  const focus::FocusFrame* focus = nullptr;
  const style::Style* style = nullptr;
  std::span<const glm::vec3> componentColours;  // one per component
};

// The sharp layers after stage 2 (read back for tests and for --emphasis-out).
struct SharpLayers {
  cv::Mat colour;    // CV_8UC4 RGBA, premultiplied by coverage, top row first
  cv::Mat emphasis;  // CV_32FC2 (E x coverage, coverage) after a resolve
};

// Per pixel centre, from a single-sample pass: for picking a focus and for tests.
struct AuxLayers {
  cv::Mat exactEmphasis;  // CV_32F: E, NaN on the background
  cv::Mat positions;      // CV_32FC3: world position, 0 on the background
  cv::Mat ids;            // CV_32S: component + 1, 0 on the background
};

// An id image as a backend drew it (CV_32SC1; GL's read-back is bottom row first).
struct IdBuffer {
  cv::Mat ids;
  bool bottomUp = false;
  lines::IdImageView view() const;
  cv::Mat topDown() const;  // CV_32SC1, top row first (a copy only where bottomUp)
};

// Strokes: stroke k is points[start[k] .. start[k + 1]); textures by index into
// style::lineTextureNames(), one tile every periodPx along the stroke.
struct Strokes {
  std::span<const lines::StrokePoint> points;
  std::span<const std::uint32_t> start;
  int strongTexture = 0, weakTexture = 0;
  float periodPx = 128.f;
};

// The work a backend did, counted (not timed): tests check what a change redid.
struct BackendCounts {
  long visibilityPasses = 0;  // stage 1: geometry rasterised (one per sample position)
  long colourShades = 0;      // stage 2 with kShadeColour
  long emphasisShades = 0;    // stage 2 with kShadeEmphasis
  long colourLevelBuilds = 0;  // the blur pyramid's colour levels built
  long composites = 0;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual const char* name() const = 0;           // "cpu" or "gl"
  virtual std::string description() const = 0;    // e.g. "OpenGL 4.5 (NVIDIA ...)"

  // The polygons, components and textures every later pass draws. The scene must outlive the
  // backend's use of it (the renderer owns it).
  virtual void setScene(std::shared_ptr<const scene::Scene> s) = 0;
  // The samples per pixel a request for msaa gets here (1 for msaa <= 1).
  virtual int samplesFor(int msaa) const = 0;

  // --- the colour pass (§3.2) ---
  // 1. What each pixel (each sample) sees, for this view.
  virtual Status drawVisibility(const View& v) = 0;
  // 2. The sharp layers from stage 1: lit colour and/or E.
  virtual Status shade(const ShadeInputs& in, ShadeParts parts) = 0;
  // 3. The blur pyramid and the composite (blur B(E), desaturation D(E), fade F(E), paper) into
  // `bgr` (CV_8UC3, top row first). colourUnchanged: stage 2 redid only E since the last call,
  // so the pyramid's colour levels may be kept.
  virtual Status composite(const style::Style& st, bool fxaa, bool colourUnchanged, cv::Mat& bgr) = 0;
  virtual SharpLayers readSharpLayers() = 0;
  // The polygons' window depth at pixel centres (CV_32F, top row first; 1 = background), drawn
  // with glPolygonOffset(1, 1): what the line samples are depth-tested against.
  virtual cv::Mat depth() = 0;
  virtual Result<AuxLayers> readAux(const ShadeInputs& in) = 0;

  // --- the line passes (§3.3) ---
  // Capsules in order (later overwrite), no depth test.
  virtual IdBuffer drawPriorityBuffer(std::span<const lines::IdCapsule> capsules) = 0;
  // Ink coverage (CV_8UC1, top row first), strokes combined with MAX.
  virtual cv::Mat drawStrokes(const Strokes& s) = 0;

  const BackendCounts& counts() const { return counts_; }

 protected:
  BackendCounts counts_;
};

// The CPU backend of core (core/src/frame/backend_cpu.cpp).
std::unique_ptr<Backend> makeCpuBackend();

}  // namespace sf::frame
