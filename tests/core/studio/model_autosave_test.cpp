// The autosave: a session left by a "killed" studio (the object dropped without clear) comes
// back whole; an unchanged history is not written again; a damaged file is named and kept aside;
// the writes happen on the autosave's thread, the newest session wins, and their errors reach
// the caller.
#include <chrono>
#include <cstdlib>
#include <thread>

#include <gtest/gtest.h>

#include "model_test_util.h"
#include "sf/base/atomic_file.h"
#include "sf/studio/autosave.h"
#include "test_support.h"

using namespace sf;
using namespace sf::studio;
using namespace sf::studio::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {
History editedHistory() {
  History h(startDoc());
  EXPECT_TRUE(h.apply(act("set_param", {{"key", "focus.d1"}, {"value", 0.3}})).ok());
  EXPECT_TRUE(h.apply(act("add_key", {{"time", 1}})).ok());
  EXPECT_TRUE(h.apply(act("set_style", {{"name", "chalk"}})).ok());
  h.undo();
  return h;
}
}  // namespace

TEST(StudioAutosave, AKilledSessionIsRestoredWithItsCursor) {
  const fs::path dir = sf::test::freshDir("studio_autosave_kill");
  const History h = editedHistory();
  {
    Autosave a(dir);
    EXPECT_EQ(a.sessionFile(), dir / "session.json");
    auto none = a.restore();
    ASSERT_TRUE(none.ok());
    EXPECT_FALSE(*none);
    ASSERT_TRUE(a.save(h).ok());
  }  // dropped without clear(): what a SIGKILL leaves
  Autosave b(dir);
  auto back = b.restore();
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_TRUE(*back);
  EXPECT_EQ((*back)->current(), h.current());
  EXPECT_EQ((*back)->cursor(), 2u);
  EXPECT_EQ((*back)->size(), 3u);
  EXPECT_TRUE((*back)->redo());
  EXPECT_EQ((*back)->current().scene.style, "chalk");
  ASSERT_TRUE(b.clear().ok());
  EXPECT_FALSE(fs::exists(b.sessionFile()));
  auto after = Autosave(dir).restore();
  ASSERT_TRUE(after.ok());
  EXPECT_FALSE(*after);
}

TEST(StudioAutosave, AnUnchangedHistoryIsNotWrittenAgain) {
  const fs::path dir = sf::test::freshDir("studio_autosave_unchanged");
  Autosave a(dir);
  History h = editedHistory();
  ASSERT_TRUE(a.save(h).ok());
  ASSERT_TRUE(a.flush().ok());
  // Marked old: a rewrite would give it the time of now.
  const auto old = fs::file_time_type::clock::now() - std::chrono::hours(24);
  fs::last_write_time(a.sessionFile(), old);
  ASSERT_TRUE(a.save(h).ok());
  EXPECT_TRUE(a.idle());  // nothing was handed over
  ASSERT_TRUE(a.flush().ok());
  EXPECT_EQ(fs::last_write_time(a.sessionFile()), old);
  ASSERT_TRUE(h.apply(act("set_param", {{"key", "focus.d0"}, {"value", 0.1}})).ok());
  ASSERT_TRUE(a.save(h).ok());
  ASSERT_TRUE(a.flush().ok());
  EXPECT_GT(fs::last_write_time(a.sessionFile()), old);
  auto text = readFileText(a.sessionFile());
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(json::parse(*text), h.toJson());
  // A restored session counts as written.
  fs::last_write_time(a.sessionFile(), old);
  Autosave b(dir);
  auto back = b.restore();
  ASSERT_TRUE(back.ok() && *back);
  ASSERT_TRUE(b.save(**back).ok());
  ASSERT_TRUE(b.flush().ok());
  EXPECT_EQ(fs::last_write_time(b.sessionFile()), old);
}

TEST(StudioAutosave, ADragOfManyEditsEndsWithTheNewestSessionOnDisk) {
  const fs::path dir = sf::test::freshDir("studio_autosave_drag");
  History h(startDoc());
  {
    Autosave a(dir);
    // A slider drag: one merged step, its value replaced at every event, a save after each (the
    // studio's changed()). The writer may skip the values in between, never the last.
    for (int i = 1; i <= 200; ++i) {
      ASSERT_TRUE(h.apply(act("set_param", {{"key", "focus.d1"}, {"value", 0.2 + 0.003 * i}}), "drag:focus.d1#1").ok());
      ASSERT_TRUE(a.save(h).ok());
    }
    ASSERT_TRUE(h.apply(act("set_style", {{"name", "chalk"}})).ok());
    ASSERT_TRUE(a.save(h).ok());
    ASSERT_TRUE(a.flush().ok());
    EXPECT_TRUE(a.idle());
    auto text = readFileText(a.sessionFile());
    ASSERT_TRUE(text.ok());
    EXPECT_EQ(json::parse(*text), h.toJson());
    ASSERT_TRUE(h.apply(act("set_param", {{"key", "focus.d0"}, {"value", 0.05}})).ok());
    ASSERT_TRUE(a.save(h).ok());
  }  // dropped right after a save: what waits is still written
  auto back = Autosave(dir).restore();
  ASSERT_TRUE(back.ok() && *back);
  EXPECT_EQ((*back)->current(), h.current());
  EXPECT_EQ((*back)->size(), 3u);
  // No temp file was left beside it.
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "session.json");
}

TEST(StudioAutosave, AWriteThatFailsIsReportedNamingTheFileAndTriedAgain) {
  const fs::path dir = sf::test::freshDir("studio_autosave_fails");
  // The session folder's place is taken by a file: every write fails.
  ASSERT_TRUE(writeFileAtomic(dir / "blocked", std::string("x")).ok());
  Autosave a(dir / "blocked");
  History h = editedHistory();
  ASSERT_TRUE(a.save(h).ok());  // handed over: the write fails later, on the writer
  Status st = a.flush();
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("blocked"), std::string::npos) << st.error().message;
  EXPECT_TRUE(a.takeError().ok());  // reported once
  // The same history again is not "unchanged": the file never held it.
  ASSERT_TRUE(a.save(h).ok());
  EXPECT_FALSE(a.flush().ok());
  // An error not yet fetched comes with the next save.
  ASSERT_TRUE(h.apply(act("set_param", {{"key", "focus.d0"}, {"value", 0.1}})).ok());
  ASSERT_TRUE(a.save(h).ok());
  for (int i = 0; i < 1000 && !a.idle(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_TRUE(h.apply(act("set_param", {{"key", "focus.d0"}, {"value", 0.2}})).ok());
  Status next = a.save(h);
  EXPECT_FALSE(next.ok());
  (void)a.flush();
}

TEST(StudioAutosave, AClearedSessionStaysClearedThoughWritesWereOnTheirWay) {
  const fs::path dir = sf::test::freshDir("studio_autosave_clear");
  History h(startDoc());
  for (int round = 0; round < 20; ++round) {
    Autosave a(dir);
    for (int i = 0; i < 5; ++i) {
      ASSERT_TRUE(h.apply(act("set_param", {{"key", "focus.d1"}, {"value", 0.3 + 0.01 * (round + i)}})).ok());
      ASSERT_TRUE(a.save(h).ok());
    }
    ASSERT_TRUE(a.clear().ok());
    EXPECT_TRUE(a.idle());
    EXPECT_FALSE(fs::exists(a.sessionFile())) << "round " << round;
  }
  auto after = Autosave(dir).restore();
  ASSERT_TRUE(after.ok());
  EXPECT_FALSE(*after);
}

TEST(StudioAutosave, ADamagedSessionIsNamedAndKeptAside) {
  const fs::path dir = sf::test::freshDir("studio_autosave_damaged");
  Autosave a(dir);
  ASSERT_TRUE(writeFileAtomic(a.sessionFile(), std::string("{\"format\": \"stylefocus-studio-history\", \"vers")).ok());
  auto r = a.restore();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find(a.sessionFile().string()), std::string::npos) << r.error().message;
  EXPECT_FALSE(fs::exists(a.sessionFile()));
  EXPECT_TRUE(fs::exists(dir / "session.json.damaged"));
  // The next start finds nothing and starts fresh.
  auto again = Autosave(dir).restore();
  ASSERT_TRUE(again.ok());
  EXPECT_FALSE(*again);
  // Valid JSON that is not a valid history is damaged too.
  json j = editedHistory().toJson();
  j["steps"][1]["action"]["type"] = "add_kye";
  ASSERT_TRUE(writeFileAtomic(a.sessionFile(), j.dump()).ok());
  r = a.restore();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("add_kye"), std::string::npos) << r.error().message;
}

TEST(StudioAutosave, TheDefaultFolderFollowsTheEnvironment) {
  ::setenv("STYLEFOCUS_STUDIO_STATE", "/tmp/sf-state-test", 1);
  EXPECT_EQ(defaultSessionDir(), fs::path("/tmp/sf-state-test"));
  ::unsetenv("STYLEFOCUS_STUDIO_STATE");
  ::setenv("XDG_STATE_HOME", "/tmp/xdg-state", 1);
  EXPECT_EQ(defaultSessionDir(), fs::path("/tmp/xdg-state/stylefocus-studio"));
  ::unsetenv("XDG_STATE_HOME");
  ::setenv("HOME", "/home/someone", 1);
  EXPECT_EQ(defaultSessionDir(), fs::path("/home/someone/.local/state/stylefocus-studio"));
}
