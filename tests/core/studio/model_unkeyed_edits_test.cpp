// Edits at the playhead of a keyed scene show in the viewport's frame before they are keyed: the
// edited tracks take the document's values at the playhead, every other track the keys'.
#include <gtest/gtest.h>

#include "model_test_util.h"
#include "sf/frame/frame_setup.h"
#include "sf/scene/load_model.h"
#include "sf/studio/unkeyed_edits.h"
#include "sf/studio/view.h"

using namespace sf;
using namespace sf::studio;
using namespace sf::studio::test;

namespace {

// A key at 0 s: the focus at the door, d1 = 0.2. Then, at 3 s, a click elsewhere.
struct Keyed {
  Document d;
  Keyed() {
    d = applied(startDoc(), act("set_param", {{"key", "focus.d1"}, {"value", 0.2}}));
    d = applied(d, act("set_focus", {{"focus", {{"model", "3d"}, {"point", {5.93, 1.06, -0.25}}}}}));
    d = applied(d, act("add_key", {{"time", 0}}));
    d = applied(d, act("set_time", {{"time", 3}}));
  }
};

scene::Scene houseScene(const Document& d) {
  auto s = scene::loadModel(d.scene.modelPath().string(), {});
  EXPECT_TRUE(s.ok()) << s.error().message;
  return s.ok() ? std::move(*s) : scene::Scene{};
}

}  // namespace

TEST(StudioUnkeyedEdits, AClickAtThePlayheadShowsThereUntilThePlayheadMoves) {
  Keyed k;
  const scene::Scene s = houseScene(k.d);
  UnkeyedEdits e;
  const Action click = act("set_focus", {{"focus", {{"model", "3d"}, {"point", {12, 2, -2}}}}});
  Document d = applied(k.d, click);
  e.note(click, d);
  ASSERT_TRUE(e.focus);

  // The document alone: the key holds the door (what the viewport used to show).
  auto plain = setupAt(d, s, 3.0, 320, 180);
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  EXPECT_NEAR(plain->focus.point.x, 5.93f, 1e-4f);
  // With the edit: the clicked point, and d1 still the key's.
  auto shown = setupAt(withUnkeyedEdits(d, e, 3.0), s, 3.0, 320, 180);
  ASSERT_TRUE(shown.ok()) << shown.error().message;
  EXPECT_NEAR(shown->focus.point.x, 12.f, 1e-4f);
  EXPECT_NEAR(shown->style.d1, 0.2f, 1e-6f);

  // A d1 drag joins it; a parameter nobody touched stays the keys'.
  const Action drag = act("set_param", {{"key", "focus.d1"}, {"value", 0.6}});
  d = applied(d, drag);
  e.note(drag, d);
  shown = setupAt(withUnkeyedEdits(d, e, 3.0), s, 3.0, 320, 180);
  ASSERT_TRUE(shown.ok());
  EXPECT_NEAR(shown->style.d1, 0.6f, 1e-6f);

  // "Add key" keeps what was shown; the edits are then the key's.
  const Action add = act("add_key", {{"time", 3}});
  const Document keyed = applied(d, add);
  const auto before = setupAt(withUnkeyedEdits(d, e, 3.0), s, 3.0, 320, 180);
  e.note(add, keyed);
  EXPECT_TRUE(e.empty());
  const auto after = setupAt(keyed, s, 3.0, 320, 180);
  ASSERT_TRUE(before.ok() && after.ok());
  EXPECT_EQ(after->focus.point, before->focus.point);
  EXPECT_EQ(after->style.d1, before->style.d1);

  // Without adding, the playhead moving hands the frame back to the keys.
  UnkeyedEdits e2;
  e2.note(click, applied(k.d, click));
  const Action scrub = act("set_time", {{"time", 1}});
  e2.note(scrub, applied(applied(k.d, click), scrub));
  EXPECT_TRUE(e2.empty());
}

TEST(StudioUnkeyedEdits, OnlyAKeyedSceneHasUnkeyedEditsAndAKeyAtThePlayheadIsAmendedNotDoubled) {
  // No keys: the document is what is shown already.
  const Action click = act("set_focus", {{"focus", {{"model", "3d"}, {"point", {1, 2, 3}}}}});
  UnkeyedEdits e;
  e.note(click, applied(startDoc(), click));
  EXPECT_TRUE(e.empty());
  EXPECT_EQ(withUnkeyedEdits(startDoc(), UnkeyedEdits{true, false, {}}, 0.0), startDoc());

  // A key at the playhead: its focus is replaced in the shown document, no second key at 0.
  Keyed k;
  Document d = applied(k.d, act("set_time", {{"time", 0}}));
  d = applied(d, click);
  e.note(click, d);
  const Document shown = withUnkeyedEdits(d, e, 0.0);
  ASSERT_EQ(shown.scene.animation->keys.size(), 1u);
  EXPECT_EQ(shown.scene.animation->keys[0].focus->point, glm::vec3(1, 2, 3));
  EXPECT_EQ(d.scene.animation->keys[0].focus->point, glm::vec3(5.93f, 1.06f, -0.25f)) << "the document is left as it was";
}
