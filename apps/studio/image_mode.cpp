// Image mode (issue 14; Chen et al. §IV.B): a photo (or a video's frame, scrubbed or played), its importance —
// saliency, radial/linear/symmetric gradients dragged by their two points, strokes painted with
// a radius and a style — the gradient slider whose bars set the levels E_i, the styles added,
// removed, reordered; a before/after split, the importance map and the weights; the export. The
// composition runs in the background through compose::runComposeJob with the job the document
// states (sf/studio/image_job.h) — the function `stylefocus compose` calls.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <mutex>

#include <unistd.h>

#include <imgui.h>
#include <opencv2/imgproc.hpp>

#include "sf/base/paths.h"
#include "sf/compose/compose_job.h"
#include "sf/compose/levels.h"
#include "sf/compose/styles.h"
#include "sf/io/image_io.h"
#include "sf/studio/image_job.h"
#include "sf/studio/image_preview.h"
#include "sf/video/video_compose.h"
#include "studio_app.h"

namespace sf::studio_app {
namespace fs = std::filesystem;
using studio::Action;

struct ImagePreviewResult {
  std::mutex mutex;
  studio::ImagePreview preview;
  std::uint64_t version = 0;
};

namespace {

// Radio buttons for value 0, 1, ... in rows of at most perRow, wrapped where the panel is too
// narrow for the next.
void radioRow(std::initializer_list<const char*> labels, int& value, int perRow = 8) {
  const ImGuiStyle& st = ImGui::GetStyle();
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  int i = 0;
  for (const char* label : labels) {
    const float w = ImGui::GetFrameHeight() + st.ItemInnerSpacing.x + ImGui::CalcTextSize(label).x;
    if (i % perRow != 0 && ImGui::GetItemRectMax().x + st.ItemSpacing.x + w <= right) ImGui::SameLine();
    ImGui::RadioButton(label, &value, i++);
  }
}

// The video's frame at the playhead (0 for a photo).
long frameShown(const StudioApp& app) {
  return app.image.reader ? app.image.reader->frameAt(app.doc().time) : 0;
}

fs::path strokesFileFor(const fs::path& out) { return out.parent_path() / (out.stem().string() + ".strokes.json"); }

ImVec2 gCanvasOrigin, gCanvasSize;

// Window pixel -> image pixel.
glm::vec2 toImage(const StudioApp& app, ImVec2 m) {
  const cv::Mat& p = app.image.photo;
  return {(m.x - gCanvasOrigin.x) / gCanvasSize.x * static_cast<float>(p.cols),
          (m.y - gCanvasOrigin.y) / gCanvasSize.y * static_cast<float>(p.rows)};
}
ImVec2 toWindow(const StudioApp& app, glm::vec2 q) {
  const cv::Mat& p = app.image.photo;
  return {gCanvasOrigin.x + q.x / static_cast<float>(p.cols) * gCanvasSize.x,
          gCanvasOrigin.y + q.y / static_cast<float>(p.rows) * gCanvasSize.y};
}

}  // namespace

namespace {
// The canvas has grown past the size the preview was made at (the first preview of an input is
// made before Image mode has drawn its canvas; a window made larger): make it again.
bool needsRefit(const ImageState& s) {
  return !s.photo.empty() && s.canvasPx > s.requestedPx && std::max(s.photo.cols, s.photo.rows) > s.requestedPx;
}
}  // namespace

bool imagePreviewIdle(const StudioApp& app) {
  return !app.image.job.running() && app.image.previewVersion == app.version() && !app.image.exportJob.running() &&
         !needsRefit(app.image);
}

bool exportRunning(const StudioApp& app) { return app.image.exportJob.running() || app.timeline.exportJob.running(); }

std::optional<Status> exportResult(const StudioApp& app) {
  return app.doc().mode == studio::Mode::Image ? app.image.exportJob.result() : app.timeline.exportJob.result();
}

void updateImagePreview(StudioApp& app) {
  ImageState& s = app.image;
  const studio::ImageDoc& d = app.doc().image;
  if (d.input.empty()) return;
  if (s.photoPath != d.input) {
    // A new input: the preview's job opens it (a job still composing the previous input writes
    // to its own result, which is not shown).
    s.photoPath = d.input;
    s.previewVersion = s.wantedVersion = 0;
    s.pending.reset();
    s.photo = s.shownPhoto = s.preview = s.importance = s.weights = cv::Mat();
    s.reader.reset();
    s.photoFrame = 0;
    s.playing = false;
    s.opening = true;
    s.shownView = -1;
  }
  if (!s.pending) s.pending = std::make_shared<ImagePreviewResult>();
  // A finished composition: show it.
  if (!s.job.running() && s.job.result()) {
    std::lock_guard lock(s.pending->mutex);
    if (s.pending->version && s.pending->version != s.previewVersion) {
      studio::ImagePreview& p = s.pending->preview;
      if (!p.status.ok()) app.notifications.error(p.status.error().message);
      if (p.opened) {
        s.opening = false;
        if (!p.input.picture.empty()) {
          // A composition opened: its name, then its photo's.
          const fs::path& file = app.doc().path;
          std::string what = "opened " + (file.empty() ? std::string() : file.filename().string() + ": ") +
                             fs::path(s.photoPath).filename().string() + " (" +
                             std::to_string(p.input.picture.cols) + " x " + std::to_string(p.input.picture.rows);
          if (p.input.reader) what += ", " + std::to_string(p.input.reader->frameCount()) + " frames";
          app.notifications.note(what + ")");
        }
      }
      if (p.inputChanged) {
        s.photo = p.input.picture;
        s.reader = p.input.reader;
        s.photoFrame = p.input.frame;
      }
      s.shownPhoto = p.shownPhoto;
      s.preview = p.image;
      s.importance = p.importance;
      s.weights = p.weights;
      s.previewVersion = s.pending->version;
      s.shownView = -1;
    }
  }
  if (s.photo.empty() && !s.opening) return;  // it could not be opened: nothing to compose
  // The document changed: compose again (the newest state only; never waits). The job opens the
  // input if need be and reads a video's frame at the playhead if it is not the one held (a seek
  // may decode many frames), and makes the canvas's pictures at its size: the UI thread does none
  // of it (a 1920-pixel JPEG's decode took it 33 ms, the full-size texture's upload 46-49 ms).
  if (!s.job.running() && (s.wantedVersion != app.version() || needsRefit(s))) {
    s.wantedVersion = app.version();
    auto out = s.pending;
    const studio::ImageDoc doc = d;
    const double time = app.doc().time;
    const std::uint64_t v = app.version();
    const fs::path strokes = temporaryFolder() / ("stylefocus-studio-preview-" + std::to_string(::getpid()) + ".strokes.json");
    const int shownPx = s.requestedPx = std::max(640, s.canvasPx);
    studio::HeldInput held{s.photo, s.reader, s.photoFrame};
    s.job.start([out, doc, time, v, strokes, shownPx, held](const auto& report, const auto&) -> Status {
      report({0, 1, held.picture.empty() ? "opening" : "composing"});
      studio::ImagePreview p = studio::makeImagePreview(doc, time, held, shownPx, strokes);
      const Status st = p.status;
      std::lock_guard lock(out->mutex);
      out->preview = std::move(p);
      out->version = v;
      return st;
    });
  }
}

Status StudioApp::exportImage(const fs::path& path) {
  if (doc().mode != studio::Mode::Image) return startPullExport(*this, path);  // Scene mode: the pull
  if (image.opening) return Error{"export: " + fs::path(image.photoPath).filename().string() + " is still opening"};
  if (image.photo.empty()) return Error{"export: open a photo first"};
  std::error_code ec;
  const fs::path out = fs::absolute(path, ec);
  const studio::ImageDoc d = doc().image;
  const cv::Mat photo = image.photo;
  const bool isVideo = image.reader != nullptr;
  const bool wholeVideo = isVideo && video::looksLikeVideo(out);
  if (wholeVideo) SF_TRY(video::checkVideoOutput(out));
  const long frame = frameShown(*this);
  // A video to a video: every frame, as `stylefocus compose` composes it (the same job, the same
  // defaults); anything else: the picture at the playhead as an image — a video's frame as
  // `stylefocus compose VIDEO --frame N` composes it, read by the export's own reader.
  if (!image.exportJob.start([d, photo, out, isVideo, wholeVideo, frame](const auto& report, const auto& cancelled) -> Status {
        if (wholeVideo) {
          SF_ASSIGN(compose::ComposeJobText text, studio::jobTextFor(d, strokesFileFor(out)));
          SF_ASSIGN(compose::ComposeJob job, compose::parseComposeJob(text));
          video::VideoComposeOptions vo = video::videoOptionsFor(job);
          vo.progress = [&](long done, long total) {
            report({static_cast<int>(done), static_cast<int>(total), "frame " + std::to_string(done) + "/" + std::to_string(total)});
          };
          vo.cancelled = cancelled;
          SF_TRY(video::composeVideo(d.input, out, vo));
          return okStatus();
        }
        report({0, 1, "exporting"});
        cv::Mat picture = photo;
        if (isVideo) {
          SF_ASSIGN(picture, studio::inputPicture(d.input, frame));
        }
        SF_ASSIGN(compose::ComposeOutput r, studio::composeImageDoc(d, picture, strokesFileFor(out)));
        return io::writeImage(out, r.image);
      }))
    return Error{"export: an export is already running"};
  image.exportPath = out.string();
  image.exportReported = false;
  return okStatus();
}

void drawImageMode(StudioApp& app) {
  ImageState& s = app.image;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(origin, ImVec2(origin.x + avail.x, origin.y + avail.y), IM_COL32(32, 33, 36, 255));
  s.canvasPx = static_cast<int>(std::max(avail.x, avail.y));
  if (s.photo.empty()) {
    const std::string name = fs::path(s.photoPath).filename().string();
    const std::string msg = app.doc().image.input.empty() ? "open a photo or a video (File, or drop it here)"
                            : s.opening                   ? "opening " + name + " ..."
                                                          : name + " could not be opened (File, or drop another here)";
    const ImVec2 ts = ImGui::CalcTextSize(msg.c_str());
    dl->AddText(ImVec2(origin.x + (avail.x - ts.x) / 2, origin.y + (avail.y - ts.y) / 2), IM_COL32(200, 200, 200, 255), msg.c_str());
    return;
  }
  // The view's image: result, split (before | after), importance, weights.
  if (s.shownView != s.view || s.shownSplit != s.split) {
    cv::Mat shown = s.preview.empty() ? s.shownPhoto : s.preview;
    if (s.view == 2 && !s.importance.empty()) shown = s.importance;
    if (s.view == 3 && !s.weights.empty()) shown = s.weights;
    if (s.view == 1 && !s.preview.empty() && s.shownPhoto.size() == s.preview.size()) {
      shown = s.preview.clone();
      const int cut = std::clamp(static_cast<int>(s.split * static_cast<float>(shown.cols)), 0, shown.cols);
      s.shownPhoto(cv::Rect(0, 0, cut, shown.rows)).copyTo(shown(cv::Rect(0, 0, cut, shown.rows)));
    }
    if (!shown.empty()) s.texture.upload(shown, true);
    s.shownView = s.view;
    s.shownSplit = s.split;
  }
  const float scale = std::min((avail.x - 20) / static_cast<float>(s.photo.cols), (avail.y - 20) / static_cast<float>(s.photo.rows));
  gCanvasSize = ImVec2(static_cast<float>(s.photo.cols) * scale, static_cast<float>(s.photo.rows) * scale);
  gCanvasOrigin = ImVec2(origin.x + (avail.x - gCanvasSize.x) / 2, origin.y + (avail.y - gCanvasSize.y) / 2);
  app.viewport.x = gCanvasOrigin.x;
  app.viewport.y = gCanvasOrigin.y;
  app.viewport.w = gCanvasSize.x;
  app.viewport.h = gCanvasSize.y;
  dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(s.texture.id)), gCanvasOrigin,
               ImVec2(gCanvasOrigin.x + gCanvasSize.x, gCanvasOrigin.y + gCanvasSize.y));
  if (s.view == 1) {
    const float x = gCanvasOrigin.x + s.split * gCanvasSize.x;
    dl->AddLine(ImVec2(x, gCanvasOrigin.y), ImVec2(x, gCanvasOrigin.y + gCanvasSize.y), IM_COL32(255, 255, 255, 200), 2.f);
  }
  ImGui::SetCursorScreenPos(gCanvasOrigin);
  ImGui::InvisibleButton("##canvas", gCanvasSize);
  const ImVec2 m = ImGui::GetIO().MousePos;
  if (ImGui::IsItemActivated()) {
    s.drawing = true;
    s.dragFrom = s.dragTo = toImage(app, m);
    s.stroke = {s.dragFrom};
  }
  if (s.drawing && ImGui::IsItemActive()) {
    s.dragTo = toImage(app, m);
    if (s.view == 1) {
      s.split = std::clamp((m.x - gCanvasOrigin.x) / gCanvasSize.x, 0.f, 1.f);
    } else if (s.tool == 3 && glm::distance(s.stroke.back(), s.dragTo) > s.strokeRadius * 0.25f) {
      s.stroke.push_back(s.dragTo);
    }
  }
  if (s.drawing && ImGui::IsItemDeactivated()) {
    s.drawing = false;
    if (s.view != 1) {
      const float W = static_cast<float>(s.photo.cols), H = static_cast<float>(s.photo.rows);
      if (s.tool < 3 && glm::distance(s.dragFrom, s.dragTo) > 3) {
        static const char* kinds[] = {"radial", "linear", "symmetric"};
        char src[160];
        std::snprintf(src, sizeof src, "%s:%.4f,%.4f,%.4f,%.4f", kinds[s.tool], std::clamp(s.dragFrom.x / W, 0.f, 1.f),
                      std::clamp(s.dragFrom.y / H, 0.f, 1.f), std::clamp(s.dragTo.x / W, 0.f, 1.f), std::clamp(s.dragTo.y / H, 0.f, 1.f));
        app.editRecorded(Action{"add_importance", {{"source", src}}});
      } else if (s.tool == 3) {
        nlohmann::json pts = nlohmann::json::array();
        for (const auto& p : s.stroke) pts.push_back({p.x, p.y});
        app.editRecorded(Action{"add_stroke", {{"points", pts}, {"radius_px", s.strokeRadius}, {"style", s.strokeStyle}}});
      }
    }
  }
  // The gesture in progress, and the document's strokes.
  if (s.drawing && s.view != 1) {
    if (s.tool < 3) {
      const ImVec2 a = toWindow(app, s.dragFrom), b = toWindow(app, s.dragTo);
      dl->AddLine(a, b, IM_COL32(255, 220, 90, 255), 2.f);
      dl->AddCircleFilled(a, 5, IM_COL32(255, 220, 90, 255));
      dl->AddCircle(b, 5, IM_COL32(255, 220, 90, 255), 0, 2.f);
      if (s.tool == 0) dl->AddCircle(a, std::hypot(b.x - a.x, b.y - a.y), IM_COL32(255, 220, 90, 160), 0, 1.5f);
    } else {
      for (const auto& p : s.stroke)
        dl->AddCircleFilled(toWindow(app, p), s.strokeRadius * scale, IM_COL32(255, 120, 90, 70));
    }
  }
  char status[200];
  char frameText[64] = "";
  if (s.reader) std::snprintf(frameText, sizeof frameText, "   frame %ld of %ld", s.photoFrame, s.reader->frameCount());
  std::snprintf(status, sizeof status, "%d x %d%s   %s", s.photo.cols, s.photo.rows, frameText,
                s.job.running() ? "composing ..." : "");
  dl->AddText(ImVec2(origin.x + 8, origin.y + avail.y - 20), IM_COL32(210, 210, 210, 255), status);
}

void drawImagePanel(StudioApp& app) {
  ImageState& s = app.image;
  const studio::ImageDoc& d = app.doc().image;
  ImGui::Spacing();
  ImGui::TextUnformatted("Input");
  ImGui::TextDisabled("%s", d.input.empty() ? "(none)" : fs::path(d.input).filename().string().c_str());
  ImGui::Separator();

  ImGui::TextUnformatted("Importance");
  for (std::size_t i = 0; i < d.importance.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    ImGui::BulletText("%s", d.importance[i].c_str());
    ImGui::SameLine(ImGui::GetContentRegionAvail().x - 10);
    if (ImGui::SmallButton("x")) app.editRecorded(Action{"remove_importance", {{"index", i}}});
    ImGui::PopID();
  }
  if (d.importance.empty() || std::find(d.importance.begin(), d.importance.end(), "saliency") == d.importance.end()) {
    if (ImGui::SmallButton("+ saliency")) app.editRecorded(Action{"add_importance", {{"source", "saliency"}}});
  }
  if (!d.strokes.empty()) {
    ImGui::Text("%zu painted stroke%s", d.strokes.size(), d.strokes.size() == 1 ? "" : "s");
    ImGui::SameLine();
    if (ImGui::SmallButton("remove last")) app.editRecorded(Action{"remove_stroke", {{"index", d.strokes.size() - 1}}});
  }
  ImGui::TextDisabled("drag on the image:");
  radioRow({"radial", "linear", "symmetric", "stroke"}, s.tool);
  if (s.tool == 3) {
    ImGui::SetNextItemWidth(140);
    ImGui::SliderFloat("radius px", &s.strokeRadius, 4, 120, "%.0f");
    ImGui::SetNextItemWidth(140);
    std::vector<const char*> names;
    for (const auto& n : d.styles) names.push_back(n.c_str());
    s.strokeStyle = std::clamp(s.strokeStyle, 0, std::max(0, static_cast<int>(names.size()) - 1));
    ImGui::Combo("style", &s.strokeStyle, names.data(), static_cast<int>(names.size()));
  }
  static const char* kCombine[] = {"multiply", "min", "max", "mean"};
  int comb = static_cast<int>(std::find(std::begin(kCombine), std::end(kCombine), d.combine) - std::begin(kCombine));
  ImGui::SetNextItemWidth(140);
  if (ImGui::Combo("combine", &comb, kCombine, 4) && comb < 4)
    app.editRecorded(Action{"set_importance_options", {{"combine", kCombine[comb]}}});
  ImGui::Separator();

  // The gradient slider (§IV.B): one bar per style at its level E_i on the importance scale.
  ImGui::TextUnformatted("Styles and levels");
  ImGui::Dummy(ImVec2(1, 12));
  const std::vector<float> lv = studio::levelsOf(d);
  const ImVec2 o = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x, h = 30;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilledMultiColor(ImVec2(o.x, o.y + 8), ImVec2(o.x + w, o.y + h - 8), IM_COL32(20, 20, 20, 255),
                              IM_COL32(235, 235, 235, 255), IM_COL32(235, 235, 235, 255), IM_COL32(20, 20, 20, 255));
  ImGui::InvisibleButton("##levels", ImVec2(w, h));
  static int dragBar = -1;
  const ImVec2 m = ImGui::GetIO().MousePos;
  if (ImGui::IsItemActivated()) {
    dragBar = -1;
    float best = 9;
    for (std::size_t i = 0; i < lv.size(); ++i) {
      const float dx = std::abs(m.x - (o.x + lv[i] * w));
      if (dx < best) {
        best = dx;
        dragBar = static_cast<int>(i);
      }
    }
    ++s.levelGesture;
  }
  if (ImGui::IsItemActive() && dragBar >= 0 && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 1)) {
    const float v = std::clamp((m.x - o.x) / w, 0.f, 1.f);
    app.edit(Action{"set_level", {{"index", dragBar}, {"value", v}}}, "level#" + std::to_string(s.levelGesture));
  }
  if (ImGui::IsItemDeactivated() && dragBar >= 0) {
    app.record("action", {{"action", studio::actionToJson(Action{"set_levels", {{"levels", studio::levelsOf(app.doc().image)}}})}});
    dragBar = -1;
  }
  for (std::size_t i = 0; i < lv.size(); ++i) {
    const float x = o.x + lv[i] * w;
    dl->AddRectFilled(ImVec2(x - 3, o.y), ImVec2(x + 3, o.y + h), IM_COL32(90, 160, 240, 255), 2);
    char lab[24];
    std::snprintf(lab, sizeof lab, "%zu", i);
    // Labels alternate below and above the bar, so that close levels stay readable.
    const float ly = i % 2 == 0 ? o.y + h : o.y - 16;
    dl->AddText(ImVec2(x - 3, ly), IM_COL32(200, 200, 200, 255), lab);
  }
  ImGui::Dummy(ImVec2(w, 14));
  for (std::size_t i = 0; i < d.styles.size(); ++i) {
    ImGui::PushID(static_cast<int>(i) + 1000);
    ImGui::Text("%zu  %s", i, d.styles[i].c_str());
    ImGui::SameLine(130);
    ImGui::Text("E = %.2f", i < lv.size() ? lv[i] : 0.f);
    ImGui::SameLine(ImGui::GetContentRegionAvail().x - 62);
    ImGui::BeginDisabled(i == 0);
    if (ImGui::SmallButton("^")) app.editRecorded(Action{"move_style", {{"from", i}, {"to", i - 1}}});
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(i + 1 >= d.styles.size());
    if (ImGui::SmallButton("v")) app.editRecorded(Action{"move_style", {{"from", i}, {"to", i + 1}}});
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(d.styles.size() <= 1);
    if (ImGui::SmallButton("x")) app.editRecorded(Action{"remove_style", {{"index", i}}});
    ImGui::EndDisabled();
    ImGui::PopID();
  }
  static int addIdx = 0;
  static const std::vector<std::string> all = compose::styleNames();
  std::vector<const char*> names;
  for (const auto& n : all) names.push_back(n.c_str());
  ImGui::SetNextItemWidth(140);
  ImGui::Combo("##addstyle", &addIdx, names.data(), static_cast<int>(names.size()));
  ImGui::SameLine();
  if (ImGui::Button("Add style"))
    app.editRecorded(Action{"add_style", {{"name", all[static_cast<std::size_t>(addIdx)]}, {"at", d.styles.size()}}});
  drawComposeSettings(app);
  ImGui::Separator();

  ImGui::TextUnformatted("View");
  radioRow({"result", "before/after", "importance", "weights"}, s.view, 2);
  ImGui::Separator();

  // While an export runs (a video's takes a while): its progress and Cancel in the button's place.
  const bool running = s.exportJob.running();
  const fs::path target = drawExportField(app, s.exportField, running ? -170 : -90);
  ImGui::SameLine();
  if (!drawJobProgress(s.exportJob, 90)) {
    if (ImGui::Button(exportButtonLabel(target, "Export"), ImVec2(80, 0))) {
      app.record("export", {{"path", target.string()}});
      if (Status st = app.exportImage(target); !st.ok()) app.notifications.error(st.error().message);
    }
  }
  if (auto r = s.exportJob.result(); r && !s.exportReported && !s.exportJob.running()) {
    s.exportReported = true;
    notifyExportResult(app, *r, s.exportPath);
  }
}

bool imageIsVideo(const StudioApp& app) { return app.doc().mode == studio::Mode::Image && app.image.reader != nullptr; }

// A video's frames: play (the playhead moves in real time and the preview shows the newest frame
// composed, the ones between dropped) or scrub; the playhead is the document's time, as the
// pull's (set_time, not an undo step).
void drawVideoBar(StudioApp& app) {
  ImageState& s = app.image;
  if (!s.reader) return;
  const video::FrameReader& v = *s.reader;
  const double end = v.duration();
  if (s.playing) {
    double t = app.doc().time + ImGui::GetIO().DeltaTime;
    if (t >= end) t = 0;
    app.edit(Action{"set_time", {{"time", t}}});
  }
  if (ImGui::Button(s.playing ? "Pause" : "Play", ImVec2(60, 0))) s.playing = !s.playing;
  ImGui::SameLine();
  int f = static_cast<int>(frameShown(app));
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 250);
  if (ImGui::SliderInt("##frame", &f, 0, static_cast<int>(v.frameCount() - 1), "frame %d")) {
    s.playing = false;
    app.edit(Action{"set_time", {{"time", v.timeOf(f)}}});
  }
  if (ImGui::IsItemDeactivatedAfterEdit())
    app.record("action", {{"action", studio::actionToJson(Action{"set_time", {{"time", app.doc().time}}})}});
  ImGui::SameLine();
  ImGui::Text("%.2f / %.2f s   %ld frames at %.3g fps", app.doc().time, end, v.frameCount(), v.fps());
}

}  // namespace sf::studio_app
