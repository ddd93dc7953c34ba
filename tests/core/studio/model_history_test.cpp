// Undo and redo: every state reached again exactly, drags merged into one step, redo dropped by
// a new edit, the playhead outside the steps, and the JSON form exact at every cursor.
#include <gtest/gtest.h>

#include "model_test_util.h"
#include "sf/studio/history.h"

using namespace sf;
using namespace sf::studio;
using namespace sf::studio::test;
using nlohmann::json;

namespace {

Action setD1(double v) { return act("set_param", {{"key", "focus.d1"}, {"value", v}}); }

// The i-th of a varied list of edits (each applies to what the ones before it made).
Action edit(int i) {
  switch (i % 6) {
    case 0: return setD1(0.01 * (i % 100));
    case 1: return act("set_param", {{"key", "blur.at_lo"}, {"value", 0.05 * (i % 100)}});
    case 2: return act("set_focus", {{"focus", {{"model", "3d"}, {"point", {i, 1, -i}}}}});
    case 3: return act("add_key", {{"time", 0.5 * i}});
    case 4: return act("set_style", {{"name", i % 12 == 4 ? "blueprint" : "ink-wash"}});
    default: return act("set_camera", {{"camera", {{"eye", {10 + i, 4, 8}}, {"target", {0, 1, 0}}}}});
  }
}

void expectSameHistory(const History& a, const History& b) {
  EXPECT_EQ(a.current(), b.current());
  EXPECT_EQ(a.cursor(), b.cursor());
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a.steps(), b.steps());
  EXPECT_EQ(a.dirty(), b.dirty());
  EXPECT_EQ(a.toJson(), b.toJson());
}

}  // namespace

TEST(StudioHistory, UndoToTheStartGivesTheInitialDocumentExactly) {
  const Document start = startDoc();
  History h(start);
  std::vector<Document> states{start};
  for (int i = 0; i < 7; ++i) {
    ASSERT_TRUE(h.apply(edit(i)).ok());
    states.push_back(h.current());
  }
  EXPECT_EQ(h.size(), 7u);
  for (int i = 6; i >= 0; --i) {
    ASSERT_TRUE(h.undo());
    EXPECT_EQ(h.current(), states[static_cast<std::size_t>(i)]) << "after undoing to " << i;
  }
  EXPECT_FALSE(h.undo());
  EXPECT_EQ(h.current(), start);
  for (int i = 1; i <= 7; ++i) {
    ASSERT_TRUE(h.redo());
    EXPECT_EQ(h.current(), states[static_cast<std::size_t>(i)]);
  }
  EXPECT_FALSE(h.redo());
}

TEST(StudioHistory, AHundredEventDragIsOneStep) {
  const Document start = startDoc();
  History h(start);
  ASSERT_TRUE(h.apply(act("set_style", {{"name", "blueprint"}})).ok());
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(h.apply(setD1(0.5 + 0.005 * i), "drag:focus.d1#1").ok());
  EXPECT_EQ(h.size(), 2u);
  EXPECT_EQ(h.current().scene.styleOverrides.at("focus.d1"), json(0.995));
  ASSERT_TRUE(h.undo());
  EXPECT_FALSE(h.current().scene.styleOverrides.contains("focus.d1"));
  EXPECT_EQ(h.current().scene.style, "blueprint");
  // A second gesture on the same slider is a step of its own.
  ASSERT_TRUE(h.redo());
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(h.apply(setD1(0.1), "drag:focus.d1#2").ok());
  EXPECT_EQ(h.size(), 3u);
}

TEST(StudioHistory, ANewEditDropsTheRedoSteps) {
  History h(startDoc());
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(h.apply(edit(i)).ok());
  ASSERT_TRUE(h.undo());
  ASSERT_TRUE(h.undo());
  EXPECT_TRUE(h.canRedo());
  ASSERT_TRUE(h.apply(setD1(0.9)).ok());
  EXPECT_FALSE(h.canRedo());
  EXPECT_EQ(h.size(), 3u);
  EXPECT_EQ(h.cursor(), 3u);
  EXPECT_EQ(h.steps().back(), setD1(0.9));
}

TEST(StudioHistory, ARefusedEditLeavesEverythingUnchanged) {
  History h(startDoc());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(h.apply(edit(i)).ok());
  ASSERT_TRUE(h.undo());
  const json before = h.toJson();
  const Status st = h.apply(setD1(9), "drag:focus.d1#1");
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("set_param: focus.d1:"), std::string::npos);
  EXPECT_EQ(h.toJson(), before);
  EXPECT_TRUE(h.canRedo());  // the redo step is still there
}

TEST(StudioHistory, ThePlayheadMovesWithoutAStepAndStaysThroughUndo) {
  History h(startDoc());
  ASSERT_TRUE(h.apply(setD1(0.2)).ok());
  ASSERT_TRUE(h.apply(act("set_time", {{"time", 3.5}})).ok());
  EXPECT_EQ(h.size(), 1u);
  EXPECT_EQ(h.current().time, 3.5);
  ASSERT_TRUE(h.undo());
  EXPECT_EQ(h.current().time, 3.5);
  EXPECT_FALSE(h.current().scene.styleOverrides.contains("focus.d1"));
  EXPECT_FALSE(h.apply(act("set_time", {{"time", -2}})).ok());
  EXPECT_EQ(h.current().time, 3.5);
}

TEST(StudioHistory, DirtyFollowsTheSavedMark) {
  History h(startDoc());
  EXPECT_FALSE(h.dirty());
  ASSERT_TRUE(h.apply(setD1(0.2), "drag#1").ok());
  EXPECT_TRUE(h.dirty());
  h.markSaved();
  EXPECT_FALSE(h.dirty());
  ASSERT_TRUE(h.apply(setD1(0.3), "drag#1").ok());  // the saved step changed under the mark
  EXPECT_TRUE(h.dirty());
  h.markSaved();
  ASSERT_TRUE(h.undo());
  EXPECT_TRUE(h.dirty());
  ASSERT_TRUE(h.redo());
  EXPECT_FALSE(h.dirty());
  ASSERT_TRUE(h.undo());
  ASSERT_TRUE(h.apply(setD1(0.4)).ok());  // the saved state is no longer reachable
  EXPECT_TRUE(h.dirty());
  h.reset(startDoc());
  EXPECT_FALSE(h.dirty());
  EXPECT_EQ(h.size(), 0u);
}

TEST(StudioHistory, SavedAsThePathIsTheDocumentsThroughUndoRedoAndJson) {
  History h(startDoc());
  ASSERT_TRUE(h.current().path.empty());
  ASSERT_TRUE(h.apply(setD1(0.2)).ok());
  ASSERT_TRUE(h.apply(setD1(0.3)).ok());
  h.markSaved("/work/shots/pull.json");
  EXPECT_EQ(h.current().path, "/work/shots/pull.json");
  EXPECT_FALSE(h.dirty());
  ASSERT_TRUE(h.undo());
  EXPECT_EQ(h.current().path, "/work/shots/pull.json") << "where it was saved is no edit to undo";
  ASSERT_TRUE(h.redo());
  ASSERT_TRUE(h.apply(setD1(0.4), "drag#1").ok());
  ASSERT_TRUE(h.apply(setD1(0.45), "drag#1").ok());  // a merged step is replayed from the one before
  EXPECT_EQ(h.current().path, "/work/shots/pull.json");
  h.markSaved();  // Ctrl+S: the same file
  EXPECT_EQ(h.current().path, "/work/shots/pull.json");
  EXPECT_EQ(h.toJsonText(), h.toJson().dump());
  auto back = History::fromJson(json::parse(h.toJsonText()), "session.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->current().path, "/work/shots/pull.json") << "a restored session saves where this one did";
  json old = h.toJson();
  old.erase("path");  // a history written before the field: the initial document's path
  auto before = History::fromJson(old, "session.json");
  ASSERT_TRUE(before.ok()) << before.error().message;
  EXPECT_TRUE(before->current().path.empty());
  old["path"] = 3;
  EXPECT_FALSE(History::fromJson(old, "session.json").ok());
}

TEST(StudioHistory, FiveHundredStepsUndoToEveryRecordedState) {
  History h(startDoc());
  std::vector<Document> states{h.current()};
  for (int i = 0; i < 500; ++i) {
    // Every seventh edit is a drag of three events, merged across checkpoint boundaries too.
    if (i % 7 == 0) {
      for (int k = 0; k < 3; ++k) ASSERT_TRUE(h.apply(setD1(0.1 * k + 0.001 * (i % 100)), "drag#" + std::to_string(i)).ok());
    } else {
      ASSERT_TRUE(h.apply(edit(i)).ok());
    }
    states.push_back(h.current());
  }
  ASSERT_EQ(h.size(), 500u);
  for (std::size_t c = 500; c-- > 0;) {
    ASSERT_TRUE(h.undo());
    ASSERT_EQ(h.current(), states[c]) << "at cursor " << c;
  }
  for (std::size_t c = 1; c <= 500; c += 37) {
    while (h.cursor() < c) ASSERT_TRUE(h.redo());
    ASSERT_EQ(h.current(), states[c]) << "at cursor " << c;
  }
}

TEST(StudioHistory, JsonRoundTripIsExactAtEveryCursor) {
  History h(startDoc());
  for (int i = 0; i < 40; ++i) ASSERT_TRUE(h.apply(edit(i), i % 5 == 0 ? "drag#" + std::to_string(i / 10) : "").ok());
  ASSERT_TRUE(h.apply(act("set_time", {{"time", 0.75}})).ok());
  h.markSaved();
  while (true) {
    auto back = History::fromJson(json::parse(h.toJson().dump()), "session.json");
    ASSERT_TRUE(back.ok()) << back.error().message;
    expectSameHistory(*back, h);
    // And it goes on the same way.
    History a = h, b = *back;
    if (a.redo()) {
      ASSERT_TRUE(b.redo());
      EXPECT_EQ(a.current(), b.current());
    }
    if (!h.undo()) break;
  }
  EXPECT_EQ(h.cursor(), 0u);
}

// The autosave's text: toJson().dump() byte for byte after every kind of change — new steps, a
// drag's merged events replacing the last step, undo and redo, a new edit dropping the redo
// steps (whose kept texts must go), the playhead, the saved mark, a copy, a reset.
TEST(StudioHistory, TheKeptStepTextsGiveToJsonsTextAfterEveryChange) {
  History h(startDoc());
  auto same = [&](const std::string& what) { EXPECT_EQ(h.toJsonText(), h.toJson().dump()) << what; };
  same("the start");
  for (int i = 0; i < 30; ++i) {
    ASSERT_TRUE(h.apply(edit(i), i % 4 == 0 ? "drag#" + std::to_string(i / 8) : "").ok());
    same("edit " + std::to_string(i));
  }
  for (int k = 1; k <= 5; ++k) {  // a drag: one step, its value replaced
    ASSERT_TRUE(h.apply(setD1(0.1 * k), "drag:focus.d1#9").ok());
    same("drag event " + std::to_string(k));
  }
  for (int k = 0; k < 6; ++k) {
    ASSERT_TRUE(h.undo());
    same("undo " + std::to_string(k));
  }
  ASSERT_TRUE(h.redo());
  same("redo");
  ASSERT_TRUE(h.apply(setD1(0.77)).ok());  // drops the redo steps, whose texts were kept
  same("an edit after undo");
  ASSERT_TRUE(h.apply(setD1(0.78), "drag:focus.d1#10").ok());
  ASSERT_TRUE(h.apply(setD1(0.79), "drag:focus.d1#10").ok());
  same("a drag after it");
  ASSERT_TRUE(h.apply(act("set_time", {{"time", 1.25}})).ok());
  h.markSaved();
  same("the playhead and the saved mark");
  const History copy = h;
  EXPECT_EQ(copy.toJsonText(), h.toJson().dump()) << "a copy";
  h.reset(startDoc());
  same("a reset");
  ASSERT_TRUE(h.apply(edit(3)).ok());
  same("an edit after the reset");
  auto back = History::fromJson(json::parse(h.toJsonText()), "session.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  expectSameHistory(*back, h);
}

TEST(StudioHistory, DamagedJsonIsAnErrorNamingTheStep) {
  History h(startDoc());
  ASSERT_TRUE(h.apply(setD1(0.2)).ok());
  json j = h.toJson();
  j["steps"][0]["action"]["args"]["value"] = 40;
  auto bad = History::fromJson(j, "session.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("session.json: steps[0]: set_param: focus.d1:"), std::string::npos) << bad.error().message;
  j = h.toJson();
  j["cursor"] = 5;
  EXPECT_FALSE(History::fromJson(j, "session.json").ok());
  EXPECT_FALSE(History::fromJson(json::array(), "session.json").ok());
}

// A restored session's last step is an earlier run's: this run's drags number their gestures from
// 1 again, so a drag whose key equals that step's must still be a step of its own.
TEST(StudioHistory, ARestoredLastStepNeverAbsorbsANewDrag) {
  History h(startDoc());
  ASSERT_TRUE(h.apply(setD1(0.3), "drag:focus.d1#1").ok());
  ASSERT_TRUE(h.apply(setD1(0.35), "drag:focus.d1#1").ok());
  ASSERT_EQ(h.size(), 1u);
  auto back = History::fromJson(json::parse(h.toJson().dump()), "session.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_TRUE(back->apply(setD1(0.6), "drag:focus.d1#1").ok());  // the new run's first drag
  ASSERT_TRUE(back->apply(setD1(0.65), "drag:focus.d1#1").ok());
  EXPECT_EQ(back->size(), 2u);
  ASSERT_TRUE(back->undo());
  EXPECT_EQ(back->current(), h.current()) << "undo takes back this run's drag only";
  // Undone past the restored steps, then edited: this run's steps merge again as usual.
  ASSERT_TRUE(back->undo());
  ASSERT_TRUE(back->apply(setD1(0.5), "drag:focus.d1#2").ok());
  ASSERT_TRUE(back->apply(setD1(0.55), "drag:focus.d1#2").ok());
  EXPECT_EQ(back->size(), 1u);
}
