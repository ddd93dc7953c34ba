// A GL context and colour renderer shared by the tests of one process, plus small scenes.
#pragma once

#include <memory>

#include <gtest/gtest.h>

#include "sf/gl/colour_renderer.h"
#include "sf/gl/context.h"
#include "sf/scene/scene.h"

namespace sf::test {

class GlTest : public ::testing::Test {
 protected:
  void SetUp() override;
  gl::ColourRenderer& renderer() { return *renderer_; }
  // A frame spec for scene `s` with camera `cam`, default style, every component white-ish.
  gl::ColourFrameSpec specFor(const scene::Scene& s, const scene::Camera& cam, int w, int h);

  static std::unique_ptr<gl::Context> context_;
  static std::unique_ptr<gl::ColourRenderer> renderer_;
};

// A row of five coloured boxes standing on a ground plate, spread along X.
scene::Scene rowOfBoxes();
// A flat checkerboard of cells x cells components in the XZ plane, [0, 10] x [0, 10].
scene::Scene checkerboard(int cells);

}  // namespace sf::test
