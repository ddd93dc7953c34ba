// The stylized-focus colour pipeline (Cole et al. 2006, §3.2) on OpenGL 4.5:
//   1. geometry pass (MSAA): lit model colour + per-pixel emphasis E;
//   2. resolve; three Gaussian-blurred copies, each at the coarsest resolution (full, 1/2, 1/4)
//      whose upsampling stays below its sigma (skipped when the style never blurs);
//   3. composite: blur B(E) from the two nearest levels, desaturation D(E), fade F(E), paper.
// An optional 1-sample auxiliary pass returns exact per-pixel E, world positions and component
// ids (for tests, picking a focus at a pixel, and the CPU reference comparison).
// On a software GL the geometry pass runs on the CPU instead (ColourFrameSpec::raster): the
// triangles into a visibility buffer, then shaded once per pixel (core/render), 3-5x faster than
// llvmpipe's general pipeline; the GL pass stays the path on a GPU.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/base/result.h"
#include "sf/colour/colour_composite.h"
#include "sf/focus/focus.h"
#include "sf/gl/raster.h"
#include "sf/colour/shade_layers.h"
#include "sf/colour/triangle_raster.h"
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
  // Anti-aliasing: MSAA samples (1 = none), or FXAA in the composite (cheap; llvmpipe pays
  // about 3.5x for 4x MSAA on a 250K-triangle frame). FXAA applies only when msaa == 1.
  int msaa = 1;
  bool fxaa = true;
  bool readEmphasis = false;  // fill ColourFrame::emphasis
  bool readAux = false;       // fill positions, ids and exactEmphasis (extra 1-sample pass)
  bool readLayers = false;    // fill sharpPremultiplied + emphasisTimesCoverage (the composite's inputs)
  bool timeStages = false;    // glFinish after each stage and fill the *Ms fields
  // Where the geometry pass rasterises. The CPU takes 1, 2 or 4 samples (the count GL would give
  // msaa; llvmpipe has 4 only), one pass per sample position at GL's positions; other counts run
  // the GL pass (ColourFrame::cpuRaster says which ran). The blur pyramid and composite follow:
  // on the CPU for Cpu, and for Auto on a software GL; on GL for Gl.
  Raster raster = Raster::Auto;
};

struct ColourFrame {
  cv::Mat image;          // CV_8UC3, BGR, top row first
  cv::Mat emphasis;       // CV_32F: E where the model covers the pixel, the weakest E elsewhere
  cv::Mat coverage;       // CV_32F in [0, 1], with emphasis
  cv::Mat sharpPremultiplied;     // CV_32FC4 RGBA, readLayers: the composite's sharp input
  cv::Mat emphasisTimesCoverage;  // CV_32F, readLayers
  cv::Mat exactEmphasis;  // CV_32F, aux pass: E at pixel centres, NaN on the background
  cv::Mat positions;      // CV_32FC3, aux pass: world position at pixel centres
  cv::Mat ids;            // CV_32S, aux pass: component + 1, 0 on the background
  bool cpuRaster = false;     // the geometry pass ran on the CPU (ColourFrameSpec::raster)
  bool cpuComposite = false;  // the blur pyramid and composite did (always with cpuRaster)
  double milliseconds = 0;  // the whole colour pass including read-back, glFinish'ed
  // Stage times (filled when ColourFrameSpec::timeStages; each stage ends with glFinish).
  double geometryMs = 0, blurMs = 0, compositeMs = 0, readbackMs = 0;
  // Parts of geometryMs when it ran on the CPU: transform + bin + raster, and the shading (with
  // the resolve), each summed over the sample passes.
  double rasterMs = 0, shadeMs = 0;
};

class ColourRenderer {
 public:
  // Needs a current GL 4.5 context; compiles the shaders.
  static Result<std::unique_ptr<ColourRenderer>> create();
  ~ColourRenderer();

  void setScene(const scene::Scene& s);
  bool hasScene() const { return cpuScene_ != nullptr; }
  Result<ColourFrame> render(const ColourFrameSpec& spec);

  // The single-sample framebuffer whose depth attachment holds the last render()'s scene depth
  // (drawn with glPolygonOffset(1, 1), as the line renderer's item fill), or 0 when the last
  // frame was multisampled. The line renderer copies it instead of drawing the polygons again.
  unsigned sceneDepthFramebuffer() const;
  // The last render()'s visibility buffer (its depth as the GL pass writes it, top row first)
  // when its geometry pass ran on the CPU, else nullptr.
  const colour::VisibilityBuffer* cpuVisibility() const { return lastCpu_ ? &vis_ : nullptr; }

 private:
  ColourRenderer();
  struct Targets;
  Targets& targetsFor(int w, int h, int msaa);
  unsigned paperTexture(style::PaperTexture kind);
  // The composite program for one combination of compile-time features (built on first use).
  Result<const Program*> compositeFor(bool fxaa, bool blur, bool paper, const int cubic[4]);
  // scene.vert + scene_colour.frag with these #defines (compiled once, then cached).
  Result<const Program*> sceneProgram(const std::string& defines);

  bool cpuRasterFor(const ColourFrameSpec& spec, int msaa) const;
  int samplesFor(int msaa) const;  // the samples GL would give a target asked for msaa
  Result<ColourFrame> renderOnCpu(const ColourFrameSpec& spec, const glm::mat4& viewProj, int msaa,
                                  std::chrono::steady_clock::time_point t0);

  std::unique_ptr<GpuScene> gpu_;
  // The scene: the mesh, components and textures (a copy: the caller's scene may go; the GL copy
  // gpu_ is made from it on the first GL frame), what CPU shading needs of them, and the CPU
  // pass's per-frame buffers, kept between frames.
  std::unique_ptr<scene::Scene> cpuScene_;
  std::unique_ptr<colour::SceneShading> shading_;
  colour::TriangleRasteriser rasteriser_;
  colour::VisibilityBuffer vis_;
  colour::ShadedLayers layers_;
  colour::VisibilityBuffer sampleVis_;    // one sample position's pass (msaa > 1)
  colour::ShadedLayers sampleLayers_;
  colour::ColourComposite composite_;
  bool software_ = false, lastCpu_ = false;
  std::vector<int> sampleCounts_;  // the multisample counts GL supports for RGBA8
  std::unique_ptr<Program> down_, blur_;
  std::map<std::string, std::unique_ptr<Program>> composites_, scenePrograms_;
  std::unique_ptr<Targets> targets_;
  std::map<style::PaperTexture, unsigned> paper_;
  unsigned colourSsbo_ = 0, focusSsbo_ = 0, emptyVao_ = 0;
};

}  // namespace sf::gl
