// The studio's document: the default, the lossless JSON form, and a scene with keys saved the
// way the studio saves it and read back the way the CLI reads it.
#include <gtest/gtest.h>

#include "model_test_util.h"
#include "sf/io/scene_file.h"
#include "test_support.h"

using namespace sf;
using namespace sf::studio;
using namespace sf::studio::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// A document with something in every field: overrides, an explicit camera, two keys, a
// segmentation focus, and an image mode with strokes, levels and settings.
Document richDocument() {
  Document d = startDoc();
  d = applied(d, act("set_camera", {{"camera", {{"eye", {9.5, 3.25, 7}}, {"target", {1, 0.5, 0}}, {"up", {0, 1, 0}}, {"fov_deg", 38}}}}));
  d = applied(d, act("set_param", {{"key", "focus.d1"}, {"value", 0.3}}));
  d = applied(d, act("set_param", {{"key", "lines.colour"}, {"value", {0.1, 0.2, 0.3}}}));
  d = applied(d, act("add_key", {{"time", 0}}));
  d = applied(d, act("set_focus", {{"focus", {{"model", "2d"}, {"point", {0.25, 0.75}}}}}));
  d = applied(d, act("set_param", {{"key", "focus.d1"}, {"value", 0.7}}));
  d = applied(d, act("add_key", {{"time", 2.5}}));
  d = applied(d, act("set_easing", {{"index", 0}, {"easing", "ease-in"}}));
  d = applied(d, act("set_focus", {{"focus", {{"model", "segment"}, {"values", {{{"pattern", "IfcDoor*"}, {"value", 0.9}}}}}}}));
  d = applied(d, act("open_image", {{"path", "/photos/tree.jpg"}}));
  d = applied(d, act("add_stroke", {{"points", {{10.5, 20.25}, {30, 40}}}, {"radius_px", 12.5}, {"style", 1}}));
  d = applied(d, act("set_levels", {{"levels", {0.9, 0.35, 0.1}}}));
  d = applied(d, act("set_param", {{"key", "lines.tau"}, {"value", 0.95}}));
  d = applied(d, act("add_importance", {{"source", "linear:0,0,1,1"}}));
  d = applied(d, act("set_importance_options", {{"combine", "mean"}, {"refine", "segments"}, {"centre_prior", 0.1}}));
  d = applied(d, act("set_time", {{"time", 1.25}}));
  d.path = "/work/scenes/pull.json";
  return d;
}

}  // namespace

TEST(StudioDocument, DefaultIsTheEmbeddedSceneInSceneMode) {
  const Document d = startDoc();
  EXPECT_EQ(d.mode, Mode::Scene);
  EXPECT_TRUE(d.path.empty());
  EXPECT_EQ(d.scene.modelPath().filename(), "fzk_haus.obj");
  EXPECT_TRUE(fs::exists(d.scene.modelPath()));
  auto embedded = io::sceneOrModel("");
  ASSERT_TRUE(embedded.ok());
  EXPECT_EQ(io::sceneFileToJson(d.scene), io::sceneFileToJson(*embedded));
}

TEST(StudioDocument, JsonRoundTripIsExact) {
  const Document d = richDocument();
  const json j = documentToJson(d);
  auto back = documentFromJson(json::parse(j.dump()), "session.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, d);
  EXPECT_EQ(documentToJson(*back), j);
  // Field by field where the JSON could hide a loss.
  EXPECT_EQ(back->scene.focus, d.scene.focus);
  EXPECT_EQ(back->scene.camera, d.scene.camera);
  EXPECT_EQ(back->scene.baseDir, d.scene.baseDir);
  ASSERT_TRUE(back->scene.animation);
  ASSERT_EQ(back->scene.animation->keys.size(), 2u);
  EXPECT_EQ(back->scene.animation->keys[0].easing, io::Easing::EaseIn);
  EXPECT_EQ(back->scene.animation->keys[1].focus, d.scene.animation->keys[1].focus);
  EXPECT_EQ(back->image, d.image);
  EXPECT_EQ(back->time, 1.25);
  EXPECT_EQ(back->path, d.path);
}

TEST(StudioDocument, DifferentDocumentsCompareUnequal) {
  const Document d = richDocument();
  Document e = d;
  e.image.strokes[0].points[0].x += 0.5f;
  EXPECT_FALSE(e == d);
  e = d;
  e.scene.animation->keys[1].time = 3;
  EXPECT_FALSE(e == d);
}

TEST(StudioDocument, DamagedJsonNamesTheField) {
  json j = documentToJson(richDocument());
  j["mode"] = "video";
  auto bad = documentFromJson(j, "session.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("session.json: mode:"), std::string::npos) << bad.error().message;
  j = documentToJson(richDocument());
  j["image"]["strokes"][0]["style"] = 7;
  bad = documentFromJson(j, "session.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("strokes[0]: style:"), std::string::npos) << bad.error().message;
  j = documentToJson(richDocument());
  j["scene"]["set"]["focus.d1"] = 9;
  bad = documentFromJson(j, "session.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("focus.d1"), std::string::npos) << bad.error().message;
}

TEST(StudioDocument, SceneWithTwoKeysSavedByTheStudioLoadsBackEqual) {
  Document d = startDoc();
  d = applied(d, act("add_key", {{"time", 0}}));
  d = applied(d, act("set_focus", {{"focus", {{"model", "3d"}, {"point", {1.5, 0.5, -2}}}}}));
  d = applied(d, act("set_param", {{"key", "focus.d1"}, {"value", 0.25}}));
  d = applied(d, act("add_key", {{"time", 4}}));
  const fs::path file = sf::test::freshDir("studio_model_save") / "sub" / "pull.json";
  const io::SceneFile saved = sceneForFile(d.scene, file);
  ASSERT_TRUE(io::saveSceneFile(file, saved).ok());
  auto back = io::loadSceneFile(file);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(io::sceneFileToJson(*back), io::sceneFileToJson(saved));
  ASSERT_TRUE(back->animation);
  EXPECT_EQ(back->animation->keys.size(), 2u);
  // The same model, found from the new folder.
  EXPECT_EQ(fs::weakly_canonical(back->modelPath()), fs::weakly_canonical(d.scene.modelPath()));
  Document loaded = d, expected = d;
  loaded.scene = *back;
  expected.scene = saved;
  EXPECT_EQ(loaded, expected);
}

TEST(StudioDocument, SceneForFileRebasesModelAndStyleFile) {
  io::SceneFile s;
  s.baseDir = "/data/scenes";
  s.model = "../models/house.obj";
  s.style = "looks/mine.json";
  const io::SceneFile r = sceneForFile(s, "/data/out/today/scene.json");
  EXPECT_EQ(r.model, "../../models/house.obj");
  EXPECT_EQ(r.style, "../../scenes/looks/mine.json");
  EXPECT_EQ(r.baseDir, fs::path("/data/out/today"));
  EXPECT_EQ(r.modelPath().lexically_normal(), fs::path("/data/models/house.obj"));
  s.style = "blueprint";  // a built-in name stays
  EXPECT_EQ(sceneForFile(s, "/x/y.json").style, "blueprint");
  s.model = "/models/tree.obj";  // an absolute path stays
  EXPECT_EQ(sceneForFile(s, "/x/y.json").model, "/models/tree.obj");
}
