// What the studio's viewport shows, from the document (issue 14): the frame spec of Scene mode at
// the playhead — the scene file resolved as `stylefocus render` resolves it, with the keyframes
// evaluated as `stylefocus pull` does (sf/anim/timeline.h) — and the orbit/pan/zoom camera the
// mouse drives. No GL.
#pragma once

#include <memory>
#include <optional>

#include "sf/base/result.h"
#include "sf/frame/frame_setup.h"
#include "sf/frame/frame_spec.h"
#include "sf/io/scene_file.h"
#include "sf/scene/camera.h"
#include "sf/scene/scene.h"
#include "sf/style/palette.h"
#include "sf/studio/document.h"

namespace sf::studio {

// The setup of the document's scene at time t in seconds (its animation's keys applied when it
// has any, at t itself — between frames too, so that scrubbing is smooth; a t that is not finite
// is 0), at `width` × `height` (the viewport's size; the document's own size for exports).
// Resolves everything afresh (the automatic framing fits every vertex): a reference and one-off
// calls; the viewport uses a ViewResolver.
Result<frame::RenderSetup> setupAt(const Document& d, const scene::Scene& s, double t, int width, int height);
Result<frame::FrameSpec> frameSpecAt(const Document& d, const scene::Scene& s, double t, int width, int height);

// setupAt and frameSpecAt with what depends only on the model kept between calls: the automatic
// framing (kept per framing options and aspect ratio) and the component colours (per palette,
// colour source, variation and colour rules). An edit of a focus, emphasis or line parameter then
// costs no framing and no colouring; the results equal the free functions' exactly (the tests
// compare them over a sequence of edits). Not thread-safe: one per thread (the UI's, the
// worker's).
class ViewResolver {
 public:
  // The scene every call resolves against.
  explicit ViewResolver(std::shared_ptr<const scene::Scene> s);
  Result<frame::RenderSetup> setupAt(const Document& d, double t, int width, int height);
  // Without component colours (a frame spec has none: the renderer derives them).
  Result<frame::FrameSpec> frameSpecAt(const Document& d, double t, int width, int height);
  // An automatic framing of the scene (scene::frameScene for these options and aspect ratio),
  // made where it costs the UI nothing: a ModelLoader makes the viewport's after the load, and
  // the UI's resolver adopts it, so that its first frame (the city: 6 ms) frames nothing.
  struct Framing {
    scene::FramingOptions options;
    float aspect = 0;
    scene::Camera camera;
  };
  static Framing frame(const scene::Scene& s, const scene::FramingOptions& options, float aspect);
  // Used while a document's framing options and the aspect ratio are the framing's own.
  void adopt(Framing f) { framed_ = std::move(f); }
  const scene::Scene& scene() const { return *scene_; }
  const std::shared_ptr<const scene::Scene>& sharedScene() const { return scene_; }
  // What was computed, not kept (tests): automatic framings and component colourings.
  struct Counts {
    int framings = 0, colourings = 0;
  };
  Counts counts() const { return counts_; }

 private:
  Result<frame::RenderSetup> resolve(const Document& d, double t, int width, int height, bool colours);
  std::shared_ptr<const scene::Scene> scene_;
  std::optional<Framing> framed_;
  struct Coloured {
    style::ColourSource source;
    style::Palette palette;
    float variation = 0;
    std::vector<style::ColourRule> rules;
    std::vector<glm::vec3> colours;
  };
  std::optional<Coloured> coloured_;
  Counts counts_;
};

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
