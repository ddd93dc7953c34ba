// Notifications (issue 14): errors and notes in the viewport's corner for a few seconds — every
// error the studio meets is shown here, never a crash — and the interface's look.
#include <cstdio>

#include <imgui.h>

#include "studio_app.h"

namespace sf::studio_app {

namespace {
double now() { return ImGui::GetCurrentContext() ? ImGui::GetTime() : 0.0; }
}  // namespace

void Notifications::note(const std::string& text) {
  items.push_back({text, false, now() + 4.0});
  if (items.size() > 5) items.pop_front();
}

void Notifications::error(const std::string& text) {
  std::fprintf(stderr, "stylefocus: warning: studio: %s\n", text.c_str());
  items.push_back({text, true, now() + 8.0});
  if (items.size() > 5) items.pop_front();
}

void Notifications::draw(float right, float bottom) {
  const double t = now();
  while (!items.empty() && items.front().until < t) items.pop_front();
  float y = bottom;
  int i = 0;
  for (auto it = items.rbegin(); it != items.rend(); ++it, ++i) {
    ImGui::SetNextWindowPos(ImVec2(right, y), ImGuiCond_Always, ImVec2(1.f, 1.f));
    ImGui::SetNextWindowBgAlpha(0.92f);
    ImGui::PushStyleColor(ImGuiCol_WindowBg, it->error ? ImVec4(0.45f, 0.12f, 0.12f, 1.f) : ImVec4(0.16f, 0.18f, 0.22f, 1.f));
    const std::string name = "##note" + std::to_string(i);
    ImGui::Begin(name.c_str(), nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs);
    ImGui::PushTextWrapPos(420.f);
    ImGui::TextUnformatted(it->text.c_str());
    ImGui::PopTextWrapPos();
    y -= ImGui::GetWindowHeight() + 6;
    ImGui::End();
    ImGui::PopStyleColor();
  }
}

void applyDarkTheme() {
  ImGui::StyleColorsDark();
  ImGuiStyle& s = ImGui::GetStyle();
  s.WindowRounding = 0;
  s.FrameRounding = 3;
  s.GrabRounding = 3;
  s.TabRounding = 3;
  s.WindowBorderSize = 0;
  s.FramePadding = ImVec2(6, 4);
  s.ItemSpacing = ImVec2(8, 6);
  s.WindowPadding = ImVec2(10, 8);
  s.ScrollbarSize = 12;
  ImVec4* c = s.Colors;
  c[ImGuiCol_WindowBg] = ImVec4(0.12f, 0.125f, 0.135f, 1.f);
  c[ImGuiCol_ChildBg] = ImVec4(0, 0, 0, 0);  // drawn by nothing: the clear colour shows
  c[ImGuiCol_MenuBarBg] = ImVec4(0.09f, 0.09f, 0.10f, 1.f);
  c[ImGuiCol_FrameBg] = ImVec4(0.19f, 0.20f, 0.22f, 1.f);
  c[ImGuiCol_FrameBgHovered] = ImVec4(0.24f, 0.26f, 0.29f, 1.f);
  c[ImGuiCol_FrameBgActive] = ImVec4(0.27f, 0.30f, 0.34f, 1.f);
  c[ImGuiCol_Header] = ImVec4(0.20f, 0.24f, 0.30f, 1.f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.25f, 0.31f, 0.39f, 1.f);
  c[ImGuiCol_SliderGrab] = ImVec4(0.40f, 0.62f, 0.86f, 1.f);
  c[ImGuiCol_SliderGrabActive] = ImVec4(0.52f, 0.72f, 0.95f, 1.f);
  c[ImGuiCol_Button] = ImVec4(0.22f, 0.26f, 0.32f, 1.f);
  c[ImGuiCol_ButtonHovered] = ImVec4(0.28f, 0.35f, 0.45f, 1.f);
  c[ImGuiCol_ButtonActive] = ImVec4(0.33f, 0.47f, 0.64f, 1.f);
  c[ImGuiCol_Tab] = ImVec4(0.17f, 0.19f, 0.22f, 1.f);
  c[ImGuiCol_TabActive] = ImVec4(0.26f, 0.34f, 0.45f, 1.f);
  c[ImGuiCol_TabHovered] = ImVec4(0.30f, 0.40f, 0.53f, 1.f);
}

}  // namespace sf::studio_app
