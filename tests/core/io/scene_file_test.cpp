#include "sf/io/scene_file.h"

#include <gtest/gtest.h>

#include "sf/focus/focus.h"
#include "test_support.h"

using namespace sf;

TEST(SceneFile, SavesAndLoadsLosslessly) {
  io::SceneFile s;
  s.model = "models/house.obj";
  s.up = scene::UpAxis::Z;
  s.camera.automatic = false;
  s.camera.camera.eye = {1.5f, 2.5f, 3.5f};
  s.camera.camera.target = {0.f, 1.f, 0.f};
  s.camera.camera.fovYDeg = 42.f;
  s.lightAzimuthDeg = -20.f;
  s.lightElevationDeg = 50.f;
  focus::Focus f;
  f.model = focus::FocusModel::Segmentation;
  f.segments = {{"IfcDoor*", 1.f}, {"IfcWindow*", 0.5f}};
  f.segmentDefault = 0.1f;
  s.focus = f;
  s.style = "muted";
  s.styleOverrides = {{"blur.at_lo", 5.0}};
  s.colourRules = {{"IfcWindow*", {0.5f, 0.6f, 0.7f}}};
  s.width = 800;
  s.height = 600;
  std::string text = io::sceneFileToJson(s);
  auto back = io::parseSceneFile(text, "s.json", "");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(io::sceneFileToJson(*back), text);
  EXPECT_EQ(back->focus, s.focus);
  EXPECT_EQ(back->camera, s.camera);
  EXPECT_EQ(back->colourRules, s.colourRules);
}

TEST(SceneFile, ErrorsNameTheLineAndKey) {
  std::string text = "{\n \"format\": \"stylefocus-scene\",\n \"version\": 1,\n \"model\": \"m.obj\",\n \"camra\": {}\n}\n";
  auto s = io::parseSceneFile(text, "scene.json", "");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("scene.json:5"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("camera"), std::string::npos) << s.error().message;
}

TEST(SceneFile, ARenderInputIsASceneFileAModelOrTheDefaultScene) {
  auto def = io::sceneOrModel("");
  ASSERT_TRUE(def.ok()) << def.error().message;
  EXPECT_NE(def->model.find("fzk_haus.obj"), std::string::npos) << "the embedded default scene";
  const auto model = test::testData("two_triangles.obj");
  auto m = io::sceneOrModel(model, scene::UpAxis::Z);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(std::filesystem::path(m->model), std::filesystem::absolute(model));
  EXPECT_TRUE(m->camera.automatic);
  ASSERT_TRUE(m->up.has_value());
  EXPECT_EQ(*m->up, scene::UpAxis::Z) << "--up overrides";
  auto missing = io::sceneOrModel(test::testData("no_such_model.obj"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("no_such_model.obj"), std::string::npos);
}

TEST(SceneFile, UpAxesReadInAnyCaseWithASignAndNothingElse) {
  EXPECT_EQ(scene::parseUpAxis("z"), scene::UpAxis::Z);
  EXPECT_EQ(scene::parseUpAxis("Y"), scene::UpAxis::Y);
  EXPECT_EQ(scene::parseUpAxis("x"), scene::UpAxis::X);
  EXPECT_EQ(scene::parseUpAxis("-z"), scene::UpAxis::NegZ);
  EXPECT_EQ(scene::parseUpAxis("+Y"), scene::UpAxis::Y);
  EXPECT_EQ(scene::parseUpAxis("-X"), scene::UpAxis::NegX);
  EXPECT_FALSE(scene::parseUpAxis("").has_value());
  EXPECT_FALSE(scene::parseUpAxis("zz").has_value());
  EXPECT_FALSE(scene::parseUpAxis("w").has_value());
  EXPECT_FALSE(scene::parseUpAxis("--z").has_value());
  EXPECT_FALSE(scene::parseUpAxis("-").has_value());
}
