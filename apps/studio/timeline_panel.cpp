// The focus-pull timeline (issue 14; the pull is Cole et al. 2006 §3.1, its keyframes issue 13):
// keys added at the current state, moved by dragging, deleted, eased; the playhead scrubbed or
// played; the pull exported as MP4 or PNGs in the background with progress and cancel, through
// sf::anim's own pull loop (renderPull), which asks before each frame whether it was cancelled.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "sf/anim/pull.h"
#include "sf/backends/open_backend.h"
#include "sf/base/paths.h"
#include "sf/io/scene_keyframes.h"
#include "sf/video/video_compose.h"
#include "studio_app.h"

namespace sf::studio_app {
namespace fs = std::filesystem;
using studio::Action;

namespace {

// The export: the pull loop of `stylefocus pull` on a renderer of its own, straight to the video
// or the PNG sequence, asked before each frame whether it was cancelled.
studio::BackgroundJob::Work exportWork(const studio::Document& doc, std::shared_ptr<const scene::Scene> sc, fs::path out) {
  return [doc, sc, out](const std::function<void(studio::BackgroundJob::Progress)>& report,
                        const std::function<bool()>& cancelled) -> Status {
    SF_ASSIGN(frame::RenderSetup base, frame::resolveSetup(doc.scene, *sc, {}));
    anim::Timeline tl(*doc.scene.animation, base, *sc);
    SF_ASSIGN(backends::Opened opened, backends::openBackend(backends::Choice::Auto));
    frame::Renderer renderer(std::move(opened.backend));
    renderer.setScene(*sc, {doc.scene.colourRules, cacheDir()});
    anim::PullJob job;
    job.range = {0, tl.frameCount() - 1};
    job.runs = {job.range};
    job.cancelled = cancelled;
    if (video::looksLikeVideo(out)) {
      job.video = out;
    } else {
      SF_ASSIGN(anim::FramePattern png, anim::FramePattern::parse(out.string(), "export"));
      job.png = png;
    }
    auto r = anim::renderPull(renderer, tl, job, [&](const anim::PullProgress& p) {
      report({p.done, p.total, "frame " + std::to_string(p.done) + "/" + std::to_string(p.total)});
    });
    if (!r) return r.error();
    return okStatus();
  };
}

}  // namespace

Status startPullExport(StudioApp& app, const fs::path& path) {
  const studio::Document& d = app.doc();
  if (!d.scene.animation || d.scene.animation->keys.size() < 2) return Error{"export: a pull needs two keys or more"};
  if (!app.scene()) return Error{"export: no scene"};
  std::error_code ec;
  const fs::path out = fs::absolute(path, ec);
  if (!app.timeline.exportJob.start(exportWork(d, app.sceneShared(), out))) return Error{"export: an export is already running"};
  app.timeline.exportPath = out.string();
  app.timeline.lastExportMessage.clear();
  return okStatus();
}

void drawTimelinePanel(StudioApp& app) {
  TimelineState& tls = app.timeline;
  const studio::Document& d = app.doc();
  const auto& keys = d.scene.animation ? d.scene.animation->keys : std::vector<io::Keyframe>{};
  const double end = std::max(5.0, keys.empty() ? 0.0 : keys.back().time + 1.0);

  // Play: the playhead moves in real time (not an undo step).
  if (tls.playing) {
    double t = d.time + ImGui::GetIO().DeltaTime;
    const double last = keys.empty() ? end : keys.back().time;
    if (t > last) t = 0;
    app.edit(Action{"set_time", {{"time", t}}});
  }
  if (ImGui::Button(tls.playing ? "Pause" : "Play", ImVec2(60, 0))) tls.playing = !tls.playing;
  ImGui::SameLine();
  if (ImGui::Button("Add key", ImVec2(80, 0))) app.addKeyAtPlayhead();
  ImGui::SameLine();
  const bool sel = tls.selectedKey >= 0 && tls.selectedKey < static_cast<int>(keys.size());
  ImGui::BeginDisabled(!sel);
  if (ImGui::Button("Delete key", ImVec2(90, 0)) && sel) {
    app.editRecorded(Action{"delete_key", {{"index", tls.selectedKey}}});
    tls.selectedKey = -1;
  }
  ImGui::SameLine();
  static const char* kEasings[] = {"linear", "smooth", "ease-in", "ease-out"};
  int easing = sel ? static_cast<int>(keys[static_cast<std::size_t>(tls.selectedKey)].easing) : 0;
  ImGui::SetNextItemWidth(100);
  if (ImGui::Combo("##easing", &easing, kEasings, 4) && sel)
    app.editRecorded(Action{"set_easing", {{"index", tls.selectedKey}, {"easing", kEasings[easing]}}});
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::Text("t = %.2f s   %zu keys", d.time, keys.size());

  // Export, on the right; in a narrow window on a row of its own.
  const float exportX = ImGui::GetWindowWidth() - 370;
  if (ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x + 12 < exportX) ImGui::SameLine(exportX);
  const fs::path target = drawExportField(app, tls.exportField, 170);
  ImGui::SameLine();
  if (!drawJobProgress(tls.exportJob, 100)) {
    ImGui::BeginDisabled(keys.size() < 2 || !app.scene());
    if (ImGui::Button(exportButtonLabel(target, "Export pull"), ImVec2(100, 0))) {
      app.record("export", {{"path", target.string()}});
      if (Status st = startPullExport(app, target); !st.ok()) app.notifications.error(st.error().message);
    }
    ImGui::EndDisabled();
    if (keys.size() < 2 && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("a pull needs two keys: set the focus, Add key, move the playhead, change it, Add key");
    if (auto r = tls.exportJob.result(); r && tls.lastExportMessage.empty()) {
      tls.lastExportMessage = r->ok() ? "exported " + tls.exportPath : "export: " + r->error().message;
      notifyExportResult(app, *r, tls.exportPath);
    }
  }

  // The track: the playhead and the keys (drag a key to move it, click the track to scrub).
  ImGui::Spacing();
  const ImVec2 o = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x - 4, h = 46;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(o, ImVec2(o.x + w, o.y + h), IM_COL32(26, 28, 31, 255), 4);
  auto xOf = [&](double t) { return o.x + 10 + static_cast<float>(t / end) * (w - 20); };
  auto tOf = [&](float x) { return std::clamp(static_cast<double>((x - o.x - 10) / (w - 20)) * end, 0.0, end); };
  for (int s = 0; s <= static_cast<int>(end); ++s) {
    const float x = xOf(s);
    dl->AddLine(ImVec2(x, o.y + h - 10), ImVec2(x, o.y + h), IM_COL32(90, 90, 95, 255));
    char lab[16];
    std::snprintf(lab, sizeof lab, "%ds", s);
    dl->AddText(ImVec2(x + 2, o.y + h - 16), IM_COL32(120, 120, 125, 255), lab);
  }
  ImGui::InvisibleButton("##track", ImVec2(w, h));
  const bool trackActive = ImGui::IsItemActive();
  const ImVec2 m = ImGui::GetIO().MousePos;
  if (ImGui::IsItemActivated()) {
    tls.keyDrag.reset();
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (std::abs(m.x - xOf(keys[i].time)) < 7 && std::abs(m.y - (o.y + 16)) < 12) {
        tls.keyDrag.emplace(d, i);
        tls.keyDragAt = keys[i].time;
        tls.selectedKey = static_cast<int>(i);
        ++tls.keyGesture;
      }
  }
  if (trackActive) {
    if (tls.keyDrag) {
      // One undo step per drag (sf/studio/key_drag.h): every move names the pressed key by its
      // index before the drag; the selection follows it by time.
      const double t = std::round(tOf(m.x) * 20) / 20;  // 0.05 s steps
      if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2) && std::abs(t - tls.keyDragAt) > 1e-9)
        if (const auto move = tls.keyDrag->moveTo(t)) {
          app.edit(*move, "key#" + std::to_string(tls.keyGesture));
          tls.keyDragAt = t;
          if (const auto i = app.doc().scene.animation->keyAt(t)) tls.selectedKey = static_cast<int>(*i);
        }
    } else {
      // To the millisecond: smooth to scrub, and a key added there reads 1.5, not 1.5000000596.
      app.edit(Action{"set_time", {{"time", std::round(tOf(m.x) * 1000.0) / 1000.0}}});
    }
  }
  if (ImGui::IsItemDeactivated()) {
    // A recording holds the drag as its one move, and a scrub as where the playhead was let go.
    if (tls.keyDrag && std::abs(tls.keyDragAt - tls.keyDrag->startTime()) > 1e-9)
      app.record("action", {{"action", studio::actionToJson(*tls.keyDrag->moveTo(tls.keyDragAt))}});
    else if (!tls.keyDrag)
      app.record("action", {{"action", studio::actionToJson(Action{"set_time", {{"time", app.doc().time}}})}});
    tls.keyDrag.reset();
  }
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const float x = xOf(keys[i].time), y = o.y + 16;
    const ImU32 col = static_cast<int>(i) == tls.selectedKey ? IM_COL32(250, 200, 80, 255) : IM_COL32(120, 170, 230, 255);
    dl->AddQuadFilled(ImVec2(x, y - 7), ImVec2(x + 7, y), ImVec2(x, y + 7), ImVec2(x - 7, y), col);
  }
  const float px = xOf(d.time);
  dl->AddLine(ImVec2(px, o.y), ImVec2(px, o.y + h), IM_COL32(240, 90, 80, 255), 2.f);
}

}  // namespace sf::studio_app
