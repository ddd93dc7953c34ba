// Scene-mode actions: each applied to the default document and its effect checked against the
// scene file it would save.
#include <gtest/gtest.h>

#include "model_test_util.h"
#include "sf/io/scene_file.h"

using namespace sf;
using namespace sf::studio;
using namespace sf::studio::test;
using nlohmann::json;

namespace {
const json kCamera = {{"eye", {10, 4, 8}}, {"target", {1, 1, 0}}, {"up", {0, 1, 0}}, {"fov_deg", 42}};
}

TEST(StudioSceneActions, SetParamStoresTheOverrideAsTheSceneFileWould) {
  const Document d0 = startDoc();
  const Document d = applied(d0, act("set_param", {{"key", "focus.d1"}, {"value", 0.4}}));
  EXPECT_EQ(d.scene.styleOverrides.at("focus.d1"), json(0.4));  // the shortest decimal of 0.4f
  const Document e = applied(d, act("set_param", {{"key", "lines.texture_weak"}, {"value", "chalk"}}));
  EXPECT_EQ(e.scene.styleOverrides.at("lines.texture_weak"), "chalk");
  EXPECT_EQ(e.scene.styleOverrides.at("focus.d1"), json(0.4));
  // Everything else is as it was.
  Document back = e;
  back.scene.styleOverrides = d0.scene.styleOverrides;
  EXPECT_EQ(back, d0);
}

TEST(StudioSceneActions, ResetParamRemovesTheOverride) {
  const Document d = applied(startDoc(), act("set_param", {{"key", "blur.at_lo", }, {"value", 6}}));
  const Document r = applied(d, act("reset_param", {{"key", "blur.at_lo"}}));
  EXPECT_FALSE(r.scene.styleOverrides.contains("blur.at_lo"));
  EXPECT_EQ(r, startDoc());
  // Resetting a key without an override changes nothing.
  EXPECT_EQ(applied(r, act("reset_param", {{"key", "focus.d0"}})), r);
}

TEST(StudioSceneActions, SetStyleChangesOnlyTheStyle) {
  const Document d = applied(startDoc(), act("set_param", {{"key", "focus.d1"}, {"value", 0.3}}));
  const Document s = applied(d, act("set_style", {{"name", "blueprint"}}));
  EXPECT_EQ(s.scene.style, "blueprint");
  EXPECT_EQ(s.scene.styleOverrides, d.scene.styleOverrides);  // set_style clears nothing else
  EXPECT_EQ(applied(s, act("set_style", {{"name", "looks/mine.json"}})).scene.style, "looks/mine.json");
}

TEST(StudioSceneActions, SetFocusReadsTheSceneFilesFocus) {
  const Document d = applied(startDoc(), act("set_focus", {{"focus", {{"model", "plane"}, {"point", {1, 2, 3}}}}}));
  ASSERT_TRUE(d.scene.focus);
  EXPECT_EQ(d.scene.focus->model, focus::FocusModel::FocalPlane);
  EXPECT_EQ(d.scene.focus->point, glm::vec3(1, 2, 3));
  const Document s = applied(d, act("set_focus", {{"focus", {{"model", "segment"},
                                                             {"values", {{{"pattern", "IfcDoor*"}, {"value", 1}}}},
                                                             {"default", 0.2}}}}));
  EXPECT_EQ(s.scene.focus->model, focus::FocusModel::Segmentation);
  ASSERT_EQ(s.scene.focus->segments.size(), 1u);
  EXPECT_EQ(s.scene.focus->segments[0].pattern, "IfcDoor*");
  EXPECT_FLOAT_EQ(s.scene.focus->segmentDefault, 0.2f);
}

TEST(StudioSceneActions, SetCameraExplicitAndAutomatic) {
  const Document d = applied(startDoc(), act("set_camera", {{"camera", kCamera}}));
  ASSERT_FALSE(d.scene.camera.automatic);
  EXPECT_EQ(d.scene.camera.camera.eye, glm::vec3(10, 4, 8));
  EXPECT_EQ(d.scene.camera.camera.target, glm::vec3(1, 1, 0));
  EXPECT_FLOAT_EQ(d.scene.camera.camera.fovYDeg, 42.f);
  const Document a = applied(d, act("set_camera", {{"camera", {{"auto", {{"azimuth_deg", 50}}}}}}));
  EXPECT_TRUE(a.scene.camera.automatic);
  EXPECT_FLOAT_EQ(a.scene.camera.framing.azimuthDeg, 50.f);
}

TEST(StudioSceneActions, SetTimeAndSetMode) {
  const Document d = applied(startDoc(), act("set_time", {{"time", 2.5}}));
  EXPECT_EQ(d.time, 2.5);
  const Document m = applied(d, act("set_mode", {{"mode", "image"}}));
  EXPECT_EQ(m.mode, Mode::Image);
  EXPECT_EQ(applied(m, act("set_mode", {{"mode", "scene"}})).mode, Mode::Scene);
}

TEST(StudioSceneActions, ASwitchOfModeLeavesTheFileOfTheModeBefore) {
  // A scene file is not written over a composition, or back: the switched document has no file
  // (a save asks where); staying in the mode keeps it.
  Document d = startDoc();
  d.path = "/work/city.json";
  EXPECT_EQ(applied(d, act("set_mode", {{"mode", "scene"}})).path, d.path);
  const Document image = applied(d, act("set_mode", {{"mode", "image"}}));
  EXPECT_TRUE(image.path.empty());
  Document look = image;
  look.path = "/work/look.json";
  EXPECT_TRUE(applied(look, act("set_mode", {{"mode", "scene"}})).path.empty());
}

TEST(StudioSceneActions, AddKeyCapturesFocusCameraAndOverrides) {
  Document d = applied(startDoc(), act("set_camera", {{"camera", kCamera}}));
  d = applied(d, act("set_param", {{"key", "focus.d1"}, {"value", 0.2}}));
  d = applied(d, act("add_key", {{"time", 0}}));
  d = applied(d, act("set_focus", {{"focus", {{"model", "3d"}, {"point", {4, 5, 6}}}}}));
  d = applied(d, act("set_param", {{"key", "focus.d1"}, {"value", 0.6}}));
  d = applied(d, act("add_key", {{"time", 3}}));
  ASSERT_TRUE(d.scene.animation);
  const auto& keys = d.scene.animation->keys;
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys[0].time, 0);
  EXPECT_EQ(keys[0].focus->point, startDoc().scene.focus->point);
  EXPECT_EQ(keys[0].set.at("focus.d1"), json(0.2));
  EXPECT_EQ(keys[1].focus->point, glm::vec3(4, 5, 6));
  EXPECT_EQ(keys[1].set.at("focus.d1"), json(0.6));
  ASSERT_TRUE(keys[1].camera);
  EXPECT_EQ(keys[1].camera->eye, glm::vec3(10, 4, 8));
  EXPECT_EQ(keys[1].camera->fovYDeg, 42.f);
  // Saved as version 2.
  EXPECT_NE(io::sceneFileToJson(d.scene).find("\"version\": 2"), std::string::npos);
}

TEST(StudioSceneActions, AddKeyCapturesASegmentationFocusForACrossFade) {
  // A pull from one part to another: each key holds its segmentation focus, and the keys save
  // and read back as they were (the timeline cross-fades the parts' focus values between them).
  Document d = applied(startDoc(), act("set_focus", {{"focus", {{"model", "segment"},
                                                                 {"values", {{{"pattern", "IfcDoor*"}, {"value", 1}}}},
                                                                 {"default", 0.1}}}}));
  d = applied(d, act("add_key", {{"time", 0}}));
  d = applied(d, act("set_focus", {{"focus", {{"model", "segment"},
                                              {"values", {{{"pattern", "IfcWindow*"}, {"value", 0.9}}}}}}}));
  d = applied(d, act("add_key", {{"time", 2}}));
  const auto& keys = d.scene.animation->keys;
  ASSERT_EQ(keys.size(), 2u);
  ASSERT_TRUE(keys[0].focus && keys[1].focus);
  EXPECT_EQ(keys[0].focus->model, focus::FocusModel::Segmentation);
  EXPECT_EQ(keys[0].focus->segments, (std::vector<focus::SegmentRule>{{"IfcDoor*", 1.f}}));
  EXPECT_FLOAT_EQ(keys[0].focus->segmentDefault, 0.1f);
  EXPECT_EQ(keys[1].focus->segments, (std::vector<focus::SegmentRule>{{"IfcWindow*", 0.9f}}));
  auto back = io::parseSceneFile(io::sceneFileToJson(d.scene), "s.json", "");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->animation->keys[0].focus, keys[0].focus);
  EXPECT_EQ(back->animation->keys[1].focus, keys[1].focus);
}

TEST(StudioSceneActions, AddKeyWithAnAutomaticCameraLeavesTheCameraOut) {
  const Document d = applied(startDoc(), act("add_key", {{"time", 1}}));
  ASSERT_TRUE(d.scene.animation);
  EXPECT_FALSE(d.scene.animation->keys[0].camera);
  EXPECT_TRUE(d.scene.camera.automatic);  // nothing resolved
}

TEST(StudioSceneActions, AddKeyAtAnExistingTimeReplacesItAndKeepsItsEasing) {
  Document d = applied(startDoc(), act("add_key", {{"time", 1}}));
  d = applied(d, act("set_easing", {{"index", 0}, {"easing", "smooth"}}));
  d = applied(d, act("set_param", {{"key", "focus.d0"}, {"value", 0.1}}));
  d = applied(d, act("add_key", {{"time", 1}}));
  ASSERT_EQ(d.scene.animation->keys.size(), 1u);
  EXPECT_EQ(d.scene.animation->keys[0].set.at("focus.d0"), json(0.1));
  EXPECT_EQ(d.scene.animation->keys[0].easing, io::Easing::Smooth);
}

TEST(StudioSceneActions, KeysStaySortedThroughAddAndMove) {
  Document d = startDoc();
  for (double t : {4.0, 1.0, 2.0}) d = applied(d, act("add_key", {{"time", t}}));
  auto times = [](const Document& x) {
    std::vector<double> v;
    for (const auto& k : x.scene.animation->keys) v.push_back(k.time);
    return v;
  };
  EXPECT_EQ(times(d), (std::vector<double>{1, 2, 4}));
  d = applied(d, act("move_key", {{"index", 0}, {"time", 5}}));
  EXPECT_EQ(times(d), (std::vector<double>{2, 4, 5}));
  // Onto another key's time: refused, unchanged.
  auto clash = applyAction(d, act("move_key", {{"index", 0}, {"time", 4}}));
  ASSERT_FALSE(clash.ok());
  EXPECT_NE(clash.error().message.find("move_key: time:"), std::string::npos) << clash.error().message;
}

TEST(StudioSceneActions, SetEasingAndDeleteKey) {
  Document d = startDoc();
  for (double t : {0.0, 2.0}) d = applied(d, act("add_key", {{"time", t}}));
  d = applied(d, act("set_easing", {{"index", 1}, {"easing", "ease-out"}}));
  EXPECT_EQ(d.scene.animation->keys[1].easing, io::Easing::EaseOut);
  d = applied(d, act("delete_key", {{"index", 0}}));
  ASSERT_EQ(d.scene.animation->keys.size(), 1u);
  EXPECT_EQ(d.scene.animation->keys[0].time, 2.0);
  d = applied(d, act("delete_key", {{"index", 0}}));
  EXPECT_FALSE(d.scene.animation);  // no keys left: a version 1 scene again
  EXPECT_NE(io::sceneFileToJson(d.scene).find("\"version\": 1"), std::string::npos);
}
