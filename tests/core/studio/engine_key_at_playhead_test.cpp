// A key added between two others keeps what the viewport shows there: the keys' focus, camera
// and parameters evaluated at the playhead, not the document's last-set values.
#include <algorithm>

#include <gtest/gtest.h>

#include "model_test_util.h"
#include "sf/scene/load_model.h"
#include "sf/studio/key_at_playhead.h"
#include "sf/studio/view.h"

using namespace sf;
using namespace sf::studio;
using namespace sf::studio::test;

TEST(StudioKeyAtPlayhead, AKeyAddedBetweenTwoKeepsThePictureThere) {
  Document d = startDoc();
  auto s = scene::loadModel(d.scene.modelPath().string(), {});
  ASSERT_TRUE(s.ok()) << s.error().message;
  // Key 0 s: focus at x = 0, d1 0.2, an eye at +z; key 2 s: x = 10, d1 0.6, an eye at +x.
  d = applied(d, act("set_param", {{"key", "focus.d1"}, {"value", 0.2}}));
  d = applied(d, act("set_focus", {{"focus", {{"model", "3d"}, {"point", {0, 1, 0}}}}}));
  d = applied(d, act("set_camera", {{"camera", {{"eye", {6, 4, 20}}, {"target", {6, 1, -5}}}}}));
  d = applied(d, act("add_key", {{"time", 0}}));
  d = applied(d, act("set_param", {{"key", "focus.d1"}, {"value", 0.6}}));
  d = applied(d, act("set_focus", {{"focus", {{"model", "3d"}, {"point", {10, 1, 0}}}}}));
  d = applied(d, act("set_camera", {{"camera", {{"eye", {30, 4, -5}}, {"target", {6, 1, -5}}}}}));
  d = applied(d, act("add_key", {{"time", 2}}));
  d = applied(d, act("set_time", {{"time", 1}}));

  auto before = setupAt(d, *s, 1.0, 320, 180);
  ASSERT_TRUE(before.ok()) << before.error().message;
  ASSERT_NEAR(before->focus.point.x, 5.f, 1e-4f);  // half-way, as drawn
  ASSERT_NEAR(before->style.d1, 0.4f, 1e-5f);

  // The document's own values are the last set: a plain add_key would keep x = 10 and d1 0.6.
  auto plain = setupAt(applied(d, act("add_key", {{"time", 1}})), *s, 1.0, 320, 180);
  ASSERT_TRUE(plain.ok());
  EXPECT_NEAR(plain->focus.point.x, 10.f, 1e-4f);

  const nlohmann::json args = addKeyArgs(d, *before, *s);
  const Document added = applied(d, act("add_key", args));
  ASSERT_EQ(added.scene.animation->keys.size(), 3u);
  auto after = setupAt(added, *s, 1.0, 320, 180);
  ASSERT_TRUE(after.ok());
  EXPECT_NEAR(after->focus.point.x, before->focus.point.x, 1e-4f);
  EXPECT_NEAR(after->style.d1, before->style.d1, 1e-6f);
  EXPECT_NEAR(glm::length(after->camera.eye - before->camera.eye), 0.f, 1e-3f);
  EXPECT_NEAR(glm::length(after->camera.target - before->camera.target), 0.f, 1e-3f);
}

TEST(StudioKeyAtPlayhead, WithoutKeysOnlyTheTimeIsGivenAndBadValuesAreRefused) {
  Document d = applied(startDoc(), act("set_time", {{"time", 3}}));
  auto s = scene::loadModel(d.scene.modelPath().string(), {});
  ASSERT_TRUE(s.ok());
  auto shown = setupAt(d, *s, 3.0, 320, 180);
  ASSERT_TRUE(shown.ok());
  EXPECT_EQ(addKeyArgs(d, *shown, *s), nlohmann::json({{"time", 3.0}}));
  // add_key's given values are checked as a scene file's would be.
  auto bad = applyAction(d, act("add_key", {{"time", 1}, {"set", {{"focus.d1", 7}}}}));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("focus.d1"), std::string::npos) << bad.error().message;
  auto unknown = applyAction(d, act("add_key", {{"time", 1}, {"set", {{"focus.dd1", 0.3}}}}));
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("unknown key"), std::string::npos) << unknown.error().message;
}

TEST(StudioKeyAtPlayhead, BetweenTwoSegmentationKeysTheCrossFadeIsKeptPerComponent) {
  Document d = startDoc();
  auto s = scene::loadModel(d.scene.modelPath().string(), {});
  ASSERT_TRUE(s.ok()) << s.error().message;
  auto segment = [](const char* pattern) {
    nlohmann::json values = nlohmann::json::array();
    values.push_back({{"pattern", pattern}, {"value", 1}});
    nlohmann::json focus = {{"model", "segment"}, {"values", values}, {"default", 0}};
    return act("set_focus", {{"focus", focus}});
  };
  d = applied(d, segment("IfcDoor*"));
  d = applied(d, act("add_key", {{"time", 0}}));
  d = applied(d, segment("IfcWindow*"));
  d = applied(d, act("add_key", {{"time", 2}}));
  d = applied(d, act("set_time", {{"time", 1}}));
  auto before = setupAt(d, *s, 1.0, 320, 180);
  ASSERT_TRUE(before.ok()) << before.error().message;
  const auto& mid = before->focusFrame.componentFocus;
  ASSERT_EQ(mid.size(), s->components.size());
  ASSERT_TRUE(std::any_of(mid.begin(), mid.end(), [](float f) { return f > 0.05f && f < 0.95f; })) << "no cross-fade to keep";

  const Document added = applied(d, act("add_key", addKeyArgs(d, *before, *s)));
  auto after = setupAt(added, *s, 1.0, 320, 180);
  ASSERT_TRUE(after.ok()) << after.error().message;
  ASSERT_EQ(after->focusFrame.componentFocus.size(), mid.size());
  for (std::size_t i = 0; i < mid.size(); ++i)
    EXPECT_NEAR(after->focusFrame.componentFocus[i], mid[i], 1e-5f) << s->components[i].name;
}
