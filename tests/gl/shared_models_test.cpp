// The real models of ../shared/assets load upright and render framed.
#include <opencv2/imgproc.hpp>

#include "gl_fixture.h"
#include "sf/scene/camera.h"
#include "sf/scene/load_model.h"
#include "test_support.h"

using namespace sf;

namespace {
struct Case {
  const char* asset;
  test::Backend backend;
};
class SharedModels : public test::GlTest, public ::testing::WithParamInterface<Case> {};
}  // namespace

TEST_P(SharedModels, LoadsUprightAndRendersFramed) {
  SF_REQUIRE_SHARED_ASSET(path, GetParam().asset);
  auto s = scene::loadModel(path);
  ASSERT_TRUE(s.ok()) << s.error().message;
  // Upright: these buildings and the ship are longer than they are tall, so after the up-axis
  // conversion Y is not the longest extent (Fallingwater or the temple on its side fail this).
  glm::vec3 sz = s->bounds.size();
  EXPECT_LT(sz.y, std::max(sz.x, sz.z)) << "model lies on its side: size " << sz.x << " x " << sz.y << " x " << sz.z;
  const int W = 320, H = 180;
  scene::Camera cam = scene::frameScene(*s, static_cast<float>(W) / H);
  EXPECT_GT(cam.eye.y, s->bounds.centre().y) << "the automatic view looks from above";
  auto spec = specFor(*s, cam, W, H);
  spec.componentColours.clear();  // the style's, as a command would give them
  spec.focus.model = focus::FocusModel::Point3D;
  spec.focus.point = s->bounds.centre();
  auto f = test::renderWithAux(renderer(GetParam().backend, *s), spec);
  ASSERT_TRUE(f.ok()) << f.error().message;
  cv::Rect box = cv::boundingRect(f->aux.ids > 0);
  // Framed: the model fills the frame in one direction (the fit is to its own vertices, with a 6%
  // margin), and touches no border.
  EXPECT_GT(std::max(box.width / static_cast<double>(W), box.height / static_cast<double>(H)), 0.8);
  EXPECT_GT(box.x, 0);
  EXPECT_GT(box.y, 0);
  EXPECT_LT(box.x + box.width, W);
  EXPECT_LT(box.y + box.height, H);
  test::dumpImages("render", f->frame.image);
}

namespace {
std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* asset : {"models/architecture/dpix_fallingwater.dae", "models/architecture/0ad_seleucids_wonder.obj",
                            "models/architecture/AC14-FZK-Haus_named.obj", "models/mechanical/fg_CG-57_cruiser_named.obj"})
    for (test::Backend b : {test::Backend::Gl, test::Backend::Cpu}) out.push_back({asset, b});
  return out;
}
}  // namespace

INSTANTIATE_TEST_SUITE_P(Assets, SharedModels, ::testing::ValuesIn(cases()), [](const auto& param) {
  std::string n = std::filesystem::path(param.param.asset).stem().string();
  for (char& c : n) if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n + (param.param.backend == test::Backend::Gl ? "_Gl" : "_Cpu");
});
