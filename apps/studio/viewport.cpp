// The viewport (issue 14): the newest finished worker frame as a texture, and the mouse mapped to
// the document — left drag orbits, middle/right drag pans, the wheel zooms, a click sets the
// focal point (shift: the focal plane; in the 2D model the image point). While d0/d1 are dragged
// the frame is tinted by the emphasis bands of Cole et al. 2006, Figure 2 (drawn by the worker,
// sf/studio/bands.h).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <epoxy/gl.h>
#include <imgui.h>

#include "studio_app.h"

namespace sf::studio_app {

void drawViewport(StudioApp& app) {
  ViewportState& v = app.viewport;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  // Frames at the viewport's size (even numbers, at least 64 px).
  const int rw = std::max(64, static_cast<int>(avail.x) & ~1), rh = std::max(64, static_cast<int>(avail.y) & ~1);
  if (rw != v.renderW || rh != v.renderH) {
    v.renderW = rw;
    v.renderH = rh;
    v.submittedVersion = 0;
  }
  v.x = origin.x;
  v.y = origin.y;
  v.w = static_cast<float>(rw);
  v.h = static_cast<float>(rh);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  if (v.texture.id) {
    // The frame is opaque: drawn without blending (on a software rasteriser, a read of every
    // pixel under it saved), then ImGui's own state back.
    dl->AddCallback([](const ImDrawList*, const ImDrawCmd*) { glDisable(GL_BLEND); }, nullptr);
    dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(v.texture.id)), origin,
                 ImVec2(origin.x + v.w, origin.y + v.h));
    dl->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
  } else {
    dl->AddRectFilled(origin, ImVec2(origin.x + avail.x, origin.y + avail.y), IM_COL32(32, 33, 36, 255));
    const std::string loading = app.modelLoading();
    const std::string msg = !loading.empty() ? "loading " + std::filesystem::path(loading).filename().string() + " ..."
                            : app.scene()    ? std::string("rendering ...")
                                             : std::string("open a scene or a model (File, or drop it here)");
    const ImVec2 ts = ImGui::CalcTextSize(msg.c_str());
    dl->AddText(ImVec2(origin.x + (avail.x - ts.x) / 2, origin.y + (avail.y - ts.y) / 2), IM_COL32(200, 200, 200, 255),
                msg.c_str());
  }

  ImGui::InvisibleButton("##viewport", ImVec2(v.w, v.h),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
  ImGuiIO& io = ImGui::GetIO();
  const bool hovered = ImGui::IsItemHovered();
  if (ImGui::IsItemActivated()) {
    ++v.orbitGesture;
    v.dragging = false;
  }
  if (ImGui::IsItemActive()) {
    const ImVec2 d = io.MouseDelta;
    const bool moved = std::abs(ImGui::GetMouseDragDelta(ImGuiMouseButton_Left).x) + std::abs(ImGui::GetMouseDragDelta(ImGuiMouseButton_Left).y) > 3 ||
                       ImGui::IsMouseDragging(ImGuiMouseButton_Right, 3) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 3);
    if (moved) v.dragging = true;
    if (v.dragging && (d.x != 0 || d.y != 0)) {
      // One undo step per drag; recorded with its number, its replay is one step too.
      if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        app.record("orbit", {{"dx", d.x}, {"dy", d.y}, {"gesture", v.orbitGesture}});
        app.orbit(d.x, d.y, studio::cameraDragKey("orbit", v.orbitGesture));
      } else {
        app.record("pan", {{"dx", d.x}, {"dy", d.y}, {"gesture", v.orbitGesture}});
        app.pan(d.x, d.y, studio::cameraDragKey("pan", v.orbitGesture));
      }
    }
  }
  if (ImGui::IsItemDeactivated() && !v.dragging && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    const ImVec2 m = io.MousePos;
    app.record("click", {{"x", m.x}, {"y", m.y}, {"shift", io.KeyShift}});
    app.click(m.x, m.y, io.KeyShift);
  }
  if (hovered && io.MouseWheel != 0) {
    const float f = std::pow(1.15f, io.MouseWheel);
    app.record("zoom", {{"amount", f}});
    app.zoom(f, "zoom#" + std::to_string(app.history().size()));
  }
  // The focus point's marker and a status line.
  const auto& fo = app.doc().scene.focus;
  if (fo && fo->model == focus::FocusModel::Point2D) {
    const ImVec2 c(origin.x + fo->point2d.x * v.w, origin.y + fo->point2d.y * v.h);
    dl->AddCircle(c, 7, IM_COL32(255, 255, 255, 220), 0, 2.f);
  }
  char status[200];
  const auto ws = app.worker->stats();
  char gaze[120] = "";
  if (v.gazeShown)
    std::snprintf(gaze, sizeof gaze, "   predicted gaze (a prediction): E under it %.2f, the picture's mean E %.2f",
                  v.gazeShown->first, v.gazeShown->second);
  std::snprintf(status, sizeof status, "%d x %d   %.0f ms/frame%s%s", v.renderW, v.renderH, ws.lastMs,
                v.bandsOverlay ? "   bands: green = in focus (f <= d0), amber = d0..d1, blue = beyond d1" : "", gaze);
  dl->AddRectFilled(ImVec2(origin.x, origin.y + v.h - 22), ImVec2(origin.x + v.w, origin.y + v.h), IM_COL32(20, 20, 22, 170));
  dl->AddText(ImVec2(origin.x + 8, origin.y + v.h - 19), IM_COL32(220, 220, 220, 255), status);
}

}  // namespace sf::studio_app
