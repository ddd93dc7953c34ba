#include "sf/io/render_setup.h"

#include "sf/base/strings.h"
#include "sf/style/palette.h"

namespace sf::io {

Result<style::Style> resolveStyle(const SceneFile& sfile, const Overrides& o) {
  const std::string name = o.style.value_or(sfile.style);
  std::string ref = name;
  // A style path in a scene file is relative to the scene file.
  if ((name.find('/') != std::string::npos || name.find(".json") != std::string::npos) && !o.style &&
      !std::filesystem::path(name).is_absolute())
    ref = (sfile.baseDir / name).string();
  SF_ASSIGN(style::Style st, style::resolveStyle(ref));
  const auto& table = style::styleParams();
  for (auto it = sfile.styleOverrides.begin(); it != sfile.styleOverrides.end(); ++it) {
    const auto* e = table.find(it.key());
    if (!e) return Error{"scene file \"set\": " + table.unknownKeyMessage(it.key())};
    Status s = table.set(st, *e, it.value());
    if (!s.ok()) return Error{"scene file \"set\": \"" + it.key() + "\": " + s.error().message};
  }
  if (sfile.lightAzimuthDeg) st.lightAzimuthDeg = *sfile.lightAzimuthDeg;
  if (sfile.lightElevationDeg) st.lightElevationDeg = *sfile.lightElevationDeg;
  for (const auto& [k, v] : o.set) {
    Status s = table.setFromString(st, k, v);
    if (!s.ok()) return Error{"--set " + k + "=" + v + ": " + s.error().message};
  }
  auto check01 = [](const char* flag, float v) -> Status {
    if (!(v >= 0.f && v <= 2.f)) return Error{std::string(flag) + " must lie in [0, 2]"};
    return okStatus();
  };
  if (o.d0) { SF_TRY(check01("--d0", *o.d0)); st.d0 = *o.d0; }
  if (o.d1) { SF_TRY(check01("--d1", *o.d1)); st.d1 = *o.d1; }
  if (o.e0) { if (*o.e0 < 0 || *o.e0 > 1) return Error{"--e0 must lie in [0, 1]"}; st.e0 = *o.e0; }
  if (o.e1) { if (*o.e1 < 0 || *o.e1 > 1) return Error{"--e1 must lie in [0, 1]"}; st.e1 = *o.e1; }
  if (st.d1 < st.d0) return Error{"focus.d1 must be >= focus.d0 (got d0 = " + std::to_string(st.d0) + ", d1 = " + std::to_string(st.d1) + ")"};
  return st;
}

Result<RenderSetup> resolveSetup(const SceneFile& sfile, const scene::Scene& s, const Overrides& o) {
  RenderSetup r;
  r.width = o.width.value_or(sfile.width);
  r.height = o.height.value_or(sfile.height);
  if (r.width < 1 || r.height < 1) return Error{"image size must be at least 1x1"};
  SF_ASSIGN(r.style, resolveStyle(sfile, o));
  const float aspect = static_cast<float>(r.width) / static_cast<float>(r.height);
  if (o.camera) {
    r.camera = *o.camera;
    scene::fitClipPlanes(r.camera, s.bounds);
  } else if (o.framing || sfile.camera.automatic) {
    r.camera = scene::frameScene(s, aspect, o.framing.value_or(sfile.camera.framing));
  } else {
    r.camera = sfile.camera.camera;
    scene::fitClipPlanes(r.camera, s.bounds);
  }
  if (o.focus) r.focus = *o.focus;
  else if (sfile.focus) r.focus = *sfile.focus;
  else {  // no focus given: the middle of the model
    r.focus.model = focus::FocusModel::Point3D;
    r.focus.point = s.bounds.centre();
  }
  SF_ASSIGN(r.focusFrame, focus::makeFocusFrame(r.focus, s, r.camera, r.width, r.height));
  r.componentColours = style::componentColours(s, r.style, sfile.colourRules);
  return r;
}

Result<std::pair<int, int>> parseSize(const std::string& text) {
  auto parts = split(toLower(text), 'x');
  if (parts.size() != 2) return Error{"--size \"" + text + "\": expected WIDTHxHEIGHT, e.g. 1280x720"};
  auto w = parseInt(parts[0]), h = parseInt(parts[1]);
  if (!w || !h) return Error{"--size \"" + text + "\": expected WIDTHxHEIGHT, e.g. 1280x720"};
  if (*w < 1 || *h < 1) return Error{"--size " + text + ": width and height must be at least 1"};
  if (*w > 16384 || *h > 16384) return Error{"--size " + text + ": at most 16384 per side"};
  return std::pair<int, int>(static_cast<int>(*w), static_cast<int>(*h));
}

Result<scene::Camera> parseCamera(const std::string& text) {
  auto v = parseNumberList(text);
  if (!v || (v->size() != 6 && v->size() != 7))
    return Error{"--camera \"" + text + "\": expected EX,EY,EZ,TX,TY,TZ[,FOV_DEG]"};
  scene::Camera c;
  c.eye = glm::vec3((*v)[0], (*v)[1], (*v)[2]);
  c.target = glm::vec3((*v)[3], (*v)[4], (*v)[5]);
  if (v->size() == 7) c.fovYDeg = static_cast<float>((*v)[6]);
  if (glm::length(c.eye - c.target) <= 0.f) return Error{"--camera: eye and target coincide"};
  if (c.fovYDeg <= 1.f || c.fovYDeg >= 170.f) return Error{"--camera: field of view must lie in (1, 170) degrees"};
  return c;
}

}  // namespace sf::io
