// Keyframes in the scene file (version 2, issue 13): the "animation" object of a scene file, read
// and written with errors that name the keyframe and its line. What a keyframe means at a time
// between keys (easing, orbit, typed interpolation) is sf/anim/timeline.h's.
//
//   "animation": {
//     "fps": 24,                     // frames per second (default 24)
//     "frames": 120,                 // default: round(last key's time x fps)
//     "keys": [
//       {"time": 0, "easing": "smooth",                  // the easing towards the next key
//        "focus": {"model": "3d", "point": [x, y, z]},   // 3d | plane | 2d ([u, v]) | segment
//                                                        // (sf/io/focus_json.h); a change of
//                                                        // model switches at the later key
//        "set": {"focus.d1": 0.4},                        // any style parameter (typed)
//        "camera": {"eye": [..], "target": [..], "up": [0, 1, 0], "fov_deg": 40}},
//       {"time": 5, ...}
//     ]
//   }
// Each of focus, set and camera is optional per key; a track holds its first key's value
// before it and its last key's after it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sf/base/result.h"
#include "sf/focus/focus.h"
#include "sf/scene/camera.h"

namespace sf::io {

enum class Easing { Linear, Smooth, EaseIn, EaseOut };
// "linear", "smooth", "ease-in", "ease-out".
const char* easingName(Easing e);
std::optional<Easing> easingFromName(const std::string& name);

// A keyframe's camera: eye, target, up and field of view (up and fov default to the previous
// camera key's, or +Y and 40 degrees).
struct CameraKey {
  glm::vec3 eye{0.f, 0.f, 5.f}, target{0.f};
  std::optional<glm::vec3> up;
  std::optional<float> fovYDeg;
  bool operator==(const CameraKey&) const = default;
};

struct Keyframe {
  double time = 0;  // seconds from the start
  Easing easing = Easing::Linear;
  std::optional<focus::Focus> focus;
  nlohmann::json set = nlohmann::json::object();  // style key -> value (checked by the table)
  std::optional<CameraKey> camera;
  int line = 0;  // its line in the file (0: unknown), for later messages
};

// Keys closer than this (seconds) are at the same time: what an edit of the keys (the studio's
// add, move and drag) and a lookup by time compare with.
constexpr double kSameKeyTime = 1e-6;

struct Animation {
  double fps = 24;
  int frames = 0;  // 0: round(last key's time x fps)
  std::vector<Keyframe> keys;
  int frameCount() const;
  double durationSeconds() const { return keys.empty() ? 0.0 : keys.back().time; }
  // The index of the key at time t (within kSameKeyTime), if there is one.
  std::optional<std::size_t> keyAt(double t) const;
};

// The "animation" value `j` of the scene file whose text is `text`, read from `where`.
Result<Animation> parseAnimation(const nlohmann::json& j, const std::string& text, const std::string& where);
nlohmann::json animationToJson(const Animation& a);

}  // namespace sf::io
