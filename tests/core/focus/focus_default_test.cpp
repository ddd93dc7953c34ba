// A scene without a focus (a model opened alone, a scene file without "focus") is focused at the
// middle of its model, the same in the command line's render and in what the studio shows.
#include <gtest/gtest.h>

#include "sf/focus/focus.h"
#include "sf/frame/frame_setup.h"
#include "sf/scene/primitives.h"

using namespace sf;

namespace {
scene::Scene boxes() {
  scene::Scene s;
  scene::addBox(s, {-1, 0, -1}, {1, 2, 1}, "house");
  scene::addBox(s, {2, 0, -0.5f}, {3, 1, 0.5f}, "shed");
  scene::finalizeScene(s);
  return s;
}
}  // namespace

TEST(FocusOrCentre, NoFocusIsAPointAtTheMiddleOfTheModel) {
  const scene::Scene s = boxes();
  const focus::Focus f = focus::focusOrCentre(std::nullopt, s);
  EXPECT_EQ(f.model, focus::FocusModel::Point3D);
  EXPECT_EQ(f.point, glm::vec3(1.f, 1.f, 0.f));
  // And the render's setup uses it.
  auto setup = frame::resolveSetup(io::SceneFile{}, s, {});
  ASSERT_TRUE(setup.ok()) << setup.error().message;
  EXPECT_EQ(setup->focus, f);
}

TEST(FocusOrCentre, AGivenFocusIsKept) {
  const scene::Scene s = boxes();
  focus::Focus given;
  given.model = focus::FocusModel::Point2D;
  given.point2d = {0.25f, 0.75f};
  EXPECT_EQ(focus::focusOrCentre(given, s), given);
  io::SceneFile sf;
  sf.focus = given;
  auto setup = frame::resolveSetup(sf, s, {});
  ASSERT_TRUE(setup.ok()) << setup.error().message;
  EXPECT_EQ(setup->focus, given);
}
