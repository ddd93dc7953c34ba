// Scripts: JSON lines with comments, every step's fields checked with errors naming the file and
// line, and a recording read back as the steps that made it.
#include <fstream>

#include <gtest/gtest.h>

#include "sf/base/atomic_file.h"
#include "model_test_util.h"
#include "sf/studio/history.h"
#include "sf/studio/script.h"
#include "test_support.h"

using namespace sf;
using namespace sf::studio;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const char* kScript =
    "# a session\n"
    "{\"step\": \"open\", \"path\": \"scene.json\"}\n"
    "\n"
    "   {\"step\": \"click\", \"x\": 640, \"y\": 360, \"shift\": true}\r\n"
    "{\"step\": \"drag_param\", \"key\": \"focus.d1\", \"to\": 0.6, \"frames\": 10}\n"
    "{\"step\": \"action\", \"action\": {\"type\": \"add_key\", \"args\": {\"time\": 2}}}\n"
    "{\"step\": \"orbit\", \"dx\": 40, \"dy\": 0}\n"
    "{\"step\": \"pan\", \"dx\": -3, \"dy\": 5.5}\n"
    "{\"step\": \"zoom\", \"amount\": 1.2}\n"
    "{\"step\": \"frame_all\"}\n"
    "{\"step\": \"predicted_gaze\", \"on\": true}\n"
    "{\"step\": \"undo\"}\n"
    "{\"step\": \"redo\"}\n"
    "{\"step\": \"save\", \"path\": \"out.json\"}\n"
    "{\"step\": \"export\", \"path\": \"out.png\"}\n"
    "{\"step\": \"wait_frames\", \"count\": 5}\n"
    "{\"step\": \"wait_idle\"}\n"
    "{\"step\": \"screenshot\", \"path\": \"step1.png\"}\n"
    "{\"step\": \"open\", \"path\": \"b.obj\", \"ask\": true}\n"
    "{\"step\": \"answer_unsaved\", \"choice\": \"discard\"}\n"
    "{\"step\": \"quit\"}";

std::string errorOf(const std::string& text) {
  auto r = parseScript(text, "demo.script");
  EXPECT_FALSE(r.ok()) << text;
  return r.ok() ? std::string() : r.error().message;
}

}  // namespace

TEST(StudioScript, ParsesEveryStepWithItsLine) {
  auto steps = parseScript(kScript, "demo.script");
  ASSERT_TRUE(steps.ok()) << steps.error().message;
  ASSERT_EQ(steps->size(), 19u);
  EXPECT_EQ(steps->size(), scriptStepNames().size() + 1);  // every step kind, and open twice
  EXPECT_EQ((*steps)[0].step, "open");
  EXPECT_EQ((*steps)[0].line, 2);
  EXPECT_EQ((*steps)[0].args, json({{"path", "scene.json"}}));
  EXPECT_EQ((*steps)[1].step, "click");
  EXPECT_EQ((*steps)[1].line, 4);
  EXPECT_EQ((*steps)[1].args.at("shift"), true);
  EXPECT_EQ((*steps)[3].args.at("action").at("type"), "add_key");
  EXPECT_EQ(steps->back().line, 21);
}

TEST(StudioScript, ErrorsNameFileLineStepAndField) {
  EXPECT_EQ(errorOf("# x\n{\"step\": \"drag_param\", \"key\": \"focus.d1\"}"), "demo.script:2: drag_param: missing \"to\"");
  EXPECT_EQ(errorOf("{\"step\": \"click\", \"x\": \"left\", \"y\": 3}"),
            "demo.script:1: click: x: expected a finite number, got \"left\"");
  EXPECT_NE(errorOf("{\"step\": \"clik\", \"x\": 1, \"y\": 3}").find("demo.script:1: unknown step \"clik\" (did you mean \"click\"?)"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"step\": \"zoom\", \"amont\": 2}").find("demo.script:1: zoom: unknown field \"amont\" (did you mean \"amount\"?)"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"step\": \"zoom\", \"amount\": 0}").find("zoom: amount: expected a number above 0"), std::string::npos);
  EXPECT_NE(errorOf("{\"step\": \"wait_frames\", \"count\": 2.5}").find("wait_frames: count:"), std::string::npos);
  EXPECT_NE(errorOf("\n\n{\"step\": \"undo\"\n").find("demo.script:3: invalid JSON"), std::string::npos);
  EXPECT_NE(errorOf("[1, 2]").find("demo.script:1: a step is a JSON object"), std::string::npos);
  EXPECT_NE(errorOf("{\"step\": \"action\", \"action\": {\"type\": \"undo_all\"}}").find("demo.script:1: action: action: unknown action"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"step\": \"open\", \"path\": \"\"}").find("open: path: expected a non-empty string"), std::string::npos);
  EXPECT_NE(errorOf("{\"step\": \"open\", \"path\": \"a.obj\", \"ask\": 1}").find("open: ask: expected true or false"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"step\": \"answer_unsaved\", \"choice\": \"discrad\"}")
                .find("answer_unsaved: choice: expected save, save_as, discard or cancel, got \"discrad\" (did you mean \"discard\"?)"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"step\": \"answer_unsaved\"}").find("answer_unsaved: missing \"choice\""), std::string::npos);
}

TEST(StudioScript, ARecordingReadsBackAsItsSteps) {
  auto steps = parseScript(kScript, "demo.script");
  ASSERT_TRUE(steps.ok());
  const fs::path file = sf::test::freshDir("studio_script_record") / "rec" / "session.script";
  auto rec = ScriptRecorder::open(file);
  ASSERT_TRUE(rec.ok()) << rec.error().message;
  for (const auto& s : *steps) {
    ASSERT_TRUE(rec->record(s).ok());
    // Flushed per line: the file already holds every step so far.
    auto sofar = loadScript(file);
    ASSERT_TRUE(sofar.ok()) << sofar.error().message;
    ASSERT_EQ(sofar->back().step, s.step);
  }
  auto back = loadScript(file);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->size(), steps->size());
  for (std::size_t i = 0; i < steps->size(); ++i) {
    EXPECT_EQ((*back)[i].step, (*steps)[i].step);
    EXPECT_EQ((*back)[i].args, (*steps)[i].args);
    EXPECT_EQ((*back)[i].line, static_cast<int>(i) + 1);
  }
  // One line each, the step first.
  EXPECT_EQ(scriptLine((*steps)[0]), "{\"step\": \"open\", \"path\": \"scene.json\"}");
  // Opening again starts a new recording.
  ASSERT_TRUE(ScriptRecorder::open(file).ok());
  auto empty = loadScript(file);
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(empty->empty());
}

TEST(StudioScript, AMissingOrUnwritableFileIsNamed) {
  auto r = loadScript("/nonexistent/dir/x.script");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("/nonexistent/dir/x.script"), std::string::npos);
  const fs::path dir = sf::test::freshDir("studio_script_unwritable");
  auto rec = ScriptRecorder::open(dir);  // a folder, not a file
  ASSERT_FALSE(rec.ok());
  EXPECT_NE(rec.error().message.find(dir.string()), std::string::npos);
}

// A mouse drag is one undo step in the UI; replayed from its recording it must be one too.
TEST(StudioScript, ADragsRecordedStepsReplayAsOneUndoStep) {
  const char* text =
      "{\"step\": \"wait_idle\"}\n"
      "{\"step\": \"orbit\", \"dx\": 4, \"dy\": 0, \"gesture\": 3}\n"
      "{\"step\": \"orbit\", \"dx\": 5, \"dy\": 1, \"gesture\": 3}\n"
      "{\"step\": \"pan\", \"dx\": 2, \"dy\": 0, \"gesture\": 3}\n"  // the same press, another button
      "{\"step\": \"orbit\", \"dx\": 1, \"dy\": 0, \"gesture\": 4}\n"  // the next drag
      "{\"step\": \"orbit\", \"dx\": 4, \"dy\": 0}\n"                  // hand-written: one run
      "{\"step\": \"orbit\", \"dx\": 4, \"dy\": 0}\n"
      "{\"step\": \"zoom\", \"amount\": 1.2}\n"
      "{\"step\": \"orbit\", \"dx\": 4, \"dy\": 0}\n"  // a new run after the zoom
      "{\"step\": \"pan\", \"dx\": 1, \"dy\": 1}\n"
      "{\"step\": \"pan\", \"dx\": 1, \"dy\": 1}\n";
  auto steps = parseScript(text, "drags.script");
  ASSERT_TRUE(steps.ok()) << steps.error().message;
  const std::vector<std::string> keys = replayMergeKeys(*steps);
  ASSERT_EQ(keys.size(), steps->size());
  EXPECT_EQ(keys[0], "");
  EXPECT_EQ(keys[7], "");
  EXPECT_EQ(keys[1], keys[2]);
  EXPECT_EQ(keys[1], cameraDragKey("orbit", 3));  // the key the UI gave the drag it recorded
  EXPECT_EQ(keys[3], cameraDragKey("pan", 3));
  EXPECT_EQ(keys[5], keys[6]);
  EXPECT_EQ(keys[9], keys[10]);
  const std::size_t groups[] = {1, 3, 4, 5, 8, 9};  // each the first step of a drag
  for (std::size_t a : groups)
    for (std::size_t b : groups)
      if (a != b) {
        EXPECT_NE(keys[a], keys[b]) << "steps " << a << " and " << b;
      }

  // Through the undo history as the player applies them: one step per drag, and the zoom.
  History h(sf::studio::test::startDoc());
  for (std::size_t i = 0; i < steps->size(); ++i) {
    const auto& s = (*steps)[i];
    if (s.step == "wait_idle") continue;
    const double dx = s.args.value("dx", 0.0) + static_cast<double>(i);
    ASSERT_TRUE(h.apply(sf::studio::test::act("set_camera", {{"camera", {{"eye", {10 + dx, 4, 8}}, {"target", {0, 1, 0}}}}}), keys[i]).ok());
  }
  EXPECT_EQ(h.size(), 7u);  // gesture 3 orbit, gesture 3 pan, gesture 4, the run, the zoom, the orbit, the pans
  // A gesture is a whole number.
  EXPECT_FALSE(parseScript("{\"step\": \"orbit\", \"dx\": 1, \"dy\": 0, \"gesture\": -1}\n", "bad.script").ok());
}
