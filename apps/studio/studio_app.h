// stylefocus-studio's application (issue 14): the GLFW window, the ImGui frame loop and the state
// the panels share. Everything that is not GL or ImGui lives in sf::studio (sf/studio/*.h): the
// document, its actions and their undo history, the autosave, the controls generated from the
// parameter tables, scripts, the render worker and the viewport's frame spec. Every input — the
// mouse, a key, a script step — reaches the document through the same handlers below.
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <opencv2/core.hpp>

#include "sf/scene/scene.h"
#include "sf/studio/actions.h"
#include "sf/studio/autosave.h"
#include "sf/studio/file_browser.h"
#include "sf/studio/frame_pacer.h"
#include "sf/studio/frame_times.h"
#include "sf/studio/history.h"
#include "sf/studio/key_drag.h"
#include "sf/studio/model_loader.h"
#include "sf/studio/recent_files.h"
#include "sf/studio/render_worker.h"
#include "sf/studio/script.h"
#include "sf/studio/unkeyed_edits.h"
#include "sf/studio/view.h"
#include "sf/video/frame_reader.h"

struct GLFWwindow;

namespace sf::studio_app {

// The renders, compositions and exports run this many nice steps below the UI thread (the worker
// and TBB's threads, sf/studio/render_worker.h): on 2 cores the UI gets a core when it wants one.
inline constexpr int kBackgroundNice = 10;

struct AppOptions {
  std::string file;                  // FILE: a scene, a model or a photo
  std::string script, record, screenshot;
  int width = 1280, height = 720;
  std::string sessionDir;            // default: sf::studio::defaultSessionDir()
  std::string backend = "auto";
  bool stats = false;
  std::string statsFile;             // --stats FILE: JSON
  std::string dumpSession;           // --dump-session FILE: the history's JSON at exit
  bool noRestore = false;
};

// A GL texture holding an 8-bit BGR image.
struct Texture {
  unsigned id = 0;
  int width = 0, height = 0;
  void upload(const cv::Mat& bgr, bool smooth = false);  // smooth: linear filtering (scaled views)
  void release();

 private:
  cv::Mat converted_;  // a BGR image (or a strided BGRA one) as the BGRA uploaded
};

// Notifications: errors and notes shown in the corner for a few seconds, never a crash.
struct Notifications {
  struct Item {
    std::string text;
    bool error = false;
    double until = 0;
  };
  std::deque<Item> items;
  void note(const std::string& text);
  void error(const std::string& text);
  void draw(float x, float y);
};

// What the viewport shows and where (window pixels).
struct ViewportState {
  float x = 0, y = 0, w = 1, h = 1;  // the image's rectangle in the window
  int renderW = 640, renderH = 360;  // the frame size requested from the worker
  Texture texture;
  cv::Mat shown;                     // the newest finished frame (BGR)
  std::uint64_t nextId = 1, shownId = 0, submittedVersion = 0;
  bool bandsOverlay = false;         // d0/d1 being dragged: tint by E bands
  // The frame shown carries the predicted gaze: E under it and E's mean, for the status line.
  std::optional<std::pair<double, double>> gazeShown;
  std::uint64_t framesShown = 0;     // distinct worker frames displayed
  // A click waiting for its pick: the request id and whether shift was held.
  std::optional<std::uint64_t> pendingPick;
  bool pendingShift = false;
  std::string revealComponent;       // a component clicked on the model: the list scrolls to it
  // Mouse gestures.
  int orbitGesture = 0;
  bool dragging = false;
  studio::OrbitCamera orbit;
};

// Image mode's preview (the composition of the photo, made on a background job) and canvas tools.
// The text of a field naming a file beside the document (an export, a style file;
// file_dialog.cpp) and where it resolves to.
struct FileField {
  char text[512] = "";
  std::string shownDefault;  // the default the text was last reset to
  std::string targetKey;     // the text and the document's files `target` was resolved for
  std::filesystem::path target;
};

struct ImageState {
  cv::Mat photo;                 // BGR, the input (a video's frame photoFrame)
  std::string photoPath;
  // A video input: its frames, read by the preview job only (one runs at a time); the UI asks
  // only for its count and times, fixed when it opened.
  std::shared_ptr<video::FrameReader> reader;
  long photoFrame = 0;
  bool playing = false;
  bool opening = false;          // the preview's job is opening photoPath
  // The last composition of the document, made at the canvas's size (canvasPx on its long side):
  // the picture, the result, the importance map, the per-style weights coloured.
  cv::Mat shownPhoto, preview, importance;
  cv::Mat weights;
  int canvasPx = 0, requestedPx = 0;  // the canvas's long side; the size last asked of the job
  std::uint64_t previewVersion = 0, wantedVersion = 0;
  studio::BackgroundJob job{kBackgroundNice};
  std::shared_ptr<struct ImagePreviewResult> pending;
  Texture texture;
  int tool = 0;                  // 0: radial, 1: linear, 2: symmetric, 3: stroke
  bool drawing = false;
  glm::vec2 dragFrom{0}, dragTo{0};
  std::vector<glm::vec2> stroke;
  float strokeRadius = 24.f;
  int strokeStyle = 0;
  int view = 0;                  // 0: result, 1: split before/after, 2: importance, 3: weights
  float split = 0.5f;
  int shownView = -1;
  float shownSplit = -1.f;
  int levelGesture = 0;
  studio::BackgroundJob exportJob{kBackgroundNice};
  std::string exportPath;
  bool exportReported = true;
  FileField exportField;
};

struct TimelineState {
  bool playing = false;
  int selectedKey = -1;
  int keyGesture = 0;
  std::optional<studio::KeyDrag> keyDrag;  // a key being dragged along the track
  double keyDragAt = 0;                     // where it is now
  studio::BackgroundJob exportJob{kBackgroundNice};
  std::string exportPath = "pull.mp4";
  std::string lastExportMessage;
  FileField exportField;
};

// The file dialog's state (file_dialog.cpp; what it lists: sf/studio/file_browser.h).
struct FileDialogState {
  bool show = false;  // open the modal next frame
  studio::BrowseFor what = studio::BrowseFor::Open;
  std::filesystem::path folder;
  std::vector<studio::BrowserEntry> entries;
  int selected = -1;
  char name[256] = "";
  std::string error;
  // What follows a save as (the unsaved-changes prompt's "Save as..."): open this file, or quit.
  std::optional<std::filesystem::path> thenOpen;
  bool thenQuit = false;
};

// Built-in styles' thumbnails, 160×90, rendered by the worker while it is otherwise idle.
struct Thumbnails {
  std::vector<std::string> names;
  std::vector<Texture> textures;
  std::size_t next = 0;
  std::uint64_t pendingId = 0;
  std::string forModel;
};

class StudioApp {
 public:
  explicit StudioApp(AppOptions o);
  ~StudioApp();
  int run();

  // --- handlers shared by the mouse, the keys and scripts ---
  Status open(const std::filesystem::path& path);  // scene, model or photo; resets the history
  // The user's open (the file dialog, recent files, a drop, a script's open with "ask"): asked
  // first when the document has unsaved changes (the prompt then opens or not), recorded as an
  // open step when it opens.
  Status openFromUi(const std::filesystem::path& path);
  // The unsaved-changes prompt, before a quit (thenOpen empty) or an open; answerUnsaved() is
  // what its buttons and a script's answer_unsaved step do.
  void askUnsaved(std::optional<std::filesystem::path> thenOpen);
  bool unsavedAsking() const { return unsavedAsking_; }
  Status answerUnsaved(studio::UnsavedChoice choice);
  Status save(const std::filesystem::path& path);  // the scene file (io::saveSceneFile)
  Status exportImage(const std::filesystem::path& path);  // Image mode: the composition
  // Applies an edit through the history, autosaves; errors become notifications.
  bool edit(const studio::Action& a, const std::string& mergeKey = {});
  // edit(), recorded as an "action" step when recording (a click, a combo, a button).
  bool editRecorded(const studio::Action& a);
  bool undo();
  bool redo();
  void click(float windowX, float windowY, bool shift);  // viewport click
  void orbit(float dx, float dy, const std::string& mergeKey);
  void pan(float dx, float dy, const std::string& mergeKey);
  void zoom(float factor, const std::string& mergeKey);
  void frameAll();
  Status screenshot(const std::filesystem::path& path);
  void requestQuit();

  // --- shared state (the panels read and edit it) ---
  const studio::Document& doc() const { return history_.current(); }
  studio::History& history() { return history_; }
  const scene::Scene* scene() const { return scene_.get(); }  // null while a model loads
  // The model being loaded off the UI thread (sf/studio/model_loader.h), empty when none.
  std::string modelLoading() const { return loader_.loadingPath(); }
  // A model loads, or its outcome has not been taken yet (the next frame's pollModelLoad does).
  bool modelLoadPending() const { return loader_.pending(); }
  // The error of the last model load that failed, once (scripts' "open" steps report it).
  std::optional<Error> takeLoadError() { return std::exchange(loadError_, std::nullopt); }
  std::shared_ptr<const scene::Scene> sceneShared() const { return scene_; }
  // The document's style with its overrides (cached per document version).
  const style::Style& resolvedStyle();
  // The style and focus the viewport shows at the playhead: a keyed scene's keys evaluated there,
  // with the edits not yet keyed on top (what the panels show, and what a slider drags from);
  // the document's own without keys or before the model is loaded (cached per version).
  const style::Style& shownStyle();
  focus::Focus shownFocus();
  // "Add key": a key of what the viewport shows at the playhead (sf/studio/key_at_playhead.h).
  void addKeyAtPlayhead();
  std::uint64_t version() const { return version_; }
  // What the window needs over the next frames (when the loop draws: sf/studio/frame_pacer.h).
  studio::FrameNeeds needs() const;
  bool workerIdle() const;  // the newest submitted frame (or composition) is shown, the session written
  // The document as the viewport draws it: an automatic camera replaced by the camera it frames
  // at the viewport's size, found once per camera spec, size and model (the framing fits every
  // vertex: on the city that is milliseconds the UI thread must not spend each frame).
  const studio::Document& viewDocument();

  AppOptions options;
  Notifications notifications;
  ViewportState viewport;
  ImageState image;
  TimelineState timeline;
  Thumbnails thumbnails;
  FileDialogState fileDialog;
  std::unique_ptr<studio::RenderWorker> worker;
  std::string openPathText, savePathText, exportPathText;
  bool emphasisWanted = false;  // a panel asks for the band overlay this frame
  bool quitRequested = false, quitConfirmed = false, showQuitModal = false;
  bool showHelp = false;  // Help > Controls (F1)
  bool predictedGaze = false;  // View > Predicted gaze (G): the proxy viewer's density over the frame
  void setPredictedGaze(bool on);  // the script's step; the UI's toggle records it
  void togglePredictedGaze();
  std::vector<std::filesystem::path> pendingScreenshots;  // taken after this frame is drawn
  studio::FrameTimes frameTimes;  // every UI frame but the first three (they build fonts)
  double partMaxMs[5] = {0, 0, 0, 0, 0};  // the longest of each part of a UI frame (--stats)
  // Scripted interaction (drag_param, orbit, pan, zoom steps in a row): its wall time and the
  // distinct worker frames shown meanwhile (scripts/studio-bench.sh).
  double interactiveSeconds = 0;
  std::uint64_t interactiveFrames = 0;
  long uiFrames = 0;
  std::optional<studio::ScriptRecorder> recorder;
  void record(const std::string& step, nlohmann::json args = nlohmann::json::object());

 private:
  void frame();            // one UI frame
  void layout();
  void pollWorker();
  void submitIfChanged();
  void changed();          // after any document change
  Status loadSceneModel();  // starts loading the document's model (a new one: scene_ is null until it arrives)
  void pollModelLoad();     // a finished load into scene_ and the worker
  void finishPick(const studio::FinishedFrame& f);
  std::optional<studio::OrbitCamera> orbitCamera();  // of the current view, for orbit/pan/zoom
  void handleMouse();
  void handleKeys();
  void drawMenu();
  void drawQuitModal();
  void writeStats();

  GLFWwindow* window_ = nullptr;
  studio::History history_;
  std::unique_ptr<studio::Autosave> autosave_;
  std::unique_ptr<studio::RecentFiles> recent_;  // File's recent list, kept in the state folder
  std::shared_ptr<const scene::Scene> scene_;
  std::unique_ptr<studio::ViewResolver> resolver_;  // scene_'s setups, framing and colours kept
  std::string sceneModelPath_;
  studio::ModelLoader loader_;
  std::optional<Error> loadError_;
  int exitCode_ = 0;  // 1: a script failed, or a --screenshot run's model did not load
  std::uint64_t version_ = 1, styleVersion_ = 0, viewDocVersion_ = 0, viewSetupVersion_ = 0;
  // The setup the viewport draws at the playhead (viewDocument resolved by resolver_), once per
  // document version and viewport size: the frame request, a click's pick, the orbit camera and
  // the panels all read this one. Needs resolver_.
  const Result<frame::RenderSetup>& viewSetup();
  std::optional<Result<frame::RenderSetup>> viewSetup_;
  int viewSetupW_ = 0, viewSetupH_ = 0;
  // viewSetup() in a keyed scene (nullptr without keys or a model: the panels show the document's).
  const frame::RenderSetup* shownSetup();
  void resetHistory(studio::Document d);  // a new document (open, restore): a fresh history
  studio::Document viewDoc_;
  studio::UnkeyedEdits unkeyed_;  // edits at the playhead the keys do not hold yet
  struct FramedCamera {
    io::CameraSpec spec;
    int width = 0, height = 0;
    std::string model;
    scene::Camera camera;
  };
  std::optional<FramedCamera> framed_;
  style::Style style_;
  std::unique_ptr<class ScriptPlayer> player_;
  studio::FramePacer pacer_;
  std::optional<std::filesystem::path> pendingOpen_;  // asked to open while unsaved: the prompt decides
  bool unsavedAsking_ = false;                        // the unsaved-changes prompt shows
  double popupOpenedAt_ = -1;
  std::string windowTitle_;  // the document's name as the window's title shows it  // ImGui's time when the open popup or modal appeared
  friend class ScriptPlayer;
};

// --- panels (one file each) ---
void drawViewport(StudioApp& app);                 // viewport.cpp
void openFileDialog(StudioApp& app, studio::BrowseFor what);  // file_dialog.cpp
void drawFileDialog(StudioApp& app);
// An export's name field: the document's default name (sf::studio::defaultExportName) until the
// user types another, again after another file is opened or saved. Returns where the export
// writes (sf::studio::besideDocument: beside the document); the full path shows as its tooltip.
std::filesystem::path drawExportField(StudioApp& app, FileField& f, float width);
// Where the field's text names a file (sf::studio::besideDocument), resolved when it changes.
const std::filesystem::path& fieldTarget(const StudioApp& app, FileField& f);
// "Export" (or `verb`), or "Replace" when the target exists already.
const char* exportButtonLabel(const std::filesystem::path& target, const char* verb);
// While `job` runs: its progress bar (`width` px) and a Cancel button, and true; else nothing.
bool drawJobProgress(studio::BackgroundJob& job, float width);
// A finished export's notification: "exported PATH", "export cancelled" (a note), or the error.
void notifyExportResult(StudioApp& app, const Status& result, const std::string& path);
void drawHelpWindow(StudioApp& app);               // help_panel.cpp: Help > Controls
void drawParamPanel(StudioApp& app);               // param_panel.cpp
void drawComposeSettings(StudioApp& app);          // param_panel.cpp: Image mode's styles' parameters
void drawStylePanel(StudioApp& app);               // style_panel.cpp
void drawTimelinePanel(StudioApp& app);            // timeline_panel.cpp
// platform_frame.cpp: the window's size, focus and cursor for ImGui's frame, kept from GLFW's
// events rather than asked of the X server each frame.
void installPlatformCallbacks(GLFWwindow* window);  // before ImGui_ImplGlfw_InitForOpenGL
void platformNewFrame(GLFWwindow* window);          // instead of ImGui_ImplGlfw_NewFrame
void framebufferSize(int& width, int& height);
void releasePlatformCursors();                      // before glfwTerminate
void drawImageMode(StudioApp& app);                // image_mode.cpp: canvas
void drawImagePanel(StudioApp& app);               // image_mode.cpp: sources, styles, levels
void drawVideoBar(StudioApp& app);                 // image_mode.cpp: a video's frames, scrubbed or played
bool imageIsVideo(const StudioApp& app);
void updateImagePreview(StudioApp& app);           // image_mode.cpp: the background composition
bool imagePreviewIdle(const StudioApp& app);
bool exportRunning(const StudioApp& app);                   // image_mode.cpp: either export
std::optional<Status> exportResult(const StudioApp& app);  // the current mode's last export
Status startPullExport(StudioApp& app, const std::filesystem::path& path);  // timeline_panel.cpp
void applyDarkTheme();                             // notifications.cpp (with the other look)

// Style thumbnails: each built-in style at 160×90, rendered in the background (style_panel.cpp).
void startThumbnails(StudioApp& app);
void pumpThumbnails(StudioApp& app);                                // submits one when the worker idles
bool thumbnailsPending(const StudioApp& app);                       // some are still to render
bool takeThumbnail(StudioApp& app, const studio::FinishedFrame& f);  // true: it was a thumbnail
// A parameter set during a drag gesture (param_panel.cpp; also the script's drag_param).
void dragParam(StudioApp& app, const std::string& key, const nlohmann::json& value, const std::string& mergeKey);

// Screenshots: the window's back buffer as a PNG (screenshot.cpp).
Status saveWindowPng(const std::filesystem::path& path, int width, int height);

// ScriptSteps, one per UI frame, through the same handlers as the mouse (script_player.cpp).
class ScriptPlayer {
 public:
  ScriptPlayer(StudioApp& app, std::vector<studio::ScriptStep> steps, std::filesystem::path baseDir);
  // Runs what this frame allows; false when the script has finished.
  bool step();
  bool failed() const { return failed_; }
  bool waitingForOpen() const { return openIssued_; }  // an "open" step reports the load's error

 private:
  bool runStep(const studio::ScriptStep& s);  // false: wait (call again next frame)
  std::filesystem::path resolve(const std::string& p) const;
  StudioApp& app_;
  std::vector<studio::ScriptStep> steps_;
  std::vector<std::string> mergeKeys_;  // the undo step each joins (studio::replayMergeKeys)
  std::filesystem::path baseDir_;
  std::size_t next_ = 0;
  int waitFrames_ = -1;
  int dragFrame_ = -1;
  double dragFrom_ = 0;
  int gesture_ = 0;
  bool failed_ = false;
  bool exportStarted_ = false;
  bool bandsHold_ = false;  // after a d0/d1 drag: the band overlay stays until the next edit
  bool openIssued_ = false;  // an "open" step waits for its model
  double segmentStart_ = -1;
  std::uint64_t segmentFrames_ = 0;
};

}  // namespace sf::studio_app
