#include "gl_fixture.h"

#include <cmath>
#include <stdexcept>

#include "sf/focus/focus.h"
#include "sf/gl/backend_gl.h"
#include "sf/scene/primitives.h"
#include "sf/style/palette.h"

namespace sf::test {

// The context first: the renderers' GL objects go before it at exit.
std::unique_ptr<gl::Context> GlTest::context_;
std::unique_ptr<frame::Renderer> GlTest::renderers_[2];

const char* backendName(Backend b) { return b == Backend::Gl ? "gl" : "cpu"; }

std::string backendParamName(const ::testing::TestParamInfo<Backend>& p) {
  return p.param == Backend::Gl ? "Gl" : "Cpu";
}

void GlTest::SetUp() {
  if (!context_) {
    auto c = gl::createHeadlessContext();
    ASSERT_TRUE(c.ok()) << c.error().message;
    context_ = std::move(c.value());
  }
  context_->makeCurrent();
}

std::unique_ptr<frame::Renderer> GlTest::makeRenderer(Backend b) {
  if (b == Backend::Cpu) return std::make_unique<frame::Renderer>(frame::makeCpuBackend());
  auto backend = gl::makeBackendGL();  // draws with the shared context, current
  EXPECT_TRUE(backend.ok()) << backend.error().message;
  return backend.ok() ? std::make_unique<frame::Renderer>(std::move(*backend)) : nullptr;
}

frame::Renderer& GlTest::renderer(Backend b, const scene::Scene& s, frame::SceneOptions o) {
  auto& r = renderers_[b == Backend::Gl ? 0 : 1];
  if (!r) r = makeRenderer(b);
  if (!r) throw std::runtime_error("no GL backend");  // makeRenderer said why
  r->setScene(s, std::move(o));
  return *r;
}

frame::FrameSpec GlTest::specFor(const scene::Scene& s, const scene::Camera& cam, int w, int h,
                                 const std::string& focusText) {
  frame::FrameSpec spec;
  spec.camera = cam;
  spec.width = w;
  spec.height = h;
  spec.lines = false;
  spec.componentColours.assign(s.components.size(), glm::vec3(0.9f));
  spec.style.paperTexture = style::PaperTexture::None;
  spec.focus.modelDiameter = s.diameter();
  spec.focus.imageDiameterPx = std::sqrt(static_cast<float>(w * w + h * h));
  spec.focus.viewDir = cam.viewDir();
  if (!focusText.empty()) {
    auto f = focus::parseFocus(focusText);
    EXPECT_TRUE(f.ok()) << focusText;
    if (!f.ok()) return spec;
    auto ff = focus::makeFocusFrame(*f, s, cam, w, h);
    EXPECT_TRUE(ff.ok()) << focusText << ": " << (ff.ok() ? "" : ff.error().message);
    if (ff.ok()) spec.focus = *ff;
  }
  return spec;
}

Result<AuxFrame> renderWithAux(frame::Renderer& r, const frame::FrameSpec& spec) {
  SF_ASSIGN(frame::Frame f, r.render(spec));
  const std::vector<glm::vec3> colours = spec.componentColours.empty()
                                             ? style::componentColours(r.scene(), spec.style, {})
                                             : spec.componentColours;
  SF_ASSIGN(frame::AuxLayers aux, r.backend().readAux({&spec.focus, &spec.style, colours}));
  return AuxFrame{std::move(f), std::move(aux)};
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
