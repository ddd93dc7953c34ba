// The GL backend's class (private to gl/src): backend_gl.cpp holds the colour pass (Cole §3.2),
// backend_gl_lines.cpp the polygons' depth for the line test, the priority buffer and strokes (§3.3).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <epoxy/gl.h>

#include "sf/colour/colour_effects.h"
#include "sf/frame/backend.h"
#include "sf/gl/context.h"
#include "sf/gl/framebuffer.h"
#include "sf/gl/gpu_scene.h"
#include "sf/gl/shader.h"

namespace sf::gl {

class BackendGL final : public frame::Backend {
 public:
  static Result<std::unique_ptr<frame::Backend>> create(std::unique_ptr<Context> context);
  ~BackendGL() override;

  const char* name() const override { return "gl"; }
  std::string description() const override;
  void setScene(std::shared_ptr<const scene::Scene> s) override;
  int samplesFor(int msaa) const override;

  Status drawVisibility(const frame::View& v) override;
  Status shade(const frame::ShadeInputs& in, frame::ShadeParts parts) override;
  Status composite(const style::Style& st, bool fxaa, bool colourUnchanged, cv::Mat& bgr) override;
  frame::SharpLayers readSharpLayers() override;
  cv::Mat depth() override;
  Result<frame::AuxLayers> readAux(const frame::ShadeInputs& in) override;

  frame::IdBuffer drawPriorityBuffer(std::span<const lines::IdCapsule> capsules) override;
  cv::Mat drawStrokes(const frame::Strokes& s) override;

 private:
  BackendGL() = default;
  struct Targets;
  Targets& targetsFor(int w, int h, int samples);
  unsigned paperTexture(style::PaperTexture kind);
  Result<const Program*> compositeFor(bool fxaa, bool blur, bool paper, const int cubic[4]);
  Result<const Program*> sceneProgram(const std::string& defines);
  // Uniforms and buffers of the scene programs for this view and these inputs.
  Status setSceneUniforms(const frame::ShadeInputs& in, const Program* const* programs, int count);
  // Which vertex array draws the scene: the indexed one (the file's normals), the per-triangle one
  // with face normals, or the per-corner normals of shading.normals = auto.
  enum class Vertices { Indexed, FaceNormals, CornerNormals };
  // The vertex array for this style (the corner normals made and uploaded when first needed);
  // `aux`: for the auxiliary pass, which lights flat faces from dFdx rather than face normals.
  Vertices verticesFor(const style::Style& st, bool aux);
  void drawScene(Vertices v, bool aux, const Program* plain, const Program* textured);
  // The geometry pass's framebuffer when its depth is single-sample and of this view (depth()
  // copies it), else 0.
  unsigned singleSampleGeometry() const;
  void ensureLineTargets(int w, int h);
  unsigned textureArray();
  Status initLines();

  std::unique_ptr<Context> context_;       // first: destroyed after every GL object below
  std::shared_ptr<const scene::Scene> scene_;
  std::unique_ptr<GpuScene> gpu_;          // made on the first draw
  std::optional<float> cornerAngle_;       // the crease angle gpu_'s corner normals were made for
  frame::View view_;
  int drawnSamples_ = 0;                    // samples of the geometry pass drawn last (0: none)
  std::vector<int> sampleCounts_;           // the multisample counts GL supports for RGBA8
  int maxSamples_ = 1;
  std::unique_ptr<Program> down_, blur_;
  std::map<std::string, std::unique_ptr<Program>> composites_, scenePrograms_;
  std::unique_ptr<Targets> targets_;
  std::map<style::PaperTexture, unsigned> paper_;
  unsigned colourSsbo_ = 0, focusSsbo_ = 0, emptyVao_ = 0;
  // Lines.
  std::unique_ptr<Program> itemFill_, priority_, stroke_;
  std::unique_ptr<Framebuffer> depthFbo_, priorityFbo_, strokeFbo_;
  unsigned priVbo_ = 0, priVao_ = 0, strokeVbo_ = 0, strokeIbo_ = 0, strokeVao_ = 0, texArray_ = 0;
};

// A readback of one colour attachment, flipped to top row first.
cv::Mat readTexture(GLuint fbo, int attachment, int w, int h, GLenum format, GLenum type, int cvType);
// A float/vec4 upload to a named buffer (at least 16 bytes).
void upload(unsigned buf, const void* data, std::size_t bytes);

}  // namespace sf::gl
