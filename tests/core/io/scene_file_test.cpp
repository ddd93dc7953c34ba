#include "sf/io/scene_file.h"

#include <gtest/gtest.h>

#include "sf/focus/focus.h"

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

TEST(Focus, EmphasisIsE0AtTheFocusAndE1Beyond) {
  // The paper's printed formula swaps e0 and e1; we implement the intent.
  focus::EmphasisParams e{0.1f, 0.5f, 0.9f, 0.2f};
  EXPECT_FLOAT_EQ(focus::emphasis(0.f, e), 0.9f);
  EXPECT_FLOAT_EQ(focus::emphasis(0.1f, e), 0.9f);
  EXPECT_FLOAT_EQ(focus::emphasis(0.3f, e), 0.55f);
  EXPECT_FLOAT_EQ(focus::emphasis(0.9f, e), 0.2f);
}

TEST(Focus, ParsesEveryModelAndRejectsJunk) {
  EXPECT_EQ(focus::parseFocus("3d:1,2,3")->model, focus::FocusModel::Point3D);
  EXPECT_EQ(focus::parseFocus("plane:1,2,3")->model, focus::FocusModel::FocalPlane);
  EXPECT_EQ(focus::parseFocus("2d:0.2,0.8")->point2d, glm::vec2(0.2f, 0.8f));
  auto seg = focus::parseFocus("segment:IfcDoor*=1,*=0.2");
  ASSERT_TRUE(seg.ok());
  EXPECT_FLOAT_EQ(seg->segmentDefault, 0.2f);
  EXPECT_FALSE(focus::parseFocus("2d:1.5,0.5").ok());
  EXPECT_FALSE(focus::parseFocus("3d:1,2").ok());
  EXPECT_FALSE(focus::parseFocus("sphere:1,2,3").ok());
}
