// What the GL tests share: one GL context per process, a frame renderer (sf/frame/renderer.h) on
// either backend — the GL twin on that context, or the CPU one — and small scenes.
#pragma once

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "sf/base/result.h"
#include "sf/frame/renderer.h"
#include "sf/gl/context.h"
#include "sf/scene/scene.h"

namespace sf::test {

// The two backends a frame draws through (sf/frame/backend.h).
enum class Backend { Gl, Cpu };
// "gl" or "cpu", as frame::Backend::name() says it.
const char* backendName(Backend b);
// Test names for a suite parameterised over Backend: "Gl", "Cpu".
std::string backendParamName(const ::testing::TestParamInfo<Backend>& p);

class GlTest : public ::testing::Test {
 protected:
  void SetUp() override;  // the shared context, made current
  // The process's renderer on backend b (made on first use), its scene set to s: nothing kept
  // from an earlier frame.
  frame::Renderer& renderer(Backend b, const scene::Scene& s, frame::SceneOptions o = {});
  // A renderer of its own on backend b (the GL one on the shared context).
  static std::unique_ptr<frame::Renderer> makeRenderer(Backend b);
  // A spec of the colour pass alone (lines off) for scene `s` with camera `cam`, the default
  // style without paper, every component white-ish, and `focusText` (focus::parseFocus; empty: a
  // 3D focus at the origin).
  frame::FrameSpec specFor(const scene::Scene& s, const scene::Camera& cam, int w, int h,
                           const std::string& focusText = "");

  static std::unique_ptr<gl::Context> context_;
  static std::unique_ptr<frame::Renderer> renderers_[2];
};

// A frame with the per-pixel layers of its view at pixel centres (Backend::readAux, after it):
// exact E, world positions and component ids.
struct AuxFrame {
  frame::Frame frame;
  frame::AuxLayers aux;
};
Result<AuxFrame> renderWithAux(frame::Renderer& r, const frame::FrameSpec& spec);

// A row of five coloured boxes standing on a ground plate, spread along X.
scene::Scene rowOfBoxes();
// A flat checkerboard of cells x cells components in the XZ plane, [0, 10] x [0, 10].
scene::Scene checkerboard(int cells);

}  // namespace sf::test
