// What the studio's viewport shows, from the document (issue 14): the frame spec of Scene mode at
// the playhead — the scene file resolved as `stylefocus render` resolves it, with the keyframes
// evaluated as `stylefocus pull` does (sf/anim/timeline.h) — and the orbit/pan/zoom camera the
// mouse drives. No GL.
#pragma once

#include "sf/base/result.h"
#include "sf/frame/frame_setup.h"
#include "sf/frame/frame_spec.h"
#include "sf/io/scene_file.h"
#include "sf/scene/camera.h"
#include "sf/scene/scene.h"
#include "sf/studio/document.h"

namespace sf::studio {

// The setup of the document's scene at time t (its animation's keys applied when it has any),
// at `width` × `height` (the viewport's size; the document's own size for exports).
Result<frame::RenderSetup> setupAt(const Document& d, const scene::Scene& s, double t, int width, int height);
Result<frame::FrameSpec> frameSpecAt(const Document& d, const scene::Scene& s, double t, int width, int height);

// The camera the mouse moves: an orbit about a target (azimuth about the scene's up, elevation
// kept within ±89°, so it never flips), pan in the view plane, zoom towards the target.
struct OrbitCamera {
  glm::vec3 target{0.f};
  float distance = 5.f, azimuthDeg = 35.f, elevationDeg = 28.f, fovYDeg = 35.f;
  glm::vec3 up{0.f, 1.f, 0.f};

  static OrbitCamera from(const scene::Camera& c);
  scene::Camera camera(const scene::Scene& s) const;  // near/far from the scene's bounds
  void orbit(float dxPx, float dyPx, int viewportHeightPx);  // a drag across the viewport
  void pan(float dxPx, float dyPx, int viewportHeightPx);    // the point under the cursor follows it
  void zoom(float factor);                                   // > 1: closer
  // The whole model in view at this aspect ratio (width / height), from the current direction.
  void frameAll(const scene::Scene& s, float aspect = 16.f / 9.f);
};

// The scene-file camera JSON of an orbit camera (for the "set_camera" action).
nlohmann::json cameraJson(const scene::Camera& c);

}  // namespace sf::studio
