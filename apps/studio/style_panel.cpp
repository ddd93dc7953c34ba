// The styles panel (issue 14): the built-in styles with thumbnails (each rendered once at 160×90
// by the worker while it is otherwise idle), the current style, a style file loaded or the
// current style (with its overrides) saved.
#include <algorithm>
#include <filesystem>

#include <imgui.h>

#include "studio_app.h"

namespace sf::studio_app {
using studio::Action;
namespace {
constexpr int kThumbW = 160, kThumbH = 90;
int gIdleFrames = 0;
}  // namespace

void startThumbnails(StudioApp& app) {
  Thumbnails& t = app.thumbnails;
  for (auto& tex : t.textures) tex.release();
  t = Thumbnails{};
  t.names = style::builtinStyleNames();
  t.textures.resize(t.names.size());
  t.forModel = app.doc().scene.modelPath().string();
}

void pumpThumbnails(StudioApp& app) {
  Thumbnails& t = app.thumbnails;
  if (!app.scene()) return;
  if (t.forModel != app.doc().scene.modelPath().string()) startThumbnails(app);
  if (t.pendingId || t.next >= t.names.size()) return;
  gIdleFrames = app.workerIdle() ? gIdleFrames + 1 : 0;
  if (gIdleFrames < 10) return;
  studio::Document d = app.doc();
  d.scene.style = t.names[t.next];
  d.scene.styleOverrides = nlohmann::json::object();
  d.scene.animation.reset();
  // Resolved on the worker (framing the model is milliseconds on the city); a style that does
  // not resolve comes back as an error and is skipped.
  studio::FrameRequest r;
  r.id = app.viewport.nextId++;
  r.spec.width = kThumbW;
  r.spec.height = kThumbH;
  r.view = studio::ViewOfDocument{std::move(d), 0};
  t.pendingId = r.id;
  app.worker->submit(std::move(r));
}

bool thumbnailsPending(const StudioApp& app) {
  const Thumbnails& t = app.thumbnails;
  return app.doc().mode == studio::Mode::Scene && app.scene() && (t.pendingId || t.next < t.names.size());
}

bool takeThumbnail(StudioApp& app, const studio::FinishedFrame& f) {
  Thumbnails& t = app.thumbnails;
  if (!t.pendingId) return false;
  if (f.id != t.pendingId) {
    if (f.id > t.pendingId) t.pendingId = 0;  // dropped for a newer viewport frame: asked again later
    return false;
  }
  if (f.error.empty() && t.next < t.textures.size()) t.textures[t.next].upload(f.display.empty() ? f.image : f.display, true);
  ++t.next;
  t.pendingId = 0;
  gIdleFrames = 0;
  return true;
}

void drawStylePanel(StudioApp& app) {
  Thumbnails& t = app.thumbnails;
  const std::string current = app.doc().scene.style;
  ImGui::Spacing();
  ImGui::Text("Current: %s", current.c_str());
  const auto& over = app.doc().scene.styleOverrides;
  if (!over.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("(%zu overrides)", over.size());
  }
  ImGui::Separator();
  // Two columns in the side panel: the 160×90 thumbnails shown a little smaller where needed.
  const float avail = ImGui::GetContentRegionAvail().x, gap = ImGui::GetStyle().ItemSpacing.x;
  const int cols = avail >= 2 * 110 + gap ? 2 : 1;
  const float dispW = std::min(static_cast<float>(kThumbW), (avail - gap * static_cast<float>(cols - 1)) / static_cast<float>(cols) - 6.f);
  const ImVec2 disp(dispW, dispW * kThumbH / kThumbW);
  for (std::size_t i = 0; i < t.names.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    ImGui::BeginGroup();
    const bool selected = t.names[i] == current;
    if (selected) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    bool clicked = false;
    if (t.textures[i].id) {
      clicked = ImGui::ImageButton(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(t.textures[i].id)),
                                   disp, ImVec2(0, 0), ImVec2(1, 1), 2);
    } else {
      clicked = ImGui::Button("rendering ...", ImVec2(disp.x + 4, disp.y + 4));
    }
    if (selected) ImGui::PopStyleColor();
    ImGui::TextUnformatted(t.names[i].c_str());
    ImGui::EndGroup();
    if (clicked && !selected) {
      app.editRecorded(Action{"set_style", {{"name", t.names[i]}}});
    }
    ImGui::PopID();
    if ((static_cast<int>(i) + 1) % cols != 0 && i + 1 < t.names.size()) ImGui::SameLine();
  }
  ImGui::Separator();
  // A name without a folder is beside the document (fieldTarget), as an export's.
  static FileField field;
  const char* path = field.text;
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##stylepath", "style file (.json)", field.text, sizeof field.text);
  const std::filesystem::path& file = fieldTarget(app, field);
  if (path[0] && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", file.string().c_str());
  std::error_code ec;
  const bool exists = path[0] && std::filesystem::exists(file, ec);
  ImGui::BeginDisabled(!exists);
  if (ImGui::Button("Load style")) app.editRecorded(Action{"set_style", {{"name", file.string()}}});
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!path[0]);
  if (ImGui::Button(exists ? "Replace with current style" : "Save current style")) {
    style::Style s = app.resolvedStyle();
    s.name = file.stem().string();
    if (Status st = style::saveStyleFile(file, s); !st.ok()) app.notifications.error(st.error().message);
    else app.notifications.note("saved style " + file.string());
  }
  ImGui::EndDisabled();
}

}  // namespace sf::studio_app
