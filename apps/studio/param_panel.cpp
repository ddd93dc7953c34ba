// The parameter panel (issue 14): the focus model and its point, the segmentation's components,
// then every style parameter as the control sf::studio::groupControls derives from the one table
// (style::styleParams()) — grouped, with its soft range, unit, tooltip and reset — and a search
// box. A drag is one undo step: its set_param actions share one merge key per gesture. Image
// mode's style settings are the same controls over the compose styles' table.
#include <algorithm>
#include <cstring>

#include <imgui.h>

#include "sf/compose/styles.h"
#include "sf/io/scene_file.h"
#include "sf/studio/controls.h"
#include "studio_app.h"

namespace sf::studio_app {
using studio::Action;
using studio::Control;
using studio::ControlKind;

namespace {

void editFocus(StudioApp& app, const focus::Focus& f) {
  app.editRecorded(Action{"set_focus", {{"focus", io::focusToJson(f)}}});
}

void drawFocusSection(StudioApp& app) {
  // What the viewport renders with: a model opened alone is focused at its middle; a keyed scene
  // at the playhead.
  focus::Focus f = app.shownFocus();
  static const char* kModels[] = {"segmentation", "focal plane", "2D point", "3D point"};
  int m = static_cast<int>(f.model);
  ImGui::SetNextItemWidth(-1);
  if (ImGui::Combo("##focusmodel", &m, kModels, 4) && m != static_cast<int>(f.model)) {
    f.model = static_cast<focus::FocusModel>(m);
    if (f.model == focus::FocusModel::Segmentation && f.segments.empty() && app.scene() && !app.scene()->components.empty())
      f.segments.push_back({app.scene()->components.front().name, 1.f});
    editFocus(app, f);
  }
  switch (f.model) {
    case focus::FocusModel::Point3D:
    case focus::FocusModel::FocalPlane:
      ImGui::TextDisabled("point %.2f, %.2f, %.2f", f.point.x, f.point.y, f.point.z);
      ImGui::TextDisabled("click: focal point, shift-click: focal plane");
      break;
    case focus::FocusModel::Point2D:
      ImGui::TextDisabled("image point %.3f, %.3f", f.point2d.x, f.point2d.y);
      ImGui::TextDisabled("click the viewport to move it");
      break;
    case focus::FocusModel::Segmentation: {
      static char filter[64] = "";
      ImGui::SetNextItemWidth(-1);
      ImGui::InputTextWithHint("##compfilter", "search components", filter, sizeof filter);
      // (BeginListBox's true asks for EndListBox, with or without a model to list.)
      if (ImGui::BeginListBox("##components", ImVec2(-1, 140))) {
        std::string fl = filter;
        std::transform(fl.begin(), fl.end(), fl.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        int shown = 0;
        static const std::vector<scene::Component> kNone;
        for (const auto& c : app.scene() ? app.scene()->components : kNone) {
          std::string n = c.name;
          std::transform(n.begin(), n.end(), n.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
          if (!fl.empty() && n.find(fl) == std::string::npos) continue;
          if (++shown > 400) break;
          auto it = std::find_if(f.segments.begin(), f.segments.end(), [&](const auto& r) { return r.pattern == c.name; });
          const bool on = it != f.segments.end();
          const bool clicked = ImGui::Selectable(c.name.c_str(), on);  // highlighted: in focus; a click toggles it
          if (c.name == app.viewport.revealComponent) ImGui::SetScrollHereY(0.5f);  // toggled by a click on the model
          if (clicked) {
            if (!on) f.segments.push_back({c.name, 1.f});
            else f.segments.erase(it);
            editFocus(app, f);
            break;
          }
        }
        app.viewport.revealComponent.clear();  // shown, or filtered out: not later
        ImGui::EndListBox();
      }
      break;
    }
  }
}

// The value of a control in the document's resolved style.
nlohmann::json valueOf(StudioApp& app, const Control& c) {
  const auto& table = style::styleParams();
  const auto* e = table.find(c.key);
  return e ? table.get(app.shownStyle(), *e) : c.defaultValue;
}

struct Gesture {
  std::string key;
  int id = 0, frames = 0;
  nlohmann::json last;
};
Gesture gGesture;
int gGestureCounter = 0;

void setParam(StudioApp& app, const Control& c, const nlohmann::json& value) {
  const bool slider = c.kind == ControlKind::Slider || c.kind == ControlKind::LogSlider || c.kind == ControlKind::IntSlider;
  if (!slider) {  // one click, one step
    app.editRecorded(Action{"set_param", {{"key", c.key}, {"value", value}}});
    return;
  }
  if (gGesture.key != c.key) gGesture = {c.key, ++gGestureCounter, 0, {}};
  ++gGesture.frames;
  gGesture.last = value;
  dragParam(app, c.key, value, "drag:" + c.key + "#" + std::to_string(gGesture.id));
}

// One row: the label, the widget its kind names, and a reset where the document overrides it.
void drawControl(StudioApp& app, const Control& c, const nlohmann::json& v, bool overridden) {
  const std::string id = "##" + c.key;
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(c.label.c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\n\n%s", c.key.c_str(), c.tooltip.c_str());
  ImGui::TableSetColumnIndex(1);
  ImGui::SetNextItemWidth(-1);
  bool changed = false;
  nlohmann::json nv;
  switch (c.kind) {
    case ControlKind::Slider:
    case ControlKind::LogSlider: {
      float x = v.is_number() ? v.get<float>() : 0.f;
      const ImGuiSliderFlags fl = c.kind == ControlKind::LogSlider ? ImGuiSliderFlags_Logarithmic : 0;
      if (ImGui::SliderFloat(id.c_str(), &x, static_cast<float>(c.lo), static_cast<float>(c.hi), c.format.c_str(), fl)) {
        nv = std::clamp(static_cast<double>(x), c.hardLo, c.hardHi);
        changed = true;
      }
      break;
    }
    case ControlKind::IntSlider: {
      int x = v.is_number() ? v.get<int>() : 0;
      if (ImGui::SliderInt(id.c_str(), &x, static_cast<int>(c.lo), static_cast<int>(c.hi))) {
        nv = std::clamp(x, static_cast<int>(c.hardLo), static_cast<int>(c.hardHi));
        changed = true;
      }
      break;
    }
    case ControlKind::Checkbox: {
      bool b = v.is_boolean() && v.get<bool>();
      if (ImGui::Checkbox(id.c_str(), &b)) {
        nv = b;
        changed = true;
      }
      break;
    }
    case ControlKind::Colour: {
      float col[3] = {0, 0, 0};
      if (v.is_array() && v.size() == 3)
        for (int i = 0; i < 3; ++i) col[i] = v[static_cast<std::size_t>(i)].get<float>();
      if (ImGui::ColorEdit3(id.c_str(), col, ImGuiColorEditFlags_Float)) {
        nv = {col[0], col[1], col[2]};
        changed = true;
      }
      break;
    }
    case ControlKind::Combo: {
      const std::string cur = v.is_string() ? v.get<std::string>() : std::string();
      if (ImGui::BeginCombo(id.c_str(), cur.c_str())) {
        for (const auto& ch : c.choices)
          if (ImGui::Selectable(ch.c_str(), ch == cur) && ch != cur) {
            nv = ch;
            changed = true;
          }
        ImGui::EndCombo();
      }
      break;
    }
    case ControlKind::Text: {
      char buf[256];
      std::snprintf(buf, sizeof buf, "%s", v.is_string() ? v.get<std::string>().c_str() : "");
      if (ImGui::InputText(id.c_str(), buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue)) {
        nv = std::string(buf);
        changed = true;
      }
      break;
    }
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\n\n%s", c.key.c_str(), c.tooltip.c_str());
  if (ImGui::IsItemActivated()) gGesture = {c.key, ++gGestureCounter, 0, {}};
  if (changed) setParam(app, c, nv);
  if ((c.key == "focus.d0" || c.key == "focus.d1") && ImGui::IsItemActive()) app.emphasisWanted = true;
  if (ImGui::IsItemDeactivated() && gGesture.key == c.key && gGesture.frames > 0) {
    app.record("drag_param", {{"key", c.key}, {"to", gGesture.last}, {"frames", gGesture.frames}});
    gGesture = {};
  }
  ImGui::TableSetColumnIndex(2);
  if (overridden) {
    if (ImGui::SmallButton(("x" + id).c_str())) {
      app.editRecorded(Action{"reset_param", {{"key", c.key}}});
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("reset %s to the style's value", c.key.c_str());
  }
}

// A group's controls as a table of rows.
template <class Row>
void drawControlTable(const std::string& id, const std::vector<const Control*>& controls, Row row) {
  if (!ImGui::BeginTable(id.c_str(), 3, ImGuiTableFlags_SizingStretchProp)) return;
  ImGui::TableSetupColumn("label", ImGuiTableColumnFlags_WidthStretch, 1.0f);
  ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch, 1.25f);
  ImGui::TableSetupColumn("reset", ImGuiTableColumnFlags_WidthFixed, 18.f);
  for (const Control* c : controls) row(*c);
  ImGui::EndTable();
}

}  // namespace

void dragParam(StudioApp& app, const std::string& key, const nlohmann::json& value, const std::string& mergeKey) {
  if (key == "focus.d0" || key == "focus.d1") app.emphasisWanted = true;
  app.edit(Action{"set_param", {{"key", key}, {"value", value}}}, mergeKey);
}

void drawParamPanel(StudioApp& app) {
  static const std::vector<studio::ControlGroup> groups = studio::groupControls(style::styleParams().infos());
  static char filter[96] = "";
  ImGui::Spacing();
  ImGui::TextUnformatted("Focus");
  drawFocusSection(app);
  ImGui::Spacing();
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##paramfilter", "search parameters (name, group, help)", filter, sizeof filter);
  ImGui::Separator();
  ImGui::BeginChild("params", ImVec2(0, 0), false);
  for (const auto& g : groups) {
    std::vector<const Control*> shown;
    for (const auto& c : g.controls)
      if (studio::matchesFilter(c, filter)) shown.push_back(&c);
    if (shown.empty()) continue;
    ImGui::SetNextItemOpen(g.name == "Focus" || filter[0] != 0, ImGuiCond_Once);
    if (filter[0] != 0) ImGui::SetNextItemOpen(true);
    if (!ImGui::CollapsingHeader(g.name.c_str())) continue;
    drawControlTable(g.name, shown, [&](const Control& c) {
      drawControl(app, c, valueOf(app, c), app.doc().scene.styleOverrides.contains(c.key));
    });
  }
  ImGui::EndChild();
}

void drawComposeSettings(StudioApp& app) {
  // The compose styles' parameters (compose::allStyleParams()), a group per style: those of the
  // styles in the document, then the composition's own.
  static const std::vector<studio::ControlGroup> groups = studio::groupControls(compose::allStyleParams());
  const studio::ImageDoc& d = app.doc().image;
  for (const auto& g : groups) {
    const bool used = std::find(d.styles.begin(), d.styles.end(), g.name) != d.styles.end();
    if (!used && g.name != "compose") continue;
    std::vector<const Control*> shown;
    bool tuned = false;  // a group with a setting changed opens (once)
    for (const auto& c : g.controls) {
      shown.push_back(&c);
      tuned = tuned || d.set.contains(c.key);
    }
    if (tuned) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (shown.empty() || !ImGui::CollapsingHeader((g.name + " settings").c_str())) continue;
    drawControlTable("compose:" + g.name, shown, [&](const Control& c) {
      drawControl(app, c, d.set.contains(c.key) ? d.set.at(c.key) : c.defaultValue, d.set.contains(c.key));
    });
  }
}

}  // namespace sf::studio_app
