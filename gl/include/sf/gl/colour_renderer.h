// The stylized-focus colour pipeline (Cole et al. 2006, §3.2) on OpenGL 4.5:
//   1. geometry pass (MSAA): lit model colour + per-pixel emphasis E;
//   2. resolve; a half-resolution pyramid of three Gaussian-blurred copies (skipped when the
//      style never blurs);
//   3. composite: blur B(E) from the two nearest levels, desaturation D(E), fade F(E), paper.
// An optional 1-sample auxiliary pass returns exact per-pixel E, world positions and component
// ids (for tests, picking a focus at a pixel, and the CPU reference comparison).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/base/result.h"
#include "sf/focus/focus.h"
#include "sf/scene/camera.h"
#include "sf/scene/scene.h"
#include "sf/style/style.h"

namespace sf::gl {

class GpuScene;
class Framebuffer;
class Program;

struct ColourFrameSpec {
  scene::Camera camera;
  focus::FocusFrame focus;
  style::Style style;
  std::vector<glm::vec3> componentColours;  // one per component (style::componentColours)
  int width = 1280;
  int height = 720;
  int msaa = 4;            // samples for anti-aliasing (1 = off)
  bool readEmphasis = false;  // fill ColourFrame::emphasis
  bool readAux = false;       // fill positions, ids and exactEmphasis (extra 1-sample pass)
  bool readColourLayer = false;  // fill ColourFrame::colourPremultiplied (for line overlays)
};

struct ColourFrame {
  cv::Mat image;          // CV_8UC3, BGR, top row first
  cv::Mat emphasis;       // CV_32F: E where the model covers the pixel, the weakest E elsewhere
  cv::Mat coverage;       // CV_32F in [0, 1], with emphasis
  cv::Mat exactEmphasis;  // CV_32F, aux pass: E at pixel centres, NaN on the background
  cv::Mat positions;      // CV_32FC3, aux pass: world position at pixel centres
  cv::Mat ids;            // CV_32S, aux pass: component + 1, 0 on the background
  double milliseconds = 0;  // GPU work of the colour pass, glFinish'ed
};

class ColourRenderer {
 public:
  // Needs a current GL 4.5 context; compiles the shaders.
  static Result<std::unique_ptr<ColourRenderer>> create();
  ~ColourRenderer();

  void setScene(const scene::Scene& s);
  bool hasScene() const { return gpu_ != nullptr; }
  Result<ColourFrame> render(const ColourFrameSpec& spec);

 private:
  ColourRenderer();
  struct Targets;
  Targets& targetsFor(int w, int h, int msaa);
  unsigned paperTexture(const std::string& kind);

  std::unique_ptr<GpuScene> gpu_;
  std::unique_ptr<Program> scene_, down_, blur_, composite_;
  std::unique_ptr<Targets> targets_;
  std::map<std::string, unsigned> paper_;
  unsigned colourSsbo_ = 0, focusSsbo_ = 0, emptyVao_ = 0;
};

}  // namespace sf::gl
