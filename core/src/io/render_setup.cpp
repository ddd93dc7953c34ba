#include "sf/io/render_setup.h"

#include <cmath>
#include <sstream>

#include "sf/base/strings.h"
#include "sf/style/palette.h"

namespace sf::io {

Status checkCamera(const scene::Camera& c, const std::string& where) {
  auto ok3 = [](const glm::vec3& v) {
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(v[i]) || std::fabs(v[i]) > kMaxCoordinate) return false;
    return true;
  };
  if (!ok3(c.eye) || !ok3(c.target) || !ok3(c.up))
    return Error::at(where, "camera coordinates must be finite numbers (at most 1e18 in size)");
  const glm::vec3 f = c.target - c.eye;
  if (!(glm::length(f) > 0.f)) return Error::at(where, "camera eye and target coincide");
  if (!(glm::length(c.up) > 0.f)) return Error::at(where, "the camera's up vector is zero");
  if (!(glm::length(glm::cross(glm::normalize(f), glm::normalize(c.up))) > 1e-6f))
    return Error::at(where, "the camera looks along its up vector (move the eye or give another \"up\")");
  if (!(c.fovYDeg > 1.f && c.fovYDeg < 170.f))
    return Error::at(where, "the field of view must lie in (1, 170) degrees");
  return okStatus();
}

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
    if (!isValidUtf8(k)) return Error{"--set: the key is not valid UTF-8"};
    if (!isValidUtf8(v)) return Error{"--set " + k + ": the value is not valid UTF-8"};
    Status s = table.setFromString(st, k, v);
    // The value as typed, shortened (a hostile one may be kilobytes long).
    std::size_t cut = std::min<std::size_t>(v.size(), 40);
    while (cut > 0 && cut < v.size() && (static_cast<unsigned char>(v[cut]) & 0xC0u) == 0x80u) --cut;
    const std::string shown = cut < v.size() ? v.substr(0, cut) + "..." : v;
    if (!s.ok()) return Error{"--set " + k + "=" + shown + ": " + s.error().message};
  }
  // NaN fails every comparison: the checks are written so that it fails them.
  auto inRange = [](const char* flag, float v, float lo, float hi) -> Status {
    if (!std::isfinite(v)) return Error{std::string(flag) + " must be a finite number, got " + std::to_string(v)};
    if (!(v >= lo && v <= hi)) {
      std::ostringstream m;
      m << flag << " must lie in [" << lo << ", " << hi << "], got " << v;
      return Error{m.str()};
    }
    return okStatus();
  };
  if (o.d0) { SF_TRY(inRange("--d0", *o.d0, 0.f, 2.f)); st.d0 = *o.d0; }
  if (o.d1) { SF_TRY(inRange("--d1", *o.d1, 0.f, 2.f)); st.d1 = *o.d1; }
  if (o.e0) { SF_TRY(inRange("--e0", *o.e0, 0.f, 1.f)); st.e0 = *o.e0; }
  if (o.e1) { SF_TRY(inRange("--e1", *o.e1, 0.f, 1.f)); st.e1 = *o.e1; }
  if (st.d1 < st.d0) return Error{"focus.d1 must be >= focus.d0 (got d0 = " + std::to_string(st.d0) + ", d1 = " + std::to_string(st.d1) + ")"};
  return st;
}

Result<RenderSetup> resolveSetup(const SceneFile& sfile, const scene::Scene& s, const Overrides& o) {
  RenderSetup r;
  r.width = o.width.value_or(sfile.width);
  r.height = o.height.value_or(sfile.height);
  if (r.width < 1 || r.height < 1) return Error{"image size must be at least 1x1"};
  if (r.width > kMaxImageSide || r.height > kMaxImageSide)
    return Error{"image size " + std::to_string(r.width) + "x" + std::to_string(r.height) + " is over " +
                 std::to_string(kMaxImageSide) + " per side"};
  if (o.camera) SF_TRY(checkCamera(*o.camera, "--camera"));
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
  if (*w > kMaxImageSide || *h > kMaxImageSide)
    return Error{"--size " + text + ": at most " + std::to_string(kMaxImageSide) + " per side"};
  return std::pair<int, int>(static_cast<int>(*w), static_cast<int>(*h));
}

Result<scene::Camera> parseCamera(const std::string& text) {
  auto v = parseNumberList(text);
  if (!v || (v->size() != 6 && v->size() != 7))
    return Error{"--camera \"" + text + "\": expected EX,EY,EZ,TX,TY,TZ[,FOV_DEG]"};
  if (!allFinite(*v)) return Error{"--camera " + text + ": the numbers must be finite"};
  for (double x : *v)
    if (std::fabs(x) > kMaxCoordinate) return Error{"--camera " + text + ": the coordinates must be at most 1e18 in size"};
  scene::Camera c;
  c.eye = glm::vec3((*v)[0], (*v)[1], (*v)[2]);
  c.target = glm::vec3((*v)[3], (*v)[4], (*v)[5]);
  if (v->size() == 7) c.fovYDeg = static_cast<float>((*v)[6]);
  if (!(glm::length(c.eye - c.target) > 0.f)) return Error{"--camera: eye and target coincide"};
  if (!(c.fovYDeg > 1.f && c.fovYDeg < 170.f)) return Error{"--camera: field of view must lie in (1, 170) degrees"};
  SF_TRY(checkCamera(c, "--camera " + text));
  return c;
}

}  // namespace sf::io
