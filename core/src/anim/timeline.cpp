// The focus pull's timeline: keyframes evaluated at a frame (beyond the paper; the focus pull is
// Cole et al. 2006 §3.1, Fig. 3). See sf/anim/timeline.h for what each track does.
#include "sf/anim/timeline.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "sf/base/params.h"
#include "sf/base/params_doc.h"
#include "sf/style/style.h"

namespace sf::anim {

float ease(io::Easing e, float t) {
  t = std::clamp(t, 0.f, 1.f);
  switch (e) {
    case io::Easing::Linear: return t;
    case io::Easing::Smooth: return t * t * (3.f - 2.f * t);
    case io::Easing::EaseIn: return t * t;
    case io::Easing::EaseOut: return 1.f - (1.f - t) * (1.f - t);
  }
  return t;
}

scene::Camera orbitBetween(const scene::Camera& a, const scene::Camera& b, float t) {
  if (t <= 0.f) return a;
  if (t >= 1.f) return b;
  const glm::vec3 u = glm::normalize(a.up);
  const glm::vec3 oa = a.eye - a.target, ob = b.eye - b.target;
  // A horizontal reference axis: a's eye direction projected off the up axis (any perpendicular
  // when a looks along it).
  glm::vec3 h = oa - glm::dot(oa, u) * u;
  if (glm::length(h) < 1e-6f * glm::length(oa)) h = std::fabs(u.x) < 0.9f ? glm::cross(u, glm::vec3(1, 0, 0)) : glm::cross(u, glm::vec3(0, 1, 0));
  const glm::vec3 x = glm::normalize(h), y = glm::cross(u, x);
  auto spherical = [&](const glm::vec3& o, float& dist, float& az, float& el) {
    dist = glm::length(o);
    az = std::atan2(glm::dot(o, y), glm::dot(o, x));
    el = std::asin(std::clamp(glm::dot(o, u) / dist, -1.f, 1.f));
  };
  float da, aza, ela, db, azb, elb;
  spherical(oa, da, aza, ela);
  spherical(ob, db, azb, elb);
  constexpr float kPi = 3.14159265358979f;
  float dAz = azb - aza;
  while (dAz > kPi) dAz -= 2.f * kPi;
  while (dAz < -kPi) dAz += 2.f * kPi;
  const float lim = 89.f * kPi / 180.f;
  const float az = aza + t * dAz;
  const float el = std::clamp(ela + t * (elb - ela), -lim, lim);
  const float dist = da * std::pow(db / da, t);
  scene::Camera c = a;
  c.target = a.target + t * (b.target - a.target);
  c.eye = c.target + dist * (std::cos(el) * (std::cos(az) * x + std::sin(az) * y) + std::sin(el) * u);
  c.up = u;
  c.fovYDeg = a.fovYDeg + t * (b.fovYDeg - a.fovYDeg);
  return c;
}

namespace {

// The two keys of a track around time `t` and how far between them (eased by the first's
// easing): a track holds its first key before it and its last after it.
struct Bracket {
  std::size_t a = 0, b = 0;
  float u = 0.f;
};
Bracket bracket(const std::vector<io::Keyframe>& keys, const std::vector<std::size_t>& track, double t) {
  if (t <= keys[track.front()].time) return {track.front(), track.front(), 0.f};
  if (t >= keys[track.back()].time) return {track.back(), track.back(), 0.f};
  std::size_t j = 0;
  while (j + 1 < track.size() && keys[track[j + 1]].time <= t) ++j;
  const io::Keyframe &ka = keys[track[j]], &kb = keys[track[j + 1]];
  const float u = static_cast<float>((t - ka.time) / (kb.time - ka.time));
  return {track[j], track[j + 1], ease(ka.easing, u)};
}

bool lerpable(focus::FocusModel m) {
  return m == focus::FocusModel::Point3D || m == focus::FocusModel::FocalPlane || m == focus::FocusModel::Point2D;
}

}  // namespace

Timeline::Timeline(io::Animation anim, frame::RenderSetup base, const scene::Scene& s)
    : anim_(std::move(anim)), base_(std::move(base)), scene_(&s), frames_(anim_.frameCount()) {}

double Timeline::timeOf(int frame) const {
  if (frames_ <= 1) return 0.0;
  return anim_.durationSeconds() * static_cast<double>(frame) / static_cast<double>(frames_ - 1);
}

Result<frame::RenderSetup> Timeline::setupAt(int frame) const {
  if (frame < 0 || frame >= frames_)
    return Error{"frame " + std::to_string(frame) + " is outside the animation's frames 0-" + std::to_string(frames_ - 1)};
  return evaluate(timeOf(frame), "frame " + std::to_string(frame));
}

Result<frame::RenderSetup> Timeline::setupAtTime(double seconds) const {
  if (!std::isfinite(seconds)) return Error{"the time must be a finite number of seconds"};
  return evaluate(seconds, "at " + shortestFloat(static_cast<float>(seconds)) + " s");
}

Result<frame::RenderSetup> Timeline::evaluate(double t, const std::string& where) const {
  const auto& keys = anim_.keys;
  frame::RenderSetup r = base_;
  std::vector<std::size_t> focusTrack, cameraTrack;
  std::map<std::string, std::vector<std::size_t>> paramTracks;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (keys[k].focus) focusTrack.push_back(k);
    if (keys[k].camera) cameraTrack.push_back(k);
    for (auto it = keys[k].set.begin(); it != keys[k].set.end(); ++it) paramTracks[it.key()].push_back(k);
  }
  // Between two segmentation keys, each component's emphasis goes from the one key's to the
  // other's (focus::crossFadeFocusValues; the rules themselves, globs, have no in-between).
  const focus::Focus* segmentTo = nullptr;
  float segmentU = 0.f;
  if (!focusTrack.empty()) {
    const Bracket br = bracket(keys, focusTrack, t);
    const focus::Focus &fa = *keys[br.a].focus, &fb = *keys[br.b].focus;
    r.focus = fa;
    if (fa.model == fb.model && lerpable(fa.model)) {
      r.focus.point = fa.point + br.u * (fb.point - fa.point);
      r.focus.point2d = fa.point2d + br.u * (fb.point2d - fa.point2d);
    } else if (fa.model == focus::FocusModel::Segmentation && fb.model == fa.model && !(fa == fb) && br.u > 0.f) {
      segmentTo = &fb;
      segmentU = br.u;
    }
  }
  if (!cameraTrack.empty()) {
    // Each camera key's up and field of view default to the previous camera key's (the still's
    // for the first).
    std::vector<scene::Camera> cams;
    scene::Camera prev = base_.camera;
    for (std::size_t k : cameraTrack) {
      const io::CameraKey& ck = *keys[k].camera;
      scene::Camera c = prev;
      c.eye = ck.eye;
      c.target = ck.target;
      if (ck.up) c.up = *ck.up;
      if (ck.fovYDeg) c.fovYDeg = *ck.fovYDeg;
      cams.push_back(c);
      prev = c;
    }
    const Bracket br = bracket(keys, cameraTrack, t);
    auto camOf = [&](std::size_t key) {
      return cams[static_cast<std::size_t>(std::find(cameraTrack.begin(), cameraTrack.end(), key) - cameraTrack.begin())];
    };
    r.camera = orbitBetween(camOf(br.a), camOf(br.b), br.u);
    scene::fitClipPlanes(r.camera, scene_->bounds);
  }
  const auto& table = style::styleParams();
  for (const auto& [key, track] : paramTracks) {
    const auto* e = table.find(key);
    if (!e) return Error{"keyframe \"set\": " + table.unknownKeyMessage(key)};
    const Bracket br = bracket(keys, track, t);
    SF_ASSIGN(nlohmann::json v, interpolateParam(e->info, keys[br.a].set[key], keys[br.b].set[key], br.u));
    if (Status st = table.set(r.style, *e, v); !st.ok())
      return Error{where + ": \"" + key + "\": " + st.error().message};
  }
  if (r.style.d1 < r.style.d0)
    return Error{where + ": focus.d1 must be >= focus.d0 (got d0 = " +
                 shortestFloat(r.style.d0) + ", d1 = " + shortestFloat(r.style.d1) + ")"};
  SF_ASSIGN(r.focusFrame, focus::makeFocusFrame(r.focus, *scene_, r.camera, r.width, r.height));
  if (segmentTo) {
    SF_ASSIGN(const focus::FocusFrame to, focus::makeFocusFrame(*segmentTo, *scene_, r.camera, r.width, r.height));
    const focus::EmphasisParams ep{r.style.d0, r.style.d1, r.style.e0, r.style.e1};
    r.focusFrame.componentFocus = focus::crossFadeFocusValues(r.focusFrame.componentFocus, to.componentFocus, segmentU, ep);
  }
  return r;
}

io::Animation quickPull(const focus::Focus& from, const focus::Focus& to, double seconds, double fps) {
  io::Animation a;
  a.fps = fps;
  a.frames = std::max(1, static_cast<int>(std::lround(seconds * fps)));
  io::Keyframe k0, k1;
  k0.time = 0;
  k0.easing = io::Easing::Smooth;
  k0.focus = from;
  k1.time = seconds;
  k1.focus = to;
  a.keys = {k0, k1};
  return a;
}

FocusPair acrossModel(const scene::Scene& s) {
  const glm::vec3 lo = s.bounds.lo, hi = s.bounds.hi;
  const int axis = hi.x - lo.x >= hi.z - lo.z ? 0 : 2;
  FocusPair p;
  p.from.model = p.to.model = focus::FocusModel::Point3D;
  p.from.point = p.to.point = s.bounds.centre();
  p.from.point[axis] = lo[axis] + 0.1f * (hi[axis] - lo[axis]);
  p.to.point[axis] = hi[axis] - 0.1f * (hi[axis] - lo[axis]);
  return p;
}

}  // namespace sf::anim
