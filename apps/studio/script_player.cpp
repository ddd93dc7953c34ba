// Scripts replayed (issue 14): the steps of sf/studio/script.h, one per UI frame, through the
// same StudioApp handlers the mouse and keys use. A step that needs the worker (a click's pick,
// wait_idle) waits without blocking: it is tried again next frame. Paths: "open" is relative to
// the script's folder, outputs (save, export, screenshot) to the working directory.
#include <chrono>
#include <cstdio>

#include "studio_app.h"

namespace sf::studio_app {
namespace fs = std::filesystem;

ScriptPlayer::ScriptPlayer(StudioApp& app, std::vector<studio::ScriptStep> steps, fs::path baseDir)
    : app_(app), steps_(std::move(steps)), mergeKeys_(studio::replayMergeKeys(steps_)), baseDir_(std::move(baseDir)) {}

fs::path ScriptPlayer::resolve(const std::string& p) const {
  fs::path q(p);
  return q.is_absolute() ? q : baseDir_ / q;
}

bool ScriptPlayer::step() {
  if (failed_) return false;
  while (next_ < steps_.size()) {
    const studio::ScriptStep& s = steps_[next_];
    const bool interactive = s.step == "drag_param" || s.step == "orbit" || s.step == "pan" || s.step == "zoom";
    const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    if (interactive && segmentStart_ < 0) {
      segmentStart_ = now;
      segmentFrames_ = app_.viewport.framesShown;
    } else if (!interactive && segmentStart_ >= 0) {
      app_.interactiveSeconds += now - segmentStart_;
      app_.interactiveFrames += app_.viewport.framesShown - segmentFrames_;
      segmentStart_ = -1;
    }
    if (s.step != "wait_idle" && s.step != "wait_frames" && s.step != "screenshot") bandsHold_ = false;
    if (bandsHold_) app_.emphasisWanted = true;
    if (!runStep(s)) return true;  // waits: again next frame
    if (failed_) return false;
    ++next_;
    waitFrames_ = -1;
    dragFrame_ = -1;
    // Steps that change what is drawn end the frame: the next step sees their effect.
    if (s.step != "wait_idle" && s.step != "wait_frames") return true;
  }
  return false;
}

bool ScriptPlayer::runStep(const studio::ScriptStep& s) {
  const auto& a = s.args;
  auto fail = [&](const std::string& what) {
    std::fprintf(stderr, "stylefocus: error: %s:%d: %s: %s\n", app_.options.script.c_str(), s.line, s.step.c_str(),
                 what.c_str());
    failed_ = true;
    return true;
  };
  auto check = [&](const Status& st) {
    if (!st.ok()) fail(st.error().message);
    return true;
  };
  // Nothing runs while a click's pick is on its way, or while a model loads (the one named on
  // the command line too): a recording's first steps were made on the loaded model, and a camera
  // step before it would do nothing.
  if (app_.viewport.pendingPick || app_.modelLoadPending()) return false;
  const std::string where = "script line " + std::to_string(s.line);
  if (s.step == "open") {
    // Opened once, then waited for: the model loads off the UI thread; its error fails the step.
    if (!openIssued_) {
      const fs::path p = resolve(a.at("path").get<std::string>());
      // "ask": as the UI opens (the unsaved-changes prompt may ask first; answer_unsaved answers).
      if (Status st = a.value("ask", false) ? app_.openFromUi(p) : app_.open(p); !st.ok()) return fail(st.error().message);
      if (app_.unsavedAsking()) return true;
      openIssued_ = true;
    }
    if (app_.modelLoadPending()) return false;
    openIssued_ = false;
    if (auto e = app_.takeLoadError()) return fail(e->message);
    return true;
  }
  if (s.step == "answer_unsaved") {
    auto c = studio::parseUnsavedChoice(a.at("choice").get<std::string>());
    if (!c.ok()) return fail(c.error().message);
    return check(app_.answerUnsaved(*c));
  }
  if (s.step == "click") {
    app_.click(a.at("x").get<float>(), a.at("y").get<float>(), a.value("shift", false));
    return true;
  }
  if (s.step == "drag_param") {
    const std::string key = a.at("key").get<std::string>();
    const nlohmann::json to = a.at("to");
    const int frames = std::max(1, a.value("frames", 10));
    if (dragFrame_ < 0) {
      ++gesture_;
      dragFrame_ = 0;
      const auto* e = style::styleParams().find(key);
      dragFrom_ = (e && to.is_number()) ? style::styleParams().get(app_.shownStyle(), *e).get<double>() : 0.0;
    }
    ++dragFrame_;
    nlohmann::json v = to;
    if (to.is_number() && dragFrame_ < frames)
      v = dragFrom_ + (to.get<double>() - dragFrom_) * static_cast<double>(dragFrame_) / frames;
    dragParam(app_, key, v, "script-drag:" + key + "#" + std::to_string(gesture_));
    const bool done = dragFrame_ >= frames || !to.is_number();
    if (done && (key == "focus.d0" || key == "focus.d1")) bandsHold_ = true;
    return done;
  }
  if (s.step == "action") {
    auto act = studio::actionFromJson(a.at("action"), where);
    if (!act) return fail(act.error().message);
    if (!app_.edit(*act)) return fail("the action was refused (see the warning above)");
    return true;
  }
  const std::string key = "script#" + std::to_string(s.line);
  if (s.step == "orbit") {
    app_.orbit(a.value("dx", 0.f), a.value("dy", 0.f), mergeKeys_[next_]);
    return true;
  }
  if (s.step == "pan") {
    app_.pan(a.value("dx", 0.f), a.value("dy", 0.f), mergeKeys_[next_]);
    return true;
  }
  if (s.step == "zoom") {
    app_.zoom(a.value("amount", 1.f), key);
    return true;
  }
  if (s.step == "frame_all") {
    app_.frameAll();
    return true;
  }
  if (s.step == "predicted_gaze") {
    app_.setPredictedGaze(a.at("on").get<bool>());
    return true;
  }
  if (s.step == "undo") {
    if (!app_.undo()) return fail("nothing to undo");
    return true;
  }
  if (s.step == "redo") {
    if (!app_.redo()) return fail("nothing to redo");
    return true;
  }
  if (s.step == "save") return check(app_.save(a.at("path").get<std::string>()));
  if (s.step == "export") {
    if (!exportStarted_) {
      if (!app_.workerIdle()) return false;
      if (Status st = app_.exportImage(a.at("path").get<std::string>()); !st.ok()) return fail(st.error().message);
      exportStarted_ = true;
      return false;
    }
    if (exportRunning(app_)) return false;
    exportStarted_ = false;
    if (auto r = exportResult(app_); r && !r->ok()) return fail(r->error().message);
    return true;
  }
  if (s.step == "wait_frames") {
    if (waitFrames_ < 0) waitFrames_ = a.value("count", 1);
    return waitFrames_-- <= 0;
  }
  if (s.step == "wait_idle") return app_.workerIdle();
  if (s.step == "screenshot") {
    // Two frames after the state settled, so that every panel has laid itself out.
    if (!app_.workerIdle()) return false;
    if (waitFrames_ < 0) waitFrames_ = 2;
    if (waitFrames_-- > 0) return false;
    return check(app_.screenshot(a.at("path").get<std::string>()));
  }
  if (s.step == "quit") {
    app_.quitConfirmed = true;
    app_.requestQuit();
    return true;
  }
  return fail("unknown step");
}

}  // namespace sf::studio_app
