#include "sf/io/scene_file.h"

#include <algorithm>
#include <cmath>

#include "sf/base/atomic_file.h"
#include "sf/base/input_file.h"
#include "sf/base/json_input.h"
#include "sf/base/params.h"
#include "sf/base/paths.h"
#include "sf/base/strings.h"
#include "sf/io/focus_json.h"
#include "sf/io/view_text.h"
#include "sf/style/style.h"

namespace sf::io {
namespace fs = std::filesystem;
using nlohmann::json;

bool CameraSpec::operator==(const CameraSpec& o) const {
  if (automatic != o.automatic) return false;
  if (automatic)
    return framing.azimuthDeg == o.framing.azimuthDeg && framing.elevationDeg == o.framing.elevationDeg &&
           framing.fovYDeg == o.framing.fovYDeg && framing.margin == o.framing.margin;
  return camera.eye == o.camera.eye && camera.target == o.camera.target && camera.up == o.camera.up &&
         camera.fovYDeg == o.camera.fovYDeg;
}

fs::path SceneFile::modelPath() const {
  fs::path m(model);
  return m.is_absolute() ? m : baseDir / m;
}

namespace {

struct Ctx {
  const std::string& text;
  const std::string& where;
  std::string loc(const std::string& dottedKey) const {
    int line = detail::lineOfKey(text, dottedKey);
    return line > 0 ? where + ":" + std::to_string(line) : where;
  }
  // The line of a key that may itself contain dots ("set": {"blur.at_lo": 6}), inside `parent`.
  std::string locIn(const std::string& parent, const std::string& literalKey) const {
    std::size_t p = text.find("\"" + parent + "\"");
    if (p == std::string::npos) return where;
    std::size_t q = text.find("\"" + literalKey + "\"", p + parent.size() + 2);
    if (q == std::string::npos) return loc(parent);
    int line = 1;
    for (std::size_t i = 0; i < q; ++i) line += text[i] == '\n';
    return where + ":" + std::to_string(line);
  }
};

Status needObject(const Ctx& c, const json& j, const std::string& key, const std::string& what = "an object") {
  if (!j.is_object()) return Error::at(c.loc(key), "\"" + key + "\" must be " + what + ", got " + jsonKind(j));
  return okStatus();
}

Result<std::string> stringAt(const Ctx& c, const json& j, const std::string& key, const std::string& what) {
  if (!j.is_string()) return Error::at(c.loc(key), "\"" + key + "\" must be " + what + ", got " + jsonKind(j));
  std::string v = j.get<std::string>();
  if (v.find('\0') != std::string::npos) return Error::at(c.loc(key), "\"" + key + "\" holds a NUL character");
  return v;
}

Status checkKeys(const Ctx& c, const json& j, const std::string& prefix,
                 const std::vector<std::string>& allowed) {
  if (!j.is_object()) return Error::at(c.loc(prefix), "\"" + prefix + "\" must be an object, got " + jsonKind(j));
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end()) {
      std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
      std::vector<std::string> full;
      for (const auto& a : allowed) full.push_back(prefix.empty() ? a : prefix + "." + a);
      return Error::at(c.loc(key), detail::unknownKeyMessage(key, full));
    }
  }
  return okStatus();
}

// A coordinate: a number, finite as a float and at most kMaxCoordinate in size.
bool coordinateOk(const json& v) {
  if (!v.is_number()) return false;
  const double d = v.get<double>();
  return std::isfinite(d) && std::fabs(d) <= static_cast<double>(kMaxCoordinate);
}

Result<glm::vec3> vec3At(const Ctx& c, const json& j, const std::string& key) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    return Error::at(c.loc(key), "\"" + key + "\" must be [x, y, z]");
  if (!coordinateOk(j[0]) || !coordinateOk(j[1]) || !coordinateOk(j[2]))
    return Error::at(c.loc(key), "\"" + key + "\" must hold finite numbers (at most 1e18 in size)");
  return glm::vec3(j[0].get<float>(), j[1].get<float>(), j[2].get<float>());
}

Result<float> numberAt(const Ctx& c, const json& j, const std::string& key, float lo, float hi) {
  if (!j.is_number()) return Error::at(c.loc(key), "\"" + key + "\" must be a number, got " + jsonKind(j));
  const double d = j.get<double>();
  if (!std::isfinite(d)) return Error::at(c.loc(key), "\"" + key + "\" must be a finite number");
  if (!(d >= lo && d <= hi))
    return Error::at(c.loc(key), "\"" + key + "\" = " + formatNumber(d) + " is out of range [" + formatNumber(lo) + ", " +
                                     formatNumber(hi) + "]");
  return static_cast<float>(d);
}

json v3(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }

}  // namespace

Result<SceneFile> parseSceneFile(const std::string& text, const std::string& where,
                                 const fs::path& baseDir) {
  SF_ASSIGN(json j, parseJsonText(text, where));
  Ctx c{text, where};
  if (!j.is_object()) return Error::at(where, "a scene file must be a JSON object, got " + jsonKind(j));
  SF_TRY(checkKeys(c, j, "", {"format", "version", "model", "up", "camera", "light", "focus", "style",
                              "set", "colour_rules", "output", "animation"}));
  if (!j.contains("format") || !j["format"].is_string() || j["format"].get<std::string>() != "stylefocus-scene")
    return Error::at(c.loc("format"), "\"format\" must be \"stylefocus-scene\"");
  if (!j.contains("version") || !j["version"].is_number_integer() || (j["version"] != 1 && j["version"] != 2))
    return Error::at(c.loc("version"), "\"version\" must be 1, or 2 for a scene with keyframes");
  if (j.contains("animation") && j["version"] != 2)
    return Error::at(c.loc("animation"), "\"animation\" (keyframes) needs \"version\": 2");
  SceneFile s;
  s.baseDir = baseDir;
  if (!j.contains("model"))
    return Error::at(where, "\"model\" (the model file, relative to the scene file) is required");
  SF_ASSIGN(s.model, stringAt(c, j["model"], "model", "the model file's path (a string)"));
  if (s.model.empty()) return Error::at(c.loc("model"), "\"model\" is empty");
  if (j.contains("up")) {
    const auto axis = scene::parseUpAxis(j["up"].is_string() ? j["up"].get<std::string>() : "");
    if (!axis) return Error::at(c.loc("up"), "\"up\" must be \"x\", \"y\" or \"z\" (\"-z\" for upside down)");
    s.up = *axis;
  }
  if (j.contains("camera")) {
    const json& cj = j["camera"];
    SF_TRY(needObject(c, cj, "camera"));
    if (cj.contains("auto")) {
      SF_TRY(checkKeys(c, cj, "camera", {"auto"}));
      const json& a = cj["auto"];
      SF_TRY(checkKeys(c, a, "camera.auto", {"azimuth_deg", "elevation_deg", "fov_deg", "margin"}));
      if (a.contains("azimuth_deg")) { SF_ASSIGN(s.camera.framing.azimuthDeg, numberAt(c, a["azimuth_deg"], "camera.auto.azimuth_deg", -360, 360)); }
      if (a.contains("elevation_deg")) { SF_ASSIGN(s.camera.framing.elevationDeg, numberAt(c, a["elevation_deg"], "camera.auto.elevation_deg", -89, 89)); }
      if (a.contains("fov_deg")) { SF_ASSIGN(s.camera.framing.fovYDeg, numberAt(c, a["fov_deg"], "camera.auto.fov_deg", 1, 170)); }
      if (a.contains("margin")) { SF_ASSIGN(s.camera.framing.margin, numberAt(c, a["margin"], "camera.auto.margin", 0, 0.9f)); }
    } else {
      SF_TRY(checkKeys(c, cj, "camera", {"eye", "target", "up", "fov_deg"}));
      s.camera.automatic = false;
      if (!cj.contains("eye") || !cj.contains("target"))
        return Error::at(c.loc("camera"), "an explicit camera needs \"eye\" and \"target\" (or use {\"auto\": {}})");
      SF_ASSIGN(s.camera.camera.eye, vec3At(c, cj["eye"], "camera.eye"));
      SF_ASSIGN(s.camera.camera.target, vec3At(c, cj["target"], "camera.target"));
      if (cj.contains("up")) { SF_ASSIGN(s.camera.camera.up, vec3At(c, cj["up"], "camera.up")); }
      if (cj.contains("fov_deg")) { SF_ASSIGN(s.camera.camera.fovYDeg, numberAt(c, cj["fov_deg"], "camera.fov_deg", 1, 170)); }
      if (!(glm::length(s.camera.camera.eye - s.camera.camera.target) > 0.f))
        return Error::at(c.loc("camera.eye"), "camera eye and target coincide");
      SF_TRY(checkCamera(s.camera.camera, c.loc("camera")));
    }
  }
  if (j.contains("light")) {
    const json& l = j["light"];
    SF_TRY(checkKeys(c, l, "light", {"azimuth_deg", "elevation_deg"}));
    if (l.contains("azimuth_deg")) { SF_ASSIGN(s.lightAzimuthDeg, numberAt(c, l["azimuth_deg"], "light.azimuth_deg", -180, 180)); }
    if (l.contains("elevation_deg")) { SF_ASSIGN(s.lightElevationDeg, numberAt(c, l["elevation_deg"], "light.elevation_deg", -90, 90)); }
  }
  if (j.contains("focus")) {
    auto at = [&](const std::string& field, const std::string& message) {
      return Error::at(c.loc(field.empty() ? "focus" : "focus." + field), message);
    };
    SF_ASSIGN(s.focus, focusFromJson(j["focus"], at));
  }
  if (j.contains("style")) {
    SF_ASSIGN(s.style, stringAt(c, j["style"], "style", "a name or a file path (a string)"));
    if (s.style.empty()) return Error::at(c.loc("style"), "\"style\" is empty");
  }
  if (j.contains("set")) {
    const json& st = j["set"];
    SF_TRY(needObject(c, st, "set", "an object of style keys"));
    // Each override is checked now, where its line is known (the style it applies to comes later).
    const auto& table = style::styleParams();
    style::Style probe;
    for (auto it = st.begin(); it != st.end(); ++it) {
      const std::string at = c.locIn("set", it.key());
      const auto* e = table.find(it.key());
      if (!e) return Error::at(at, "\"set\": " + table.unknownKeyMessage(it.key()));
      Status ok = table.set(probe, *e, it.value());
      if (!ok.ok()) return Error::at(at, "\"set\": \"" + it.key() + "\": " + ok.error().message);
    }
    s.styleOverrides = st;
  }
  if (j.contains("colour_rules")) {
    const json& r = j["colour_rules"];
    if (!r.is_array()) return Error::at(c.loc("colour_rules"), "\"colour_rules\" must be a list, got " + jsonKind(r));
    for (const auto& e : r) {
      if (!e.is_object() || !e.contains("pattern") || !e["pattern"].is_string() || !e.contains("colour"))
        return Error::at(c.loc("colour_rules"), "each colour rule needs \"pattern\" and \"colour\"");
      SF_ASSIGN(glm::vec3 col, vec3At(c, e["colour"], "colour_rules"));
      if (!glm::all(glm::greaterThanEqual(col, glm::vec3(0.f))) || !glm::all(glm::lessThanEqual(col, glm::vec3(1.f))))
        return Error::at(c.loc("colour_rules"), "colour channels must lie in [0, 1]");
      s.colourRules.push_back({e["pattern"].get<std::string>(), col});
    }
  }
  if (j.contains("output")) {
    const json& o = j["output"];
    SF_TRY(checkKeys(c, o, "output", {"width", "height"}));
    for (const char* k : {"width", "height"}) {
      if (!o.contains(k)) continue;
      const json& v = o[k];
      // Compared as JSON numbers: a huge integer must not wrap into range on conversion.
      if (!v.is_number_integer() || !(v >= 1) || !(v <= kMaxImageSide))
        return Error::at(c.loc(std::string("output.") + k), std::string("\"output.") + k +
                                                               "\" must be a whole number in [1, " +
                                                               std::to_string(kMaxImageSide) + "]");
      (std::string(k) == "width" ? s.width : s.height) = v.get<int>();
    }
  }
  if (j.contains("animation")) { SF_ASSIGN(s.animation, parseAnimation(j["animation"], text, where)); }
  return s;
}

Result<SceneFile> loadSceneFile(const fs::path& path) {
  SF_ASSIGN(std::string text, readFileText(path));
  return parseSceneFile(text, path.string(), path.parent_path());
}

std::string sceneFileToJson(const SceneFile& s) {
  json j;
  j["format"] = "stylefocus-scene";
  j["version"] = s.animation ? 2 : 1;
  j["model"] = s.model;
  if (s.up) {
    std::string up = toLower(scene::upAxisName(*s.up));
    j["up"] = up[0] == '+' ? up.substr(1) : up;  // "z", "-z"
  }
  if (s.camera.automatic) {
    j["camera"]["auto"] = {{"azimuth_deg", s.camera.framing.azimuthDeg},
                           {"elevation_deg", s.camera.framing.elevationDeg},
                           {"fov_deg", s.camera.framing.fovYDeg},
                           {"margin", s.camera.framing.margin}};
  } else {
    j["camera"] = {{"eye", v3(s.camera.camera.eye)}, {"target", v3(s.camera.camera.target)},
                   {"up", v3(s.camera.camera.up)}, {"fov_deg", s.camera.camera.fovYDeg}};
  }
  if (s.lightAzimuthDeg) j["light"]["azimuth_deg"] = *s.lightAzimuthDeg;
  if (s.lightElevationDeg) j["light"]["elevation_deg"] = *s.lightElevationDeg;
  if (s.focus) j["focus"] = focusToJson(*s.focus);
  j["style"] = s.style;
  if (!s.styleOverrides.empty()) j["set"] = s.styleOverrides;
  if (!s.colourRules.empty()) {
    j["colour_rules"] = json::array();
    for (const auto& r : s.colourRules) j["colour_rules"].push_back({{"pattern", r.pattern}, {"colour", v3(r.colour)}});
  }
  j["output"] = {{"width", s.width}, {"height", s.height}};
  if (s.animation) j["animation"] = animationToJson(*s.animation);
  return j.dump(2) + "\n";
}

Status saveSceneFile(const fs::path& path, const SceneFile& s) {
  return writeFileAtomic(path, sceneFileToJson(s));
}

bool isSceneFile(const fs::path& path) {
  if (toLower(path.extension().string()) != ".json") return false;
  auto t = readFileText(path);
  return t.ok() && t->find("stylefocus-scene") != std::string::npos;
}

}  // namespace sf::io

namespace sf::io {

Result<SceneFile> sceneOrModel(const fs::path& path, std::optional<scene::UpAxis> up) {
  const fs::path in = path.empty() ? assetDir() / "scenes" / "default.json" : path;
  SF_TRY(checkInputFile(in));
  SceneFile s;
  if (isSceneFile(in)) {
    SF_ASSIGN(s, loadSceneFile(in));
  } else if (toLower(in.extension().string()) == ".json") {
    // No model format is read from .json (a glTF model is .gltf): this is a scene file without
    // its format line, or another of stylefocus's files.
    SF_ASSIGN(std::string text, readFileText(in));
    if (text.find("stylefocus-composition") != std::string::npos)
      return Error::at(in.string(), "a composition of a photo or video (stylefocus compose " + in.filename().string() +
                                        " -o OUT, or open it in stylefocus-studio), not a scene");
    return Error::at(in.string(), "not a scene file: \"format\": \"stylefocus-scene\" is missing (a .json input is read "
                                  "as a scene; a glTF model is named .gltf)");
  } else {
    std::error_code ec;
    s.model = fs::absolute(in, ec).string();
    s.baseDir = in.parent_path();
  }
  if (up) s.up = up;
  return s;
}

}  // namespace sf::io
