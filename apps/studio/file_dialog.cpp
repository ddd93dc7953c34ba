// The file dialog (issue 14: open a model, scene, composition, photo or video; save the scene,
// or in Image mode the composition, where the user chooses): an ImGui modal over
// sf::studio::listFolder / savePath (sf/studio/file_browser.h),
// which decide what is listed and where a save goes. Opening and saving go through the same
// StudioApp::open / save as the recent files, a drop and a script, and are recorded as their
// script steps.
#include <optional>
#include <utility>

#include <imgui.h>

#include "sf/studio/file_browser.h"
#include "studio_app.h"

namespace sf::studio_app {
namespace fs = std::filesystem;

namespace {

void enter(FileDialogState& f, const fs::path& folder) {
  std::error_code ec;
  f.folder = fs::weakly_canonical(folder, ec);
  if (ec) f.folder = folder;
  auto l = studio::listFolder(f.folder, f.what);
  f.error = l ? "" : l.error().message;
  f.entries = l ? *l : std::vector<studio::BrowserEntry>{};
  f.selected = -1;
}

// The folder a dialog starts in: the scene file's, the input's or the model's, else the current one.
fs::path startFolder(const StudioApp& app) {
  const studio::Document& d = app.doc();
  std::error_code ec;
  for (const fs::path& p : {d.path, fs::path(d.mode == studio::Mode::Image ? d.image.input : std::string()), d.scene.modelPath()})
    if (!p.empty() && fs::is_directory(p.parent_path(), ec)) return p.parent_path();
  return fs::current_path(ec);
}

}  // namespace

void openFileDialog(StudioApp& app, studio::BrowseFor what) {
  FileDialogState& f = app.fileDialog;
  f.what = what;
  f.name[0] = 0;
  f.thenOpen.reset();
  f.thenQuit = false;
  if (what == studio::BrowseFor::Save && !app.doc().path.empty())
    std::snprintf(f.name, sizeof f.name, "%s", app.doc().path.filename().string().c_str());
  enter(f, startFolder(app));
  f.show = true;
}

void drawFileDialog(StudioApp& app) {
  FileDialogState& f = app.fileDialog;
  const bool saving = f.what == studio::BrowseFor::Save;
  const bool image = app.doc().mode == studio::Mode::Image;
  const char* title = !saving ? "Open" : image ? "Save composition as" : "Save scene as";
  if (f.show) {
    ImGui::OpenPopup(title);
    f.show = false;
  }
  ImGui::SetNextWindowSize(ImVec2(620, 440), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_NoSavedSettings)) return;
  if (ImGui::Button("Up")) enter(f, f.folder.parent_path());
  ImGui::SameLine();
  ImGui::TextUnformatted(f.folder.string().c_str());
  if (!f.error.empty()) ImGui::TextColored(ImVec4(1.f, 0.45f, 0.4f, 1.f), "%s", f.error.c_str());
  std::optional<fs::path> chosen;  // a file to open, or a folder to enter
  if (ImGui::BeginListBox("##entries", ImVec2(-1, -60))) {
    for (int i = 0; i < static_cast<int>(f.entries.size()); ++i) {
      const studio::BrowserEntry& e = f.entries[static_cast<std::size_t>(i)];
      const std::string label = e.folder ? e.name + "/" : e.name;
      ImGui::PushID(i);
      if (ImGui::Selectable(label.c_str(), f.selected == i, ImGuiSelectableFlags_AllowDoubleClick)) {
        f.selected = i;
        if (!e.folder && saving) std::snprintf(f.name, sizeof f.name, "%s", e.name.c_str());
        if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) || e.folder) chosen = f.folder / e.name;
      }
      if (!e.folder) {
        ImGui::SameLine(ImGui::GetContentRegionAvail().x - 70);
        ImGui::TextDisabled("%s", studio::sizeText(e.bytes).c_str());
      }
      ImGui::PopID();
    }
    ImGui::EndListBox();
  }
  std::error_code ec;
  if (chosen && fs::is_directory(*chosen, ec)) {
    enter(f, *chosen);
    chosen.reset();
  }
  bool act = false;
  if (saving) {
    ImGui::SetNextItemWidth(-170);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();  // type the name at once
    if (ImGui::InputTextWithHint("##name", image ? "composition file name (.json)" : "scene file name (.json)", f.name, sizeof f.name, ImGuiInputTextFlags_EnterReturnsTrue))
      act = true;
    ImGui::SameLine();
    auto target = studio::savePath(f.folder, f.name);
    const bool replaces = target && fs::exists(*target, ec);
    if (ImGui::Button(replaces ? "Replace" : "Save", ImVec2(80, 0))) act = true;
    if (act) {
      if (!target) {
        f.error = target.error().message;
      } else {
        app.record("save", {{"path", target->string()}});
        if (Status st = app.save(*target); !st.ok()) {
          f.error = st.error().message;
        } else {
          ImGui::CloseCurrentPopup();
          if (f.thenQuit) app.requestQuit();  // saved: nothing is left unsaved
          if (auto next = std::exchange(f.thenOpen, std::nullopt))
            if (Status o = app.openFromUi(*next); !o.ok()) app.notifications.error(o.error().message);
        }
      }
    }
  } else {
    const bool any = f.selected >= 0 && !f.entries[static_cast<std::size_t>(f.selected)].folder;
    ImGui::BeginDisabled(!any && !chosen);
    if ((ImGui::Button("Open", ImVec2(80, 0)) && any) || chosen) {
      const fs::path p = chosen ? *chosen : f.folder / f.entries[static_cast<std::size_t>(f.selected)].name;
      if (Status st = app.openFromUi(p); !st.ok()) f.error = st.error().message;
      else ImGui::CloseCurrentPopup();
    }
    ImGui::EndDisabled();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(80, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
    f.thenOpen.reset();  // nothing follows a save that did not happen
    f.thenQuit = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

fs::path drawExportField(StudioApp& app, FileField& f, float width) {
  const std::string def = studio::defaultExportName(app.doc());
  if (def != f.shownDefault) {  // another document, or the same one saved under a new name
    std::snprintf(f.text, sizeof f.text, "%s", def.c_str());
    f.shownDefault = def;
  }
  ImGui::SetNextItemWidth(width);
  ImGui::InputText("##export", f.text, sizeof f.text);
  const fs::path& target = fieldTarget(app, f);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", target.string().c_str());
  return target;
}

const fs::path& fieldTarget(const StudioApp& app, FileField& f) {
  // Resolved again only when the text or the document's files change (it canonicalises paths,
  // some 20 us, and fields are drawn every frame).
  const studio::Document& d = app.doc();
  std::string key = std::string(f.text) + '\n' + studio::modeName(d.mode) + '\n' + d.path.string() + '\n' +
                    d.image.input + '\n' + d.scene.modelPath().string();
  if (key != f.targetKey) {
    f.target = studio::besideDocument(d, f.text);
    f.targetKey = std::move(key);
  }
  return f.target;
}

bool drawJobProgress(studio::BackgroundJob& job, float width) {
  if (!job.running()) return false;
  const auto p = job.progress();
  ImGui::ProgressBar(p.total ? static_cast<float>(p.done) / static_cast<float>(p.total) : 0.f, ImVec2(width, 0), p.what.c_str());
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) job.cancel();
  return true;
}

void notifyExportResult(StudioApp& app, const Status& result, const std::string& path) {
  if (result.ok()) app.notifications.note("exported " + path);
  else if (result.error().message == "cancelled") app.notifications.note("export cancelled: nothing written");
  else app.notifications.error("export: " + result.error().message);
}

const char* exportButtonLabel(const fs::path& target, const char* verb) {
  std::error_code ec;
  return fs::exists(target, ec) ? "Replace" : verb;
}

}  // namespace sf::studio_app
