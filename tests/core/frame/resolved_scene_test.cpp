// --save-scene: the resolved scene, saved and loaded back (from another folder), resolves to the
// same camera, focus, size and style as the render that saved it; and the focus a scene without
// one resolves to.
#include <gtest/gtest.h>

#include "sf/focus/focus.h"
#include "sf/frame/frame_setup.h"
#include "sf/scene/primitives.h"
#include "test_support.h"

using namespace sf;
namespace fs = std::filesystem;

namespace {
scene::Scene boxes() {
  scene::Scene s;
  scene::addBox(s, {-1, 0, -1}, {1, 2, 1}, "house");
  scene::addBox(s, {2, 0, -0.5f}, {3, 1, 0.5f}, "shed");
  scene::finalizeScene(s);
  return s;
}

// Saves the resolved scene under `folder`, loads it back and resolves it with no overrides.
frame::RenderSetup roundTrip(const io::SceneFile& loaded, const frame::Overrides& o, const fs::path& folder,
                             io::SceneFile* reloaded = nullptr) {
  const scene::Scene s = boxes();
  auto setup = frame::resolveSetup(loaded, s, o);
  EXPECT_TRUE(setup.ok()) << setup.error().message;
  if (!setup.ok()) return {};
  const fs::path path = folder / "saved.json";
  EXPECT_TRUE(io::saveSceneFile(path, frame::resolvedSceneFile(loaded, *setup, o)).ok());
  auto back = io::loadSceneFile(path);
  EXPECT_TRUE(back.ok()) << back.error().message;
  if (!back.ok()) return {};
  if (reloaded) *reloaded = *back;
  auto again = frame::resolveSetup(*back, s, {});
  EXPECT_TRUE(again.ok()) << again.error().message;
  if (!again.ok()) return {};
  // What the render drew, against what the saved scene draws.
  EXPECT_EQ(again->camera.eye, setup->camera.eye);
  EXPECT_EQ(again->camera.target, setup->camera.target);
  EXPECT_EQ(again->camera.up, setup->camera.up);
  EXPECT_FLOAT_EQ(again->camera.fovYDeg, setup->camera.fovYDeg);
  EXPECT_FLOAT_EQ(again->camera.nearPlane, setup->camera.nearPlane);
  EXPECT_FLOAT_EQ(again->camera.farPlane, setup->camera.farPlane);
  EXPECT_EQ(again->focus, setup->focus) << focus::focusToString(again->focus) << " vs " << focus::focusToString(setup->focus);
  EXPECT_EQ(again->width, setup->width);
  EXPECT_EQ(again->height, setup->height);
  EXPECT_EQ(style::styleParams().toJson(again->style), style::styleParams().toJson(setup->style));
  EXPECT_EQ(again->style.lightAzimuthDeg, setup->style.lightAzimuthDeg);
  EXPECT_EQ(again->style.name, setup->style.name);
  return *setup;
}
}  // namespace

TEST(ResolvedSceneFile, CommandLineOverridesAreSavedAsResolved) {
  const fs::path dir = test::freshDir("resolved_scene_overrides");
  io::SceneFile loaded;
  loaded.baseDir = dir / "scenes";
  loaded.model = "../models/house.obj";
  loaded.style = "ink-wash";
  loaded.styleOverrides = {{"blur.at_lo", 5.0}, {"focus.d1", 0.9}, {"fade.at_lo", 0.3}};
  loaded.lightAzimuthDeg = 70.f;
  frame::Overrides o;
  o.style = "uniform";
  o.set = {{"blur.at_lo", "6"}, {"focus.d1", "0.6"}};
  o.d0 = 0.1f;
  o.d1 = 0.8f;  // applied after --set: the saved value is 0.8
  o.e1 = 0.25f;
  o.width = 320;
  o.height = 200;
  o.camera = scene::Camera{};
  o.camera->eye = {4, 3, 6};
  o.camera->target = {0, 1, 0};
  o.camera->fovYDeg = 30.f;
  focus::Focus f;
  f.model = focus::FocusModel::Point3D;
  f.point = {2.5f, 0.5f, 0.f};
  o.focus = f;
  io::SceneFile back;
  const frame::RenderSetup setup = roundTrip(loaded, o, dir, &back);
  EXPECT_FLOAT_EQ(setup.style.d0, 0.1f);
  EXPECT_FLOAT_EQ(setup.style.d1, 0.8f);
  EXPECT_FLOAT_EQ(setup.style.blur.atLo, 6.f);
  EXPECT_EQ(setup.width, 320);
  EXPECT_EQ(setup.camera.eye, glm::vec3(4, 3, 6));
  EXPECT_EQ(back.style, "uniform");
  EXPECT_FALSE(back.camera.automatic);
  // Saved in the shortest form that reads back as the same float (0.1, not 0.10000000149011612).
  EXPECT_EQ(back.styleOverrides.value("focus.d0", -1.0), 0.1);
  EXPECT_EQ(static_cast<float>(back.styleOverrides.value("focus.d1", -1.0)), 0.8f);
  EXPECT_EQ(back.styleOverrides.value("fade.at_lo", -1.0), 0.3) << "the scene file's own \"set\" is kept";
  EXPECT_EQ(fs::path(back.model), fs::absolute(dir / "scenes" / ".." / "models" / "house.obj"))
      << "the model is named absolutely: the saved file lives elsewhere";
}

TEST(ResolvedSceneFile, AutomaticCameraDefaultFocusAndAStyleFileMoveWithTheScene) {
  const fs::path dir = test::freshDir("resolved_scene_auto");
  const fs::path scenes = dir / "scenes";
  fs::create_directories(scenes / "styles");
  test::writeFile("resolved_scene_auto/scenes/styles", "mine.json", R"({"params": {"fade": {"at_lo": 0.4}}})");
  io::SceneFile loaded;
  loaded.baseDir = scenes;
  loaded.model = "house.obj";
  loaded.style = "styles/mine.json";  // relative to the scene file, which is not where it is saved
  loaded.width = 200;
  loaded.height = 300;
  frame::Overrides o;
  o.framing = scene::FramingOptions{};
  o.framing->azimuthDeg = 120.f;
  o.framing->elevationDeg = 10.f;
  io::SceneFile back;
  const frame::RenderSetup setup = roundTrip(loaded, o, dir, &back);
  EXPECT_EQ(setup.focus.model, focus::FocusModel::Point3D) << "no focus given: the model's middle";
  EXPECT_TRUE(back.camera.automatic);
  EXPECT_FLOAT_EQ(back.camera.framing.azimuthDeg, 120.f);
  EXPECT_EQ(fs::path(back.style), fs::absolute(scenes / "styles" / "mine.json"));
  EXPECT_EQ(back.width, 200);
  EXPECT_EQ(back.height, 300);
}

TEST(ResolvedSceneFile, AnExplicitCameraInTheSceneFileIsKept) {
  const fs::path dir = test::freshDir("resolved_scene_explicit");
  io::SceneFile loaded;
  loaded.baseDir = dir;
  loaded.model = "house.obj";
  loaded.camera.automatic = false;
  loaded.camera.camera.eye = {-5, 2, 5};
  loaded.camera.camera.target = {0, 1, 0};
  frame::Overrides o;
  o.style = "uniform";
  io::SceneFile back;
  roundTrip(loaded, o, dir, &back);
  EXPECT_FALSE(back.camera.automatic);
  EXPECT_EQ(back.camera.camera.eye, glm::vec3(-5, 2, 5));
}

// A scene without a focus (a model opened alone, a scene file without "focus") is focused at the
// middle of its model, the same in the command line's render and in what the studio shows.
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
