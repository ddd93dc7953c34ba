// Help > Controls (F1): the mouse and the keys of the mode shown, in a window beside the work
// (docs/studio.md has the same tables with more detail).
#include <algorithm>

#include <imgui.h>

#include "studio_app.h"

namespace sf::studio_app {

namespace {

struct Row {
  const char* how;
  const char* what;
};

constexpr Row kScene[] = {
    {"left drag", "orbit"},
    {"right or middle drag", "pan"},
    {"wheel", "zoom"},
    {"F", "frame all"},
    {"G", "predicted gaze: where a saliency model predicts the eye goes (View menu)"},
    {"click", "focal point (the 3D point under the cursor); the image point in the 2D model; "
              "a component in segmentation"},
    {"shift-click", "focal plane"},
    {"drag d0 or d1", "the emphasis bands: green in focus, amber between, blue beyond d1"},
    {"space", "play or pause the pull"},
    {"Add key, drag a key", "keyframes at the playhead; click or drag the track to scrub"},
    {"Ctrl+S", "save the scene (Save scene as... when it has no file yet)"},
    {"Ctrl+Shift+S", "save the scene as..."},
};

constexpr Row kImage[] = {
    {"drag on the image", "a radial, linear or symmetric gradient (its two points), or a stroke"},
    {"drag a level bar", "that style's level E on the importance scale"},
    {"drag the split", "move the before/after split"},
    {"space", "play or pause the video"},
    {"Ctrl+S", "save the composition (Save composition as... when it has no file yet)"},
    {"Ctrl+Shift+S", "save the composition as..."},
};

constexpr Row kBoth[] = {
    {"Ctrl+Z", "undo"},
    {"Ctrl+Shift+Z, Ctrl+Y", "redo"},
    {"Ctrl+O", "open a scene, a model, a photo or a video (or drop it on the window)"},
    {"F1", "this window"},
};

void table(const char* id, const Row* rows, std::size_t n) {
  if (!ImGui::BeginTable(id, 2, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg)) return;
  ImGui::TableSetupColumn("how", ImGuiTableColumnFlags_WidthFixed, 170.f);
  ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthStretch);
  for (std::size_t i = 0; i < n; ++i) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextUnformatted(rows[i].how);
    ImGui::TableSetColumnIndex(1);
    ImGui::TextWrapped("%s", rows[i].what);
  }
  ImGui::EndTable();
}

}  // namespace

void drawHelpWindow(StudioApp& app) {
  if (!app.showHelp) return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const ImVec2 size(std::min(600.f, vp->Size.x - 40.f), std::min(440.f, vp->Size.y - 60.f));
  ImGui::SetNextWindowSize(size, ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + 0.5f * (vp->Size.x - size.x), vp->Pos.y + 0.5f * (vp->Size.y - size.y)),
                          ImGuiCond_Appearing);
  // Opaque: the panels' windows draw no background (the clear colour shows), this one floats.
  ImVec4 bg = ImGui::GetStyleColorVec4(ImGuiCol_PopupBg);
  bg.w = 1.f;
  ImGui::PushStyleColor(ImGuiCol_WindowBg, bg);
  const bool open = ImGui::Begin("Controls", &app.showHelp, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse);
  ImGui::PopStyleColor();
  if (open) {
    const bool scene = app.doc().mode == studio::Mode::Scene;
    ImGui::TextDisabled(scene ? "Scene mode" : "Image mode");
    if (scene) table("##scene", kScene, std::size(kScene));
    else table("##image", kImage, std::size(kImage));
    ImGui::Spacing();
    ImGui::TextDisabled("Both modes");
    table("##both", kBoth, std::size(kBoth));
  }
  ImGui::End();
}

}  // namespace sf::studio_app
