// Keyframes in the scene file (version 2): read with errors naming the keyframe and its line,
// written back losslessly. Beyond the paper (issue 13: the focus pull of Cole et al. 2006 §3.1,
// Fig. 3, made an animation).
#include "sf/io/scene_keyframes.h"

#include <cmath>

#include "sf/base/json_input.h"
#include "sf/base/params.h"
#include "sf/base/strings.h"
#include "sf/io/scene_file.h"
#include "sf/io/view_text.h"
#include "sf/style/style.h"

namespace sf::io {
using nlohmann::json;

const char* easingName(Easing e) {
  switch (e) {
    case Easing::Linear: return "linear";
    case Easing::Smooth: return "smooth";
    case Easing::EaseIn: return "ease-in";
    case Easing::EaseOut: return "ease-out";
  }
  return "?";
}

std::optional<Easing> easingFromName(const std::string& name) {
  for (Easing e : {Easing::Linear, Easing::Smooth, Easing::EaseIn, Easing::EaseOut})
    if (name == easingName(e)) return e;
  return std::nullopt;
}

std::optional<std::size_t> Animation::keyAt(double t) const {
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (std::fabs(keys[i].time - t) < kSameKeyTime) return i;
  return std::nullopt;
}

int Animation::frameCount() const {
  if (frames > 0) return frames;
  return std::max(1, static_cast<int>(std::lround(durationSeconds() * fps)));
}

namespace {

struct KeyCtx {
  const std::string& text;
  const std::string& where;
  std::vector<std::size_t> offsets;

  int lineAt(std::size_t off) const { return lineAtOffset(text, off); }
  int lineOf(std::size_t k) const { return k < offsets.size() ? lineAt(offsets[k]) : 0; }
  // The line of `field` inside keyframe k (the keyframe's own line when not found).
  std::string loc(std::size_t k, const std::string& field = "") const {
    if (k >= offsets.size()) return where;
    std::size_t at = offsets[k];
    if (!field.empty()) {
      const std::size_t end = k + 1 < offsets.size() ? offsets[k + 1] : text.size();
      const std::size_t f = text.find("\"" + field + "\"", offsets[k]);
      if (f != std::string::npos && f < end) at = f;
    }
    return where + ":" + std::to_string(lineAt(at));
  }
  Error err(std::size_t k, const std::string& field, const std::string& what) const {
    return Error::at(loc(k, field), "keyframe " + std::to_string(k) + " (animation.keys[" + std::to_string(k) +
                                        "]): " + what);
  }
};

Result<glm::vec3> keyVec3(const KeyCtx& c, std::size_t k, const json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 3) return c.err(k, field, "\"" + field + "\" must be [x, y, z]");
  for (const auto& v : j)
    if (!isFiniteNumber(v) || std::fabs(v.get<double>()) > static_cast<double>(kMaxCoordinate))
      return c.err(k, field, "\"" + field + "\" must hold finite numbers (at most 1e18 in size)");
  return glm::vec3(j[0].get<float>(), j[1].get<float>(), j[2].get<float>());
}

Result<focus::Focus> keyFocus(const KeyCtx& c, std::size_t k, const json& f) {
  return focusFromJson(f, [&](const std::string& field, const std::string& message) {
    return c.err(k, field.empty() ? "focus" : field, message);
  });
}

Result<CameraKey> keyCamera(const KeyCtx& c, std::size_t k, const json& j) {
  if (!j.is_object()) return c.err(k, "camera", "\"camera\" must be an object {eye, target, up, fov_deg}");
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "eye" && it.key() != "target" && it.key() != "up" && it.key() != "fov_deg")
      return c.err(k, it.key(), "unknown camera key \"" + it.key() + "\" (eye, target, up, fov_deg)");
  if (!j.contains("eye") || !j.contains("target"))
    return c.err(k, "camera", "a keyframe's camera needs \"eye\" and \"target\"");
  CameraKey ck;
  SF_ASSIGN(ck.eye, keyVec3(c, k, j["eye"], "eye"));
  SF_ASSIGN(ck.target, keyVec3(c, k, j["target"], "target"));
  if (j.contains("up")) { SF_ASSIGN(ck.up, keyVec3(c, k, j["up"], "up")); }
  if (j.contains("fov_deg")) {
    const json& f = j["fov_deg"];
    if (!isFiniteNumber(f) || !(f.get<double>() >= 1 && f.get<double>() <= 170))
      return c.err(k, "fov_deg", "\"fov_deg\" must be a number in [1, 170]");
    ck.fovYDeg = f.get<float>();
  }
  if (!(glm::length(ck.eye - ck.target) > 0.f)) return c.err(k, "eye", "camera eye and target coincide");
  scene::Camera cam;
  cam.eye = ck.eye;
  cam.target = ck.target;
  cam.up = ck.up.value_or(glm::vec3(0.f, 1.f, 0.f));
  cam.fovYDeg = ck.fovYDeg.value_or(40.f);
  if (Status st = checkCamera(cam, "camera"); !st.ok()) return c.err(k, "camera", st.error().message);
  return ck;
}

}  // namespace

Result<Animation> parseAnimation(const json& j, const std::string& text, const std::string& where) {
  KeyCtx c{text, where, jsonArrayObjectOffsets(text, {"animation", "keys"})};
  if (!j.is_object()) return Error::at(where, "\"animation\" must be an object {fps, frames, keys}");
  Animation a;
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "fps" && it.key() != "frames" && it.key() != "keys")
      return Error::at(where, "unknown key \"animation." + it.key() + "\" (fps, frames, keys)");
  if (j.contains("fps")) {
    const json& f = j["fps"];
    if (!isFiniteNumber(f) || !(f.get<double>() > 0 && f.get<double>() <= 1000))
      return Error::at(where, "\"animation.fps\" must be a number in (0, 1000]");
    a.fps = f.get<double>();
  }
  if (j.contains("frames")) {
    const json& f = j["frames"];
    if (!f.is_number_integer() || !(f >= 1) || !(f <= 1000000))
      return Error::at(where, "\"animation.frames\" must be a whole number in [1, 1000000]");
    a.frames = f.get<int>();
  }
  const json& keys = j.value("keys", json());
  if (!keys.is_array() || keys.empty())
    return Error::at(where, "\"animation.keys\" must be a list of keyframes [{\"time\": 0, ...}, ...]");
  const auto& table = style::styleParams();
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const json& kj = keys[k];
    if (!kj.is_object()) return c.err(k, "", "a keyframe must be an object {time, easing, focus, set, camera}");
    Keyframe key;
    key.line = c.lineOf(k);
    for (auto it = kj.begin(); it != kj.end(); ++it)
      if (it.key() != "time" && it.key() != "easing" && it.key() != "focus" && it.key() != "set" && it.key() != "camera")
        return c.err(k, it.key(), "unknown key \"" + it.key() + "\" (time, easing, focus, set, camera)");
    if (!kj.contains("time") || !isFiniteNumber(kj["time"]) || !(kj["time"].get<double>() >= 0))
      return c.err(k, "time", "\"time\" must be a finite number of seconds, at least 0");
    key.time = kj["time"].get<double>();
    if (k > 0 && !(key.time > a.keys.back().time))
      return c.err(k, "time", "time " + formatNumber(key.time) + " is not after keyframe " + std::to_string(k - 1) + "'s time " +
                                  formatNumber(a.keys.back().time) + " (keys must be sorted by time, each once)");
    if (kj.contains("easing")) {
      const auto e = kj["easing"].is_string() ? easingFromName(kj["easing"].get<std::string>()) : std::nullopt;
      if (!e)
        return c.err(k, "easing", "unknown easing " + detail::shortDump(kj["easing"]) +
                                      " (linear, smooth, ease-in, ease-out)");
      key.easing = *e;
    }
    if (kj.contains("focus")) { SF_ASSIGN(key.focus, keyFocus(c, k, kj["focus"])); }
    if (kj.contains("camera")) { SF_ASSIGN(key.camera, keyCamera(c, k, kj["camera"])); }
    if (kj.contains("set")) {
      const json& st = kj["set"];
      if (!st.is_object()) return c.err(k, "set", "\"set\" must be an object of style keys");
      style::Style probe;
      for (auto it = st.begin(); it != st.end(); ++it) {
        const auto* e = table.find(it.key());
        if (!e) return c.err(k, it.key(), "\"set\": " + table.unknownKeyMessage(it.key()));
        if (Status ok = table.set(probe, *e, it.value()); !ok.ok())
          return c.err(k, it.key(), "\"set\": \"" + it.key() + "\": " + ok.error().message);
      }
      key.set = st;
    }
    a.keys.push_back(std::move(key));
  }
  return a;
}

json animationToJson(const Animation& a) {
  auto v3 = [](const glm::vec3& v) { return json::array({v.x, v.y, v.z}); };
  json j;
  j["fps"] = a.fps;
  if (a.frames > 0) j["frames"] = a.frames;
  j["keys"] = json::array();
  for (const auto& k : a.keys) {
    json kj;
    kj["time"] = k.time;
    kj["easing"] = easingName(k.easing);
    if (k.focus) kj["focus"] = focusToJson(*k.focus);
    if (!k.set.empty()) kj["set"] = k.set;
    if (k.camera) {
      kj["camera"] = {{"eye", v3(k.camera->eye)}, {"target", v3(k.camera->target)}};
      if (k.camera->up) kj["camera"]["up"] = v3(*k.camera->up);
      if (k.camera->fovYDeg) kj["camera"]["fov_deg"] = *k.camera->fovYDeg;
    }
    j["keys"].push_back(kj);
  }
  return j;
}

}  // namespace sf::io
