// A keyframe dragged along the timeline past another: one undo step that moves the key that was
// pressed, whatever its index has become, and a time another key holds passed over.
#include <cmath>

#include <gtest/gtest.h>

#include "model_test_util.h"
#include "sf/studio/history.h"
#include "sf/studio/key_drag.h"

using namespace sf;
using namespace sf::studio;
using namespace sf::studio::test;

namespace {

// Keys at 1 s (with d1 = 0.2) and 2 s (d1 = 0.7): which one moved shows in its d1.
Document twoKeys() {
  Document d = applied(startDoc(), act("set_param", {{"key", "focus.d1"}, {"value", 0.2}}));
  d = applied(d, act("add_key", {{"time", 1}}));
  d = applied(d, act("set_param", {{"key", "focus.d1"}, {"value", 0.7}}));
  return applied(d, act("add_key", {{"time", 2}}));
}

double d1Of(const io::Keyframe& k) { return k.set.at("focus.d1").get<double>(); }

}  // namespace

TEST(StudioKeyDrag, ADragPastAnotherKeyMovesThePressedKeyAsOneStep) {
  const Document start = twoKeys();
  ASSERT_EQ(start.scene.animation->keys.size(), 2u);
  ASSERT_NEAR(d1Of(start.scene.animation->keys[0]), 0.2, 1e-6);
  History h(start);
  const KeyDrag drag(start, 0);  // the key at 1 s
  std::optional<std::size_t> shown = 0;
  for (double t = 1.05; t <= 3.0 + 1e-9; t += 0.05) {  // the track's 0.05 s steps, past 2 s
    const double tt = std::round(t * 20) / 20;
    const auto move = drag.moveTo(tt);
    if (!move) {
      EXPECT_NEAR(tt, 2.0, 1e-9) << "only the other key's time is passed over";
      continue;
    }
    ASSERT_TRUE(h.apply(*move, "key#1").ok()) << tt;
    shown = h.current().scene.animation->keyAt(tt);
    ASSERT_TRUE(shown.has_value()) << "the dragged key is at " << tt;
    EXPECT_NEAR(d1Of(h.current().scene.animation->keys[*shown]), 0.2, 1e-6) << "the pressed key moved, at " << tt;
  }
  EXPECT_EQ(h.size(), 1u);
  const auto& keys = h.current().scene.animation->keys;
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_NEAR(keys[0].time, 2.0, 1e-9);  // the other key, where it was
  EXPECT_NEAR(d1Of(keys[0]), 0.7, 1e-6);
  EXPECT_NEAR(keys[1].time, 3.0, 1e-9);  // the dragged key, now second
  EXPECT_NEAR(d1Of(keys[1]), 0.2, 1e-6);
  EXPECT_EQ(shown, std::optional<std::size_t>(1));
  // The whole drag as one move (what a recording holds) gives the same document.
  EXPECT_EQ(applied(start, *drag.moveTo(3.0)), h.current());
  // Undo: both keys back.
  ASSERT_TRUE(h.undo());
  EXPECT_EQ(h.current(), start);
}

TEST(StudioKeyDrag, NamingTheKeyByItsIndexNowWouldMoveTheOther) {
  // Why the drag names the key by its index at the start: the merged step is applied to the
  // document from before the drag, where index 1 is the other key.
  const Document start = twoKeys();
  History h(start);
  ASSERT_TRUE(h.apply(act("move_key", {{"index", 0}, {"time", 2.5}}), "key#1").ok());  // now index 1
  ASSERT_TRUE(h.apply(act("move_key", {{"index", 1}, {"time", 2.6}}), "key#1").ok());
  const auto& keys = h.current().scene.animation->keys;
  EXPECT_NEAR(keys[0].time, 1.0, 1e-9);  // the pressed key left behind
  EXPECT_NEAR(d1Of(keys[1]), 0.7, 1e-6);  // and the other one moved
}
