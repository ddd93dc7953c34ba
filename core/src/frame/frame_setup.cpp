#include "sf/frame/frame_setup.h"

#include <cmath>
#include <sstream>

#include "sf/base/params_doc.h"
#include "sf/base/strings.h"
#include "sf/style/palette.h"

namespace sf::frame {
namespace fs = std::filesystem;

namespace {
bool looksLikeStylePath(const std::string& name) {
  return name.find('/') != std::string::npos || name.find(".json") != std::string::npos;
}

// The style's name, or its file: a style path in a scene file is relative to the scene file (one
// on the command line, to the working folder).
std::string styleReference(const io::SceneFile& sfile, const Overrides& o) {
  const std::string name = o.style.value_or(sfile.style);
  if (looksLikeStylePath(name) && !o.style && !fs::path(name).is_absolute()) return (sfile.baseDir / name).string();
  return name;
}

fs::path absoluteOr(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  return ec ? p : a;
}
}  // namespace

FrameSpec frameSpecFor(const RenderSetup& s) {
  FrameSpec spec;
  spec.camera = s.camera;
  spec.focus = s.focusFrame;
  spec.style = s.style;
  spec.width = s.width;
  spec.height = s.height;
  return spec;
}

Result<style::Style> resolveStyle(const io::SceneFile& sfile, const Overrides& o) {
  SF_ASSIGN(style::Style st, style::resolveStyle(styleReference(sfile, o)));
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
  // --d0 .. --e1 set focus.d0 .. focus.e1, within the table's range for them.
  auto emphasisFlag = [&](const char* flag, const char* key, const std::optional<float>& v, float& dst) -> Status {
    if (!v) return okStatus();
    const ParamInfo& info = style::styleParams().find(key)->info;
    SF_TRY(inRange(flag, *v, static_cast<float>(info.lo), static_cast<float>(info.hi)));
    dst = *v;
    return okStatus();
  };
  SF_TRY(emphasisFlag("--d0", "focus.d0", o.d0, st.d0));
  SF_TRY(emphasisFlag("--d1", "focus.d1", o.d1, st.d1));
  SF_TRY(emphasisFlag("--e0", "focus.e0", o.e0, st.e0));
  SF_TRY(emphasisFlag("--e1", "focus.e1", o.e1, st.e1));
  if (st.d1 < st.d0)
    return Error{"focus.d1 must be >= focus.d0 (got d0 = " + shortestFloat(st.d0) + ", d1 = " + shortestFloat(st.d1) + ")"};
  return st;
}

Result<RenderSetup> resolveSetup(const io::SceneFile& sfile, const scene::Scene& s, const Overrides& o) {
  RenderSetup r;
  r.width = o.width.value_or(sfile.width);
  r.height = o.height.value_or(sfile.height);
  if (r.width < 1 || r.height < 1) return Error{"image size must be at least 1x1"};
  if (r.width > io::kMaxImageSide || r.height > io::kMaxImageSide)
    return Error{"image size " + std::to_string(r.width) + "x" + std::to_string(r.height) + " is over " +
                 std::to_string(io::kMaxImageSide) + " per side"};
  if (o.camera) SF_TRY(io::checkCamera(*o.camera, "--camera"));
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
  r.focus = focus::focusOrCentre(o.focus ? o.focus : sfile.focus, s);
  SF_ASSIGN(r.focusFrame, focus::makeFocusFrame(r.focus, s, r.camera, r.width, r.height));
  r.componentColours = style::componentColours(s, r.style, sfile.colourRules);
  return r;
}

io::SceneFile resolvedSceneFile(const io::SceneFile& loaded, const RenderSetup& setup, const Overrides& o) {
  io::SceneFile out = loaded;
  out.model = absoluteOr(loaded.modelPath()).string();
  const std::string style = styleReference(loaded, o);
  out.style = looksLikeStylePath(style) ? absoluteOr(style).string() : style;
  // Each value the command line changed, as the resolved style ends up holding it.
  const auto& table = style::styleParams();
  auto keep = [&](const std::string& key) {
    if (const auto* e = table.find(key)) out.styleOverrides[key] = table.get(setup.style, *e);
  };
  for (const auto& kv : o.set) keep(kv.first);
  if (o.d0) keep("focus.d0");
  if (o.d1) keep("focus.d1");
  if (o.e0) keep("focus.e0");
  if (o.e1) keep("focus.e1");
  if (o.camera) {
    out.camera.automatic = false;
    out.camera.camera = *o.camera;
  } else if (o.framing) {
    out.camera.automatic = true;
    out.camera.framing = *o.framing;
  }
  out.focus = setup.focus;
  out.width = setup.width;
  out.height = setup.height;
  return out;
}

}  // namespace sf::frame
