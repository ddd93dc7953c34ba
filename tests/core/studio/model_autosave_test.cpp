// The autosave: a session left by a "killed" studio (the object dropped without clear) comes
// back whole; an unchanged history is not written again; a damaged file is named and kept aside.
#include <cstdlib>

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
  // Marked old: a rewrite would give it the time of now.
  const auto old = fs::file_time_type::clock::now() - std::chrono::hours(24);
  fs::last_write_time(a.sessionFile(), old);
  ASSERT_TRUE(a.save(h).ok());
  EXPECT_EQ(fs::last_write_time(a.sessionFile()), old);
  ASSERT_TRUE(h.apply(act("set_param", {{"key", "focus.d0"}, {"value", 0.1}})).ok());
  ASSERT_TRUE(a.save(h).ok());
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
  EXPECT_EQ(fs::last_write_time(b.sessionFile()), old);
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
