#include "gl_fixture.h"

#include "sf/scene/primitives.h"

namespace sf::test {

std::unique_ptr<gl::Context> GlTest::context_;
std::unique_ptr<gl::ColourRenderer> GlTest::renderer_;

void GlTest::SetUp() {
  if (!context_) {
    auto c = gl::createHeadlessContext();
    ASSERT_TRUE(c.ok()) << c.error().message;
    context_ = std::move(c.value());
    auto r = gl::ColourRenderer::create();
    ASSERT_TRUE(r.ok()) << r.error().message;
    renderer_ = std::move(r.value());
  }
}

gl::ColourFrameSpec GlTest::specFor(const scene::Scene& s, const scene::Camera& cam, int w, int h) {
  gl::ColourFrameSpec spec;
  spec.camera = cam;
  spec.width = w;
  spec.height = h;
  spec.componentColours.assign(s.components.size(), glm::vec3(0.9f));
  spec.style.paperTexture = style::PaperTexture::None;
  spec.focus.modelDiameter = s.diameter();
  spec.focus.imageDiameterPx = std::sqrt(static_cast<float>(w * w + h * h));
  spec.focus.viewDir = cam.viewDir();
  return spec;
}

scene::Scene rowOfBoxes() {
  scene::Scene s;
  scene::addGrid(s, {-1.f, 0.f, -1.5f}, {11.f, 0.f, 1.5f}, 4, 2, "ground");
  const glm::vec3 colours[5] = {{0.9f, 0.2f, 0.2f}, {0.2f, 0.7f, 0.2f}, {0.2f, 0.3f, 0.9f},
                                {0.9f, 0.8f, 0.1f}, {0.8f, 0.2f, 0.8f}};
  for (int i = 0; i < 5; ++i) {
    float x = static_cast<float>(i) * 2.2f;
    scene::addBox(s, {x, 0.f, -0.8f}, {x + 1.6f, 1.2f + 0.3f * static_cast<float>(i % 2), 0.8f},
                  "box_" + std::string(1, static_cast<char>('a' + i)), colours[i]);
  }
  scene::finalizeScene(s);
  return s;
}

scene::Scene checkerboard(int cells) {
  scene::Scene s;
  scene::addGrid(s, {0.f, 0.f, 0.f}, {10.f, 0.f, 10.f}, cells, cells, "cell", true);
  scene::finalizeScene(s);
  return s;
}

}  // namespace sf::test
