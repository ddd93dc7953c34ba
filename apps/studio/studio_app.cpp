// stylefocus-studio's loop (issue 14): one UI frame at a time — take the worker's newest finished
// frame, draw the panels, run a script step, submit the document's frame if it changed — and the
// handlers every input goes through. The UI thread never renders and never waits on the worker.
#include "studio_app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>  // the caret blink timer (StudioApp::needs)
#include <opencv2/imgproc.hpp>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "sf/backends/open_backend.h"
#include "sf/base/atomic_file.h"
#include "sf/base/paths.h"
#include "sf/frame/frame_setup.h"
#include "sf/io/scene_file.h"
#include "sf/studio/composition_file.h"
#include "sf/studio/file_browser.h"
#include "sf/studio/key_at_playhead.h"
#include "sf/scene/load_model.h"

namespace sf::studio_app {
namespace fs = std::filesystem;
using studio::Action;

namespace {

double nowSeconds() {
  using clock = std::chrono::steady_clock;
  static const auto t0 = clock::now();
  return std::chrono::duration<double>(clock::now() - t0).count();
}

StudioApp* gApp = nullptr;


void dropCallback(GLFWwindow*, int count, const char** paths) {
  if (!gApp || count < 1) return;
  if (Status st = gApp->openFromUi(paths[0]); !st.ok()) gApp->notifications.error(st.error().message);
}

}  // namespace

void Texture::upload(const cv::Mat& bgr, bool smooth) {
  if (bgr.empty()) return;
  const bool fresh = !id;
  if (fresh) glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  // Shown at its own size: nearest is exact and the cheapest on a software rasteriser.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, smooth ? GL_LINEAR : GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, smooth ? GL_LINEAR : GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  // BGRA bytes into RGBA8 storage: the layout drivers keep textures in (Mesa's B8G8R8A8), so the
  // upload is a copy, not a per-texel conversion; the storage is reused while the size holds. The
  // worker's display (BGRA) is uploaded as it is; anything else is converted first, into a buffer
  // of the texture's own.
  const cv::Mat* src = &bgr;
  if (bgr.channels() != 4 || !bgr.isContinuous()) {
    if (bgr.channels() == 4) bgr.copyTo(converted_);
    else cv::cvtColor(bgr, converted_, cv::COLOR_BGR2BGRA);
    src = &converted_;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  if (fresh || src->cols != width || src->rows != height)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, src->cols, src->rows, 0, GL_BGRA, GL_UNSIGNED_BYTE, src->data);
  else
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, src->cols, src->rows, GL_BGRA, GL_UNSIGNED_BYTE, src->data);
  width = src->cols;
  height = src->rows;
}

void Texture::release() {
  if (id) glDeleteTextures(1, &id);
  id = 0;
}

StudioApp::StudioApp(AppOptions o) : options(std::move(o)) { gApp = this; }

StudioApp::~StudioApp() {
  player_.reset();
  worker.reset();
  gApp = nullptr;
}

void StudioApp::record(const std::string& step, nlohmann::json args) {
  if (!recorder || player_) return;
  studio::ScriptStep s;
  s.step = step;
  s.args = std::move(args);
  if (Status st = recorder->record(s); !st.ok()) notifications.error(st.error().message);
}

const style::Style& StudioApp::resolvedStyle() {
  if (styleVersion_ != version_) {
    auto st = frame::resolveStyle(doc().scene, {});
    if (st) style_ = *st;
    styleVersion_ = version_;
  }
  return style_;
}

const Result<frame::RenderSetup>& StudioApp::viewSetup() {
  const int w = viewport.renderW, h = viewport.renderH;
  if (!viewSetup_ || viewSetupVersion_ != version_ || viewSetupW_ != w || viewSetupH_ != h) {
    viewSetup_.emplace(resolver_->setupAt(viewDocument(), doc().time, w, h));
    viewSetupVersion_ = version_;
    viewSetupW_ = w;
    viewSetupH_ = h;
  }
  return *viewSetup_;
}

const frame::RenderSetup* StudioApp::shownSetup() {
  const auto& a = doc().scene.animation;
  if (doc().mode != studio::Mode::Scene || !scene_ || !resolver_ || !a || a->keys.empty()) return nullptr;
  const auto& r = viewSetup();
  return r.ok() ? &*r : nullptr;
}

const style::Style& StudioApp::shownStyle() {
  const frame::RenderSetup* s = shownSetup();
  return s ? s->style : resolvedStyle();
}

focus::Focus StudioApp::shownFocus() {
  if (const frame::RenderSetup* s = shownSetup()) return s->focus;
  return scene_ ? focus::focusOrCentre(doc().scene.focus, *scene_) : doc().scene.focus.value_or(focus::Focus{});
}

void StudioApp::addKeyAtPlayhead() {
  const frame::RenderSetup* shown = shownSetup();
  editRecorded(Action{"add_key", shown && scene_ ? studio::addKeyArgs(doc(), *shown, *scene_)
                                                 : nlohmann::json{{"time", doc().time}}});
}

void StudioApp::changed() {
  ++version_;
  if (autosave_) {
    if (Status st = autosave_->save(history_); !st.ok()) notifications.error(st.error().message);
  }
}

Status StudioApp::loadSceneModel() {
  if (doc().mode != studio::Mode::Scene) return okStatus();
  const std::string path = doc().scene.modelPath().string();
  if ((path == sceneModelPath_ && scene_) || path == loader_.loadingPath()) return okStatus();
  // Seconds for a large model: on a thread of its own (the UI keeps drawing, "loading ..."). Until
  // it arrives nothing is drawn, picked or framed on the model that was open.
  scene::LoadOptions lo;
  lo.upAxis = doc().scene.up;
  loader_.start(path, lo);
  scene_.reset();
  resolver_.reset();
  sceneModelPath_.clear();
  viewport.texture.release();
  viewport.shown.release();
  return okStatus();
}

void StudioApp::pollModelLoad() {
  // The viewport's framing comes with the model, made on the load's thread.
  if (loader_.loading() && viewport.renderH > 0)
    loader_.frameFor(doc().scene.camera.framing, static_cast<float>(viewport.renderW) / static_cast<float>(viewport.renderH));
  auto r = loader_.take();
  if (!r) return;
  if (!r->ok()) {
    if (player_ && player_->waitingForOpen()) {  // the script's "open" step reports it
      loadError_ = r->error();
      return;
    }
    if (options.screenshot.empty() || player_) {
      notifications.error(r->error().message);
      return;
    }
    // Nobody at the window (a --screenshot run): the error and a non-zero exit, no picture.
    std::fprintf(stderr, "stylefocus: error: %s\n", r->error().message.c_str());
    exitCode_ = 1;
    quitConfirmed = true;
    quitRequested = true;
    return;
  }
  for (const auto& w : (*r)->scene->warnings) notifications.note(w);
  scene_ = (*r)->scene;
  resolver_ = std::make_unique<studio::ViewResolver>(scene_);
  if ((*r)->framing) resolver_->adopt(*(*r)->framing);
  sceneModelPath_ = (*r)->path;
  worker->setScene(scene_, {doc().scene.colourRules, cacheDir()});
  viewport.submittedVersion = 0;
}

Status StudioApp::open(const fs::path& path) {
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  if (!fs::exists(abs, ec)) return Error{abs.string() + ": no such file"};
  if (studio::isCompositionFile(abs)) {  // Image mode, as it was saved
    SF_ASSIGN(studio::ImageDoc image, studio::loadCompositionFile(abs));
    SF_TRY(studio::checkCompositionInput(abs, image));
    studio::Document d = doc();
    SF_ASSIGN(d, studio::applyAction(d, Action{"open_image", {{"path", image.input}}}));
    d.image = std::move(image);
    d.path = abs;
    resetHistory(d);
  } else if (studio::isPhotoOrVideo(abs)) {  // Image mode; anything else is a scene or a model
    // A fresh image document through the open_image action, whose mode and playhead (a video
    // opens at its first frame) are then this open's too.
    studio::Document d = doc();
    d.image = studio::ImageDoc{};
    d.path.clear();
    SF_ASSIGN(d, studio::applyAction(d, Action{"open_image", {{"path", abs.string()}}}));
    resetHistory(d);
  } else {
    auto sf = io::sceneOrModel(abs);
    if (!sf) return sf.error();
    SF_ASSIGN(studio::Document d, studio::defaultDocument());
    d.scene = *sf;
    d.path = io::isSceneFile(abs) ? abs : fs::path();
    resetHistory(d);
  }
  if (recent_)
    if (Status st = recent_->add(abs); !st.ok()) notifications.error(st.error().message);
  changed();
  if (Status st = loadSceneModel(); !st.ok()) return st;
  viewport.submittedVersion = 0;
  // A photo or a video is opened by the preview's job, which says so (or what went wrong).
  if (doc().mode != studio::Mode::Image) notifications.note("opened " + abs.filename().string());
  return okStatus();
}

Status StudioApp::save(const fs::path& path) {
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  if (doc().mode == studio::Mode::Image) SF_TRY(studio::saveCompositionFile(abs, doc().image));
  else SF_TRY(io::saveSceneFile(abs, studio::sceneForFile(doc().scene, abs)));
  history_.markSaved(abs);  // Ctrl+S saves here from now on
  changed();
  notifications.note("saved " + abs.filename().string());
  return okStatus();
}

bool StudioApp::edit(const Action& a, const std::string& mergeKey) {
  Status st = history_.apply(a, mergeKey);
  if (!st.ok()) {
    notifications.error(st.error().message);
    return false;
  }
  unkeyed_.note(a, doc());
  changed();
  if (a.type == "set_mode" || a.type == "open_image") {
    if (Status ls = loadSceneModel(); !ls.ok()) notifications.error(ls.error().message);
  }
  return true;
}

bool StudioApp::editRecorded(const Action& a) {
  record("action", {{"action", studio::actionToJson(a)}});
  return edit(a);
}

void StudioApp::resetHistory(studio::Document d) {
  history_.reset(std::move(d));
  unkeyed_.clear();  // an edit of the document that was open
}

bool StudioApp::undo() {
  if (!history_.undo()) return false;
  unkeyed_.clear();
  changed();
  return true;
}

bool StudioApp::redo() {
  if (!history_.redo()) return false;
  unkeyed_.clear();
  changed();
  return true;
}

void StudioApp::click(float windowX, float windowY, bool shift) {
  const ViewportState& v = viewport;
  const float u = (windowX - v.x) / v.w, t = (windowY - v.y) / v.h;
  if (u < 0 || u > 1 || t < 0 || t > 1 || !scene_ || doc().mode != studio::Mode::Scene) return;
  if (shownFocus().model == focus::FocusModel::Point2D && !shift) {
    edit(Action{"set_focus", {{"focus", {{"model", "2d"}, {"point", {u, t}}}}}});
    return;
  }
  const auto& setup = viewSetup();
  if (!setup) {
    notifications.error(setup.error().message);
    return;
  }
  studio::FrameRequest r;
  r.id = viewport.nextId++;
  r.spec = frame::frameSpecFor(*setup);
  r.pickAt = glm::ivec2(static_cast<int>(u * (v.renderW - 1) + 0.5f), static_cast<int>(t * (v.renderH - 1) + 0.5f));
  viewport.pendingPick = r.id;
  viewport.pendingShift = shift;
  viewport.submittedVersion = version_;
  worker->submit(std::move(r));
}

void StudioApp::finishPick(const studio::FinishedFrame& f) {
  viewport.pendingPick.reset();
  if (!f.pick) {
    notifications.note("nothing under the cursor: the focus stays");
    return;
  }
  const std::optional<focus::Focus> cur = shownFocus();  // what the panel lists (a keyed scene: at the playhead)
  if (cur && cur->model == focus::FocusModel::Segmentation && scene_ && f.pick->component >= 0 &&
      static_cast<std::size_t>(f.pick->component) < scene_->components.size()) {
    // Segmentation: a click toggles the component under the cursor in focus, and the list shows it.
    const std::string name = scene_->components[static_cast<std::size_t>(f.pick->component)].name;
    viewport.revealComponent = name;
    nlohmann::json values = nlohmann::json::array();
    bool had = false;
    for (const auto& r : cur->segments) {
      if (r.pattern == name) {
        had = true;
        continue;
      }
      values.push_back({{"pattern", r.pattern}, {"value", r.value}});
    }
    if (!had) values.push_back({{"pattern", name}, {"value", 1.0}});
    edit(Action{"set_focus", {{"focus", {{"model", "segment"}, {"values", values}, {"default", cur->segmentDefault}}}}});
    return;
  }
  const glm::vec3 p = f.pick->position;
  const char* model = viewport.pendingShift ? "plane" : "3d";
  edit(Action{"set_focus", {{"focus", {{"model", model}, {"point", {p.x, p.y, p.z}}}}}});
}

// The orbit camera of the document's current view: through the resolver, which keeps the
// framing (the free studio::setupAt frames the model and colours its components at each call:
// 2-8 ms on the city, at every step of an orbit).
std::optional<studio::OrbitCamera> StudioApp::orbitCamera() {
  if (!scene_ || !resolver_) return std::nullopt;
  const auto& setup = viewSetup();
  if (!setup) return std::nullopt;
  return studio::OrbitCamera::from(setup->camera);
}

void StudioApp::orbit(float dx, float dy, const std::string& mergeKey) {
  auto oc = orbitCamera();
  if (!oc) return;
  oc->orbit(dx, dy, static_cast<int>(viewport.h));
  edit(Action{"set_camera", {{"camera", studio::cameraJson(oc->camera(*scene_))}}}, mergeKey);
}

void StudioApp::pan(float dx, float dy, const std::string& mergeKey) {
  auto oc = orbitCamera();
  if (!oc) return;
  oc->pan(dx, dy, static_cast<int>(viewport.h));
  edit(Action{"set_camera", {{"camera", studio::cameraJson(oc->camera(*scene_))}}}, mergeKey);
}

void StudioApp::zoom(float factor, const std::string& mergeKey) {
  auto oc = orbitCamera();
  if (!oc) return;
  oc->zoom(factor);
  edit(Action{"set_camera", {{"camera", studio::cameraJson(oc->camera(*scene_))}}}, mergeKey);
}

void StudioApp::frameAll() {
  auto oc = orbitCamera();
  if (!oc) return;
  oc->frameAll(*scene_, viewport.w / std::max(1.f, viewport.h));
  edit(Action{"set_camera", {{"camera", studio::cameraJson(oc->camera(*scene_))}}});
}

void StudioApp::requestQuit() { quitRequested = true; }

Status StudioApp::screenshot(const fs::path& path) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  pendingScreenshots.push_back(path);
  return okStatus();
}

const studio::Document& StudioApp::viewDocument() {
  const int w = viewport.renderW, h = viewport.renderH;
  if (viewDocVersion_ == version_ && framed_ && framed_->width == w && framed_->height == h) return viewDoc_;
  // At the playhead of a keyed scene, the edits not yet keyed show (sf/studio/unkeyed_edits.h).
  viewDoc_ = studio::withUnkeyedEdits(doc(), unkeyed_, doc().time);
  viewDocVersion_ = version_;
  const io::CameraSpec& cs = doc().scene.camera;
  if (!cs.automatic || !scene_) return viewDoc_;
  const std::string model = doc().scene.modelPath().string();
  if (!framed_ || !(framed_->spec == cs) || framed_->width != w || framed_->height != h || framed_->model != model) {
    studio::Document still = doc();
    still.scene.animation.reset();
    auto setup = resolver_->setupAt(still, 0, w, h);
    if (!setup) return viewDoc_;  // the error shows when the frame is asked for
    framed_ = FramedCamera{cs, w, h, model, setup->camera};
  }
  viewDoc_.scene.camera.automatic = false;
  viewDoc_.scene.camera.camera = framed_->camera;
  return viewDoc_;
}

studio::FrameNeeds StudioApp::needs() const {
  studio::FrameNeeds n;
  n.continuous = player_ || image.playing || timeline.playing || !options.screenshot.empty();
  n.working = !workerIdle() || thumbnailsPending(*this) || loader_.loading();
  n.progress = exportRunning(*this);
  // A notification's end; a text field's caret blinks (ImGui: on for 0.8 s of every 1.2 s).
  const double t = ImGui::GetTime();
  for (const auto& item : notifications.items) n.nextChangeIn = std::min(n.nextChangeIn, std::max(0.0, item.until - t));
  if (ImGui::GetIO().WantTextInput) {
    const ImGuiContext& g = *ImGui::GetCurrentContext();
    const double blink = g.InputTextState.ID != 0 && g.InputTextState.ID == g.ActiveId
                             ? studio::caretBlinkChangeIn(g.InputTextState.CursorAnim)
                             : 0.2;  // text input wanted elsewhere: poll as before
    n.nextChangeIn = std::min(n.nextChangeIn, blink);
  }
  // A modal's dimmed background fades in over ImGui's first frames (about 0.2 s).
  if (popupOpenedAt_ >= 0 && ImGui::GetTime() - popupOpenedAt_ < 0.3) n.continuous = true;
  return n;
}

bool StudioApp::workerIdle() const {
  if (autosave_ && !autosave_->idle()) return false;
  if (doc().mode == studio::Mode::Image) return imagePreviewIdle(*this);
  if (loader_.loading()) return false;
  return !viewport.pendingPick && viewport.submittedVersion == version_ && viewport.shownId + 1 == viewport.nextId &&
         !worker->busy();
}

void StudioApp::pollWorker() {
  auto f = worker->takeFinished();
  if (!f) return;
  if (takeThumbnail(*this, *f)) {
    viewport.shownId = std::max(viewport.shownId, f->id);
    return;
  }
  if (!f->error.empty()) notifications.error(f->error);
  if (!f->image.empty() && !loader_.loading()) {  // a frame of the model being replaced: dropped
    viewport.shown = f->image;
    // The worker made the display (BGRA, tinted where asked): a frame asked with the bands that
    // comes after they were let go shows untinted.
    // A frame drawn with the predicted gaze after it was switched off shows without it.
    const bool display = f->bands == viewport.bandsOverlay && (!f->predictedGaze || predictedGaze) && !f->display.empty();
    viewport.texture.upload(display ? f->display : f->image);
    viewport.gazeShown.reset();
    if (display && f->predictedGaze) viewport.gazeShown = std::pair{f->predictedE, f->meanE};
    ++viewport.framesShown;
  }
  viewport.shownId = f->id;
  if (viewport.pendingPick && *viewport.pendingPick == f->id) finishPick(*f);
}

void StudioApp::togglePredictedGaze() {
  record("predicted_gaze", {{"on", !predictedGaze}});
  setPredictedGaze(!predictedGaze);
}

void StudioApp::setPredictedGaze(bool on) {
  predictedGaze = on;
  viewport.submittedVersion = 0;  // the frame again, with or without it
}

void StudioApp::submitIfChanged() {
  if (doc().mode != studio::Mode::Scene || !scene_) return;
  const bool bands = emphasisWanted;
  if (bands != viewport.bandsOverlay) {
    viewport.bandsOverlay = bands;
    viewport.submittedVersion = 0;
    if (!bands && !viewport.shown.empty()) viewport.texture.upload(viewport.shown);
  }
  if (viewport.submittedVersion == version_ || viewport.pendingPick) return;
  const auto& setup = viewSetup();
  if (!setup) {
    notifications.error(setup.error().message);
    viewport.submittedVersion = version_;
    return;
  }
  studio::FrameRequest r;
  r.id = viewport.nextId++;
  r.spec = frame::frameSpecFor(*setup);
  r.bands = bands;
  r.predictedGaze = predictedGaze;
  // One sample + FXAA while the user works (the benchmarks' interactive setting); the worker
  // draws the still's samples once it has been idle a moment.
  r.interactive = true;
  worker->submit(std::move(r));
  viewport.submittedVersion = version_;
}

void StudioApp::handleKeys() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) return;  // a dialog has the keys
  const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
  if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Z)) {
    if (shift) {
      record("redo");
      redo();
    } else {
      record("undo");
      undo();
    }
  }
  if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Y)) {
    record("redo");
    redo();
  }
  if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_O)) openFileDialog(*this, studio::BrowseFor::Open);
  if (ctrl && shift && ImGui::IsKeyPressed(GLFW_KEY_S)) {
    openFileDialog(*this, studio::BrowseFor::Save);
  } else if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_S) && doc().path.empty()) {
    openFileDialog(*this, studio::BrowseFor::Save);  // nothing to save to yet
  } else if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_S) && !doc().path.empty()) {
    record("save", {{"path", doc().path.string()}});
    if (Status st = save(doc().path); !st.ok()) notifications.error(st.error().message);
  }
  if (!ctrl && ImGui::IsKeyPressed(GLFW_KEY_F) && doc().mode == studio::Mode::Scene) {
    record("frame_all");
    frameAll();
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_F1)) showHelp = !showHelp;
  if (!ctrl && ImGui::IsKeyPressed(GLFW_KEY_G) && doc().mode == studio::Mode::Scene) togglePredictedGaze();
  if (!ctrl && ImGui::IsKeyPressed(GLFW_KEY_SPACE)) {  // play/pause: the pull, or the video shown
    if (imageIsVideo(*this)) image.playing = !image.playing;
    else timeline.playing = !timeline.playing;
  }
}

void StudioApp::drawMenu() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) openFileDialog(*this, studio::BrowseFor::Open);
    ImGui::Separator();
    const auto recent = recent_ ? recent_->existing() : std::vector<fs::path>{};
    for (std::size_t i = 0; i < recent.size(); ++i) {
      const fs::path& r = recent[i];
      ImGui::PushID(static_cast<int>(i));
      const bool chosen = ImGui::MenuItem(r.filename().string().c_str());
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", r.string().c_str());
      ImGui::PopID();
      if (chosen)
        if (Status st = openFromUi(r); !st.ok()) notifications.error(st.error().message);
    }
    if (!recent.empty()) ImGui::Separator();
    if (ImGui::MenuItem("Save", "Ctrl+S", false, !doc().path.empty())) {
      record("save", {{"path", doc().path.string()}});
      if (Status st = save(doc().path); !st.ok()) notifications.error(st.error().message);
    }
    if (ImGui::MenuItem(doc().mode == studio::Mode::Image ? "Save composition as..." : "Save scene as...", "Ctrl+Shift+S"))
      openFileDialog(*this, studio::BrowseFor::Save);
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) glfwSetWindowShouldClose(window_, 1);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, history_.canUndo())) {
      record("undo");
      undo();
    }
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, history_.canRedo())) {
      record("redo");
      redo();
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    const bool scene = doc().mode == studio::Mode::Scene;
    if (ImGui::MenuItem("Scene mode", nullptr, scene) && !scene) {
      editRecorded(Action{"set_mode", {{"mode", "scene"}}});
    }
    if (ImGui::MenuItem("Image mode", nullptr, !scene) && scene) {
      editRecorded(Action{"set_mode", {{"mode", "image"}}});
    }
    if (ImGui::MenuItem("Frame all", "F", false, scene)) {
      record("frame_all");
      frameAll();
    }
    if (ImGui::MenuItem("Predicted gaze", "G", predictedGaze, scene)) togglePredictedGaze();
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Where a saliency model (BMS) predicts the eye goes in the frame: a prediction, not gaze.\n"
                        "Drawn once the picture settles; docs/evaluation.md");
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    ImGui::MenuItem("Controls", "F1", &showHelp);
    ImGui::EndMenu();
  }
  // The document's name and state on the right.
  std::string title = doc().path.empty() ? std::string("untitled") : doc().path.filename().string();
  if (history_.dirty()) title += " *";
  if (title != windowTitle_) {  // the window's own title too (task bars, window lists)
    windowTitle_ = title;
    glfwSetWindowTitle(window_, (title + " - stylefocus studio").c_str());
  }
  char info[160];
  std::snprintf(info, sizeof info, "%s   |   %s mode   |   step %zu/%zu", title.c_str(), studio::modeName(doc().mode),
                history_.cursor(), history_.size());
  ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(info).x - 16);
  ImGui::TextDisabled("%s", info);
  ImGui::EndMainMenuBar();
}

Status StudioApp::openFromUi(const fs::path& path) {
  if (history_.dirty()) {  // ask first: opening replaces the document
    askUnsaved(path);
    return okStatus();
  }
  record("open", {{"path", path.string()}});
  return open(path);
}

void StudioApp::askUnsaved(std::optional<fs::path> thenOpen) {
  pendingOpen_ = std::move(thenOpen);
  unsavedAsking_ = true;
  showQuitModal = true;
}

Status StudioApp::answerUnsaved(studio::UnsavedChoice choice) {
  using studio::UnsavedChoice;
  if (!unsavedAsking_) return Error{"no unsaved-changes prompt is showing"};
  unsavedAsking_ = false;  // the prompt closes at its next frame
  std::optional<fs::path> thenOpen = std::exchange(pendingOpen_, std::nullopt);
  switch (choice) {
    case UnsavedChoice::Cancel:
      return okStatus();
    case UnsavedChoice::SaveAs:
      // A name and folder first (the file dialog); the quit or the open follows that save.
      openFileDialog(*this, studio::BrowseFor::Save);
      fileDialog.thenQuit = !thenOpen;
      fileDialog.thenOpen = std::move(thenOpen);
      return okStatus();
    case UnsavedChoice::Save:
      if (doc().path.empty()) return Error{"save: the document has no file yet (save as)"};
      record("save", {{"path", doc().path.string()}});
      SF_TRY(save(doc().path));
      break;
    case UnsavedChoice::Discard:
      break;
  }
  if (!thenOpen) {
    quitConfirmed = true;
    glfwSetWindowShouldClose(window_, 1);
    return okStatus();
  }
  record("open", {{"path", thenOpen->string()}});
  return open(*thenOpen);
}

void StudioApp::drawQuitModal() {
  if (showQuitModal) {
    ImGui::OpenPopup("Unsaved changes");
    showQuitModal = false;
  }
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  if (!unsavedAsking_) {  // answered (a button last frame, or a script's answer_unsaved)
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  using studio::UnsavedChoice;
  auto answer = [&](UnsavedChoice c) {
    if (Status st = answerUnsaved(c); !st.ok()) notifications.error(st.error().message);
  };
  const bool opening = pendingOpen_.has_value();
  ImGui::Text("The document has changes that are not saved.");
  if (opening) ImGui::Text("Opening %s replaces it.", pendingOpen_->filename().string().c_str());
  else ImGui::Text("The session is kept: the next start restores it.");
  ImGui::Spacing();
  // A scene without a file yet: its name and folder first (the file dialog), then the same.
  if (doc().path.empty() && ImGui::Button(opening ? "Save as... and open" : "Save as... and quit", ImVec2(170, 0)))
    answer(UnsavedChoice::SaveAs);
  else if (!doc().path.empty() && ImGui::Button(opening ? "Save and open" : "Save and quit", ImVec2(130, 0)))
    answer(UnsavedChoice::Save);
  ImGui::SameLine();
  if (ImGui::Button(opening ? "Open without saving" : "Quit without saving", ImVec2(160, 0))) answer(UnsavedChoice::Discard);
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(80, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
    answer(UnsavedChoice::Cancel);
  ImGui::EndPopup();
}

void StudioApp::layout() {
  drawMenu();
  const ImGuiViewport* mv = ImGui::GetMainViewport();
  const float top = mv->WorkPos.y, W = mv->WorkSize.x, H = mv->WorkSize.y;
  const float side = std::clamp(W * 0.27f, 300.f, 420.f);
  const bool scene = doc().mode == studio::Mode::Scene;
  const bool video = imageIsVideo(*this);
  const float bottom = scene ? 150.f : video ? 44.f : 0.f;
  // No window backgrounds: the clear colour is the panels' colour (on a software rasteriser every
  // layer drawn over the whole window costs milliseconds).
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground;

  ImGui::SetNextWindowPos(ImVec2(0, top));
  ImGui::SetNextWindowSize(ImVec2(side, H));
  if (ImGui::Begin(scene ? "Scene" : "Image", nullptr, fixed | ImGuiWindowFlags_NoTitleBar)) {
    if (scene) {
      if (ImGui::BeginTabBar("side")) {
        if (ImGui::BeginTabItem("Parameters")) {
          drawParamPanel(*this);
          ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Styles")) {
          drawStylePanel(*this);
          ImGui::EndTabItem();
        }
        ImGui::EndTabBar();
      }
    } else {
      drawImagePanel(*this);
    }
  }
  ImGui::End();

  ImGui::SetNextWindowPos(ImVec2(side, top));
  ImGui::SetNextWindowSize(ImVec2(W - side, H - bottom));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  if (ImGui::Begin("Viewport", nullptr, fixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar |
                                            ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoBringToFrontOnFocus)) {
    if (scene) drawViewport(*this);
    else drawImageMode(*this);
  }
  ImGui::End();
  ImGui::PopStyleVar();

  if (scene) {
    ImGui::SetNextWindowPos(ImVec2(side, top + H - bottom));
    ImGui::SetNextWindowSize(ImVec2(W - side, bottom));
    if (ImGui::Begin("Timeline", nullptr, fixed | ImGuiWindowFlags_NoTitleBar)) drawTimelinePanel(*this);
    ImGui::End();
  } else if (video) {
    ImGui::SetNextWindowPos(ImVec2(side, top + H - bottom));
    ImGui::SetNextWindowSize(ImVec2(W - side, bottom));
    if (ImGui::Begin("Video", nullptr, fixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar)) drawVideoBar(*this);
    ImGui::End();
  }
  notifications.draw(W - 12, top + H - bottom - 12);
  drawQuitModal();
  drawFileDialog(*this);
  drawHelpWindow(*this);
}

void StudioApp::frame() {
  ImGui_ImplOpenGL3_NewFrame();
  platformNewFrame(window_);  // not ImGui_ImplGlfw_NewFrame: see platform_frame.cpp
  ImGui::NewFrame();
  emphasisWanted = false;
  double t = nowSeconds();
  auto lap = [&](int part) {
    const double n = nowSeconds();
    partMaxMs[part] = std::max(partMaxMs[part], (n - t) * 1000.0);
    t = n;
  };
  pollModelLoad();
  pollWorker();
  if (autosave_)
    if (Status st = autosave_->takeError(); !st.ok()) notifications.error(st.error().message);
  if (doc().mode == studio::Mode::Image) updateImagePreview(*this);
  lap(0);
  layout();
  handleKeys();
  lap(1);
  if (player_ && !player_->step()) {
    const bool failed = player_->failed();
    player_.reset();
    if (failed) {
      std::fprintf(stderr, "stylefocus: error: studio: the script failed\n");
      exitCode_ = 1;
      quitConfirmed = true;
      quitRequested = true;
    } else if (!options.screenshot.empty()) {
      // Taken after this frame is drawn (below); then quit.
    }
  }
  lap(2);
  submitIfChanged();
  if (doc().mode == studio::Mode::Scene) pumpThumbnails(*this);
  lap(3);
  const bool popup = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  if (!popup) popupOpenedAt_ = -1;
  else if (popupOpenedAt_ < 0) popupOpenedAt_ = ImGui::GetTime();
  ImGui::Render();
}

void StudioApp::writeStats() {
  const double maxFrameMs = frameTimes.maxMs(), meanMs = frameTimes.meanMs();
  const auto ws = worker ? worker->stats() : studio::WorkerStats{};
  nlohmann::json j = {{"ui_frames", uiFrames},
                      {"ui_max_frame_ms", maxFrameMs},
                      {"ui_mean_frame_ms", meanMs},
                      {"ui_p99_frame_ms", frameTimes.quantileMs(0.99)},
                      {"ui_frames_over_20_ms", frameTimes.overLimit()},
                      {"frames_shown", viewport.framesShown},
                      {"interactive_seconds", interactiveSeconds},
                      {"interactive_frames_shown", interactiveFrames},
                      {"interactive_fps", interactiveSeconds > 0 ? static_cast<double>(interactiveFrames) / interactiveSeconds : 0.0},
                      {"worker_rendered", ws.rendered},
                      {"worker_dropped", ws.dropped},
                      {"ui_max_part_ms", {{"worker_poll_and_upload", partMaxMs[0]}, {"panels", partMaxMs[1]},
                                          {"script", partMaxMs[2]}, {"submit", partMaxMs[3]},
                                          {"gl_draw_and_swap", partMaxMs[4]}}}};
  if (!options.statsFile.empty()) {
    if (Status st = writeFileAtomic(options.statsFile, j.dump(2) + "\n"); !st.ok())
      std::fprintf(stderr, "stylefocus: error: --stats: %s\n", st.error().message.c_str());
  } else {
    std::printf("studio: %ld UI frames, max %.1f ms, 99th percentile %.1f ms, mean %.1f ms, %ld over 20 ms; %llu worker frames shown\n",
                uiFrames, maxFrameMs, frameTimes.quantileMs(0.99), meanMs, frameTimes.overLimit(),
                static_cast<unsigned long long>(viewport.framesShown));
  }
}

int StudioApp::run() {
  glfwSetErrorCallback([](int, const char* d) { std::fprintf(stderr, "stylefocus: warning: glfw: %s\n", d); });
  if (!glfwInit()) {
    std::fprintf(stderr, "stylefocus: error: studio: no display (GLFW could not start; run under xvfb-run?)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  window_ = glfwCreateWindow(options.width, options.height, "stylefocus studio", nullptr, nullptr);
  if (!window_) {
    std::fprintf(stderr, "stylefocus: error: studio: could not open a %dx%d OpenGL 3.3 window\n", options.width, options.height);
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);
  glfwSetDropCallback(window_, dropCallback);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  applyDarkTheme();
  // A proportional font where Debian's DejaVu is installed; ImGui's own otherwise. Glyphs at
  // whole pixels, without horizontal oversampling, so that the atlas is sampled 1:1 and can be
  // sampled nearest: on a software rasteriser, a UI frame at 1280x720 draws in 3.8 ms instead of
  // 4.4 (the text the same to the eye).
  if (std::error_code ec; fs::exists("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", ec)) {
    ImFontConfig font;
    font.OversampleH = 1;
    font.PixelSnapH = true;
    ImGui::GetIO().Fonts->AddFontFromFileTTF("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", 15.f, &font);
  }
  installPlatformCallbacks(window_);  // before the backend's, which chain to them
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330");
  ImGui_ImplOpenGL3_CreateDeviceObjects();  // the font atlas now (not at the first frame), to set:
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<intptr_t>(ImGui::GetIO().Fonts->TexID)));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

  int rc = 0;
  auto choice = backends::parseChoice(options.backend);
  if (!choice) {
    std::fprintf(stderr, "stylefocus: error: --backend: %s\n", choice.error().message.c_str());
    rc = 1;
  } else {
    // The backend is made on the worker thread, where it draws (a GL backend's context is then
    // current there, never on the window's thread).
    const backends::Choice c = *choice;
    worker = std::make_unique<studio::RenderWorker>(studio::RenderWorker::BackendFactory(
        [c]() -> Result<std::unique_ptr<frame::Backend>> {
          SF_ASSIGN(backends::Opened o, backends::openBackend(c));
          return std::move(o.backend);
        }),
        studio::RenderWorker::Options{kBackgroundNice});
    // A finished frame wakes the UI from its wait for events: it is shown at once.
    worker->setOnFinished([] { glfwPostEmptyEvent(); });
    const fs::path stateDir = options.sessionDir.empty() ? studio::defaultSessionDir() : fs::path(options.sessionDir);
    autosave_ = std::make_unique<studio::Autosave>(stateDir);
    recent_ = std::make_unique<studio::RecentFiles>(stateDir / "recent.json");
    if (Status st = recent_->load(); !st.ok()) notifications.error(st.error().message + " (no recent files)");
    bool restored = false;
    if (!options.noRestore) {
      auto r = autosave_->restore();
      if (!r) {
        notifications.error(r.error().message + " (starting fresh)");
      } else if (*r) {
        history_ = std::move(**r);
        restored = true;
        notifications.note("restored the previous session (step " + std::to_string(history_.cursor()) + " of " +
                           std::to_string(history_.size()) + ")");
      }
    }
    if (!restored) {
      auto d = studio::defaultDocument();
      if (!d) {
        std::fprintf(stderr, "stylefocus: error: %s\n", d.error().message.c_str());
        rc = 1;
      } else {
        resetHistory(*d);
      }
    }
    if (rc == 0 && !restored && !options.file.empty()) {
      if (Status st = open(options.file); !st.ok()) {
        std::fprintf(stderr, "stylefocus: error: %s\n", st.error().message.c_str());
        rc = 1;
      }
    }
    if (rc == 0) {
      if (Status st = loadSceneModel(); !st.ok()) notifications.error(st.error().message);
      changed();
    }
    if (rc == 0 && !options.record.empty()) {
      auto rec = studio::ScriptRecorder::open(options.record);
      if (!rec) {
        std::fprintf(stderr, "stylefocus: error: --record: %s\n", rec.error().message.c_str());
        rc = 1;
      } else {
        recorder = std::move(*rec);
      }
    }
    if (rc == 0 && !options.script.empty()) {
      auto steps = studio::loadScript(options.script);
      if (!steps) {
        std::fprintf(stderr, "stylefocus: error: %s\n", steps.error().message.c_str());
        rc = 1;
      } else {
        player_ = std::make_unique<ScriptPlayer>(*this, std::move(*steps), fs::absolute(options.script).parent_path());
      }
    }
    if (rc == 0) startThumbnails(*this);
  }

  const bool scripted = !options.script.empty();
  int framesAfter = 0;
  while (rc == 0) {
    const double t0 = nowSeconds();
    glfwPollEvents();
    if (glfwWindowShouldClose(window_)) {
      if (history_.dirty() && !quitConfirmed && !scripted) {
        glfwSetWindowShouldClose(window_, 0);
        askUnsaved(std::nullopt);
      } else {
        break;
      }
    }
    int fbW = 0, fbH = 0;
    framebufferSize(fbW, fbH);
    frame();
    glViewport(0, 0, fbW, fbH);
    const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    glClearColor(bg.x, bg.y, bg.z, 1.f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    const double tDrawn = nowSeconds();
    for (const auto& p : pendingScreenshots)
      if (Status st = saveWindowPng(p, fbW, fbH); !st.ok()) notifications.error(st.error().message);
    pendingScreenshots.clear();
    // The final screenshot: after the script, or once the first frame is shown.
    const bool done = scripted ? !player_ : (viewport.framesShown > 0 || doc().mode == studio::Mode::Image) && workerIdle();
    if (!options.screenshot.empty() && done && ++framesAfter == 3) {
      if (Status st = saveWindowPng(options.screenshot, fbW, fbH); !st.ok()) {
        std::fprintf(stderr, "stylefocus: error: --screenshot: %s\n", st.error().message.c_str());
        rc = 1;
      }
      quitRequested = true;
      quitConfirmed = true;
    }
    glfwSwapBuffers(window_);
    const double ms = (nowSeconds() - t0) * 1000.0;
    if (uiFrames > 2) {  // the first frames build fonts
      frameTimes.add(ms);
      partMaxMs[4] = std::max(partMaxMs[4], (nowSeconds() - tDrawn) * 1000.0);
    }
    ++uiFrames;
    if (scripted && !player_ && options.screenshot.empty()) quitRequested = true;
    if (quitRequested && (quitConfirmed || scripted || !history_.dirty())) break;
    if (quitRequested) {
      quitRequested = false;
      askUnsaved(std::nullopt);
    }
    // The next frame when something may have changed (sf/studio/frame_pacer.h): input, the
    // worker's next frame (which wakes the wait), work in flight, playback, a script. Otherwise
    // the UI's own drawing, on a software rasteriser, would take the worker's cores for nothing.
    const double tWait = nowSeconds();
    const double wait = pacer_.waitAfter(needs(), tWait - t0);
    if (std::isinf(wait)) {
      glfwWaitEvents();
      pacer_.woke(true);
    } else if (wait > 0.0005) {
      glfwWaitEventsTimeout(wait);
      pacer_.woke(nowSeconds() - tWait < wait - 0.0005);
    }
    if (const double early = studio::FramePacer::kMinInterval - (nowSeconds() - t0); early > 0.001)
      std::this_thread::sleep_for(std::chrono::duration<double>(early));
  }

  if (!options.dumpSession.empty()) {
    if (Status st = writeFileAtomic(options.dumpSession, history_.toJson().dump(2) + "\n"); !st.ok())
      std::fprintf(stderr, "stylefocus: error: --dump-session: %s\n", st.error().message.c_str());
  }
  if (options.stats) writeStats();
  // A clean quit ends the session (the next start is fresh); a script keeps it for the tests.
  if (rc == 0 && autosave_ && !scripted) {
    if (Status st = autosave_->clear(); !st.ok()) std::fprintf(stderr, "stylefocus: warning: %s\n", st.error().message.c_str());
  }
  player_.reset();
  image.job.cancel();
  timeline.exportJob.cancel();
  worker.reset();
  viewport.texture.release();
  image.texture.release();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  releasePlatformCursors();
  ImGui::DestroyContext();
  glfwDestroyWindow(window_);
  glfwTerminate();
  return rc != 0 ? rc : exitCode_;
}

}  // namespace sf::studio_app
