// What the studio's viewport shows (issue 14; the focus pull is Cole et al. 2006 §3.1, its
// keyframes and the orbit camera beyond the paper): Scene mode's frame at the playhead, resolved
// as `stylefocus render` resolves the scene file and with the keys evaluated as `stylefocus pull`
// evaluates them, and the orbit/pan/zoom camera the mouse drives.
#include "sf/studio/view.h"

#include <algorithm>
#include <cmath>

#include "sf/anim/timeline.h"

namespace sf::studio {

namespace {

// The still `base` at time t: the pull's keys evaluated at t itself (sf/anim/timeline.h).
Result<frame::RenderSetup> atTime(const Document& d, const scene::Scene& s, frame::RenderSetup base, double t) {
  if (!d.scene.animation || d.scene.animation->keys.empty()) return base;
  const anim::Timeline timeline(*d.scene.animation, std::move(base), s);
  return timeline.setupAtTime(std::isfinite(t) ? t : 0.0);
}

bool sameFraming(const scene::FramingOptions& a, const scene::FramingOptions& b) {
  return a.azimuthDeg == b.azimuthDeg && a.elevationDeg == b.elevationDeg && a.fovYDeg == b.fovYDeg && a.margin == b.margin;
}

}  // namespace

Result<frame::RenderSetup> setupAt(const Document& d, const scene::Scene& s, double t, int width, int height) {
  frame::Overrides o;
  o.width = width;
  o.height = height;
  SF_ASSIGN(frame::RenderSetup base, frame::resolveSetup(d.scene, s, o));
  return atTime(d, s, std::move(base), t);
}

Result<frame::FrameSpec> frameSpecAt(const Document& d, const scene::Scene& s, double t, int width, int height) {
  SF_ASSIGN(frame::RenderSetup setup, setupAt(d, s, t, width, height));
  return frame::frameSpecFor(setup);
}

// --- ViewResolver ----------------------------------------------------------------------------

ViewResolver::ViewResolver(std::shared_ptr<const scene::Scene> s) : scene_(std::move(s)) {}

ViewResolver::Framing ViewResolver::frame(const scene::Scene& s, const scene::FramingOptions& options, float aspect) {
  return Framing{options, aspect, scene::frameScene(s, aspect, options)};
}

Result<frame::RenderSetup> ViewResolver::resolve(const Document& d, double t, int width, int height, bool colours) {
  // frame::resolveSetup's steps in its order, for the document's scene file at this size, with
  // the framing and the colours kept; its errors are the same functions' errors.
  const io::SceneFile& sf = d.scene;
  const scene::Scene& s = *scene_;
  if (width < 1 || height < 1 || width > io::kMaxImageSide || height > io::kMaxImageSide)
    return studio::setupAt(d, s, t, width, height);  // its words for a bad size
  frame::RenderSetup r;
  r.width = width;
  r.height = height;
  frame::Overrides o;
  o.width = width;
  o.height = height;
  SF_ASSIGN(r.style, frame::resolveStyle(sf, o));
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  if (sf.camera.automatic) {
    if (!framed_ || framed_->aspect != aspect || !sameFraming(framed_->options, sf.camera.framing)) {
      framed_ = frame(s, sf.camera.framing, aspect);
      ++counts_.framings;
    }
    r.camera = framed_->camera;
  } else {
    r.camera = sf.camera.camera;
    scene::fitClipPlanes(r.camera, s.bounds);
  }
  r.focus = focus::focusOrCentre(sf.focus, s);
  SF_ASSIGN(r.focusFrame, focus::makeFocusFrame(r.focus, s, r.camera, r.width, r.height));
  if (colours) {
    const style::Style& st = r.style;
    if (!coloured_ || coloured_->source != st.colourSource || coloured_->palette != st.palette ||
        coloured_->variation != st.paletteVariation || coloured_->rules != sf.colourRules) {
      // What style::componentColours reads of the style: its source, palette and variation.
      coloured_ = Coloured{st.colourSource, st.palette, st.paletteVariation, sf.colourRules,
                           style::componentColours(s, st, sf.colourRules)};
      ++counts_.colourings;
    }
    r.componentColours = coloured_->colours;
  }
  return atTime(d, s, std::move(r), t);
}

Result<frame::RenderSetup> ViewResolver::setupAt(const Document& d, double t, int width, int height) {
  return resolve(d, t, width, height, true);
}

Result<frame::FrameSpec> ViewResolver::frameSpecAt(const Document& d, double t, int width, int height) {
  SF_ASSIGN(frame::RenderSetup setup, resolve(d, t, width, height, false));
  return frame::frameSpecFor(setup);
}

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr float kMaxElevationDeg = 89.f;

// The orbit's frame: the up axis, the azimuth-0 axis (+Z off the up axis, as the automatic
// framing's "front") and the azimuth-90 axis (+X for a Y-up scene).
struct Basis {
  glm::dvec3 up, front, side;
};
Basis basisOf(const glm::vec3& up) {
  Basis b;
  b.up = glm::length(up) > 0.f ? glm::normalize(glm::dvec3(up)) : glm::dvec3(0, 1, 0);
  glm::dvec3 f = glm::dvec3(0, 0, 1) - b.up.z * b.up;
  if (glm::length(f) < 1e-4) f = glm::dvec3(1, 0, 0) - b.up.x * b.up;
  b.front = glm::normalize(f);
  b.side = glm::cross(b.up, b.front);
  return b;
}

// From the target towards the eye, unit length.
glm::dvec3 backOf(const Basis& b, float azimuthDeg, float elevationDeg) {
  const double az = azimuthDeg * kDeg, el = elevationDeg * kDeg;
  return std::cos(el) * (std::sin(az) * b.side + std::cos(az) * b.front) + std::sin(el) * b.up;
}

}  // namespace

OrbitCamera OrbitCamera::from(const scene::Camera& c) {
  OrbitCamera o;
  o.target = c.target;
  o.up = c.up;
  o.fovYDeg = c.fovYDeg;
  const Basis b = basisOf(c.up);
  const glm::dvec3 v = glm::dvec3(c.eye) - glm::dvec3(c.target);
  const double dist = glm::length(v);
  o.distance = static_cast<float>(dist);
  if (dist > 0) {
    o.elevationDeg = static_cast<float>(std::asin(std::clamp(glm::dot(v, b.up) / dist, -1.0, 1.0)) / kDeg);
    o.azimuthDeg = static_cast<float>(std::atan2(glm::dot(v, b.side), glm::dot(v, b.front)) / kDeg);
  }
  return o;
}

scene::Camera OrbitCamera::camera(const scene::Scene& s) const {
  scene::Camera c;
  c.target = target;
  c.eye = glm::vec3(glm::dvec3(target) + static_cast<double>(distance) * backOf(basisOf(up), azimuthDeg, elevationDeg));
  c.up = up;
  c.fovYDeg = fovYDeg;
  scene::fitClipPlanes(c, s.bounds);
  return c;
}

void OrbitCamera::orbit(float dxPx, float dyPx, int viewportHeightPx) {
  // Half a turn per viewport height: dragging right turns the model right, dragging down looks
  // from higher up; the elevation stops short of the poles, so the view never flips.
  const float degPerPx = 180.f / static_cast<float>(std::max(1, viewportHeightPx));
  azimuthDeg = std::remainder(azimuthDeg - dxPx * degPerPx, 360.f);
  elevationDeg = std::clamp(elevationDeg + dyPx * degPerPx, -kMaxElevationDeg, kMaxElevationDeg);
}

void OrbitCamera::pan(float dxPx, float dyPx, int viewportHeightPx) {
  // At the target's depth a pixel spans 2 d tan(fov/2) / h: moving the target by that much per
  // pixel keeps the point under the cursor under it.
  const Basis b = basisOf(up);
  const glm::dvec3 back = backOf(b, azimuthDeg, elevationDeg);
  const glm::dvec3 right = glm::normalize(glm::cross(-back, b.up));
  const glm::dvec3 screenUp = glm::cross(right, -back);
  const double perPx = 2.0 * distance * std::tan(0.5 * fovYDeg * kDeg) / std::max(1, viewportHeightPx);
  target = glm::vec3(glm::dvec3(target) + perPx * (-static_cast<double>(dxPx) * right + static_cast<double>(dyPx) * screenUp));
}

void OrbitCamera::zoom(float factor) {
  if (!(factor > 0.f) || !std::isfinite(factor)) return;
  distance = std::max(distance / factor, 1e-5f);
}

void OrbitCamera::frameAll(const scene::Scene& s, float aspect) {
  if (s.bounds.empty()) return;
  if (!(aspect > 0.f) || !std::isfinite(aspect)) aspect = 16.f / 9.f;
  const Basis b = basisOf(up);
  if (b.up.y > 1.0 - 1e-6) {
    // The automatic framing of `render`, from this orbit's direction (it fits the model's own
    // points, Y up).
    scene::FramingOptions fo;
    fo.azimuthDeg = azimuthDeg;
    fo.elevationDeg = elevationDeg;
    fo.fovYDeg = fovYDeg;
    const scene::Camera c = scene::frameScene(s, aspect, fo);
    target = c.target;
    distance = glm::length(c.eye - c.target);
    return;
  }
  // Another up axis: the bounding sphere in the narrower field of view.
  const double halfV = 0.5 * fovYDeg * kDeg;
  const double halfH = std::atan(std::tan(halfV) * aspect);
  target = s.bounds.centre();
  distance = static_cast<float>(0.5 * s.bounds.diameter() / std::sin(std::min(halfV, halfH)));
}

nlohmann::json cameraJson(const scene::Camera& c) {
  // The scene file's own writer, so the form is the one it reads back.
  io::SceneFile sf;
  sf.camera.automatic = false;
  sf.camera.camera = c;
  return nlohmann::json::parse(io::sceneFileToJson(sf)).at("camera");
}

}  // namespace sf::studio
