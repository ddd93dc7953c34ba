// The stylized-focus frame, written once (Cole et al. 2006, §3), over a Backend chosen when it
// was made (sf/frame/backend.h):
//   colour (§3.2): 1. visibility → 2. shading (lit colour, E) → 3. blur pyramid + composite;
//   lines (§3.2–3.3): samples (static paths of the enabled kinds + this view's silhouettes) →
//     depth test against the polygons → runs filtered along each path → E per sample → priority → priority buffer → degree of
//     visibility in the w×w window → hysteresis (the caller's LineHistory) → runs → strokes with
//     width, opacity, texture and overshoot;
//   lines over colour.
// A live renderer: it keeps each stage's result and, frame to frame, redoes only what the change
// invalidates (each style parameter says what, sf::Invalidates in its table). A new focus with the
// camera fixed keeps the visibility buffer, the shaded colour, the line samples and their
// visibility, and redoes E, the composite, the priority buffer, density and strokes — the paper's
// "when only parameters such as the degree of focus are adjusted, the application refreshes at
// video rates" (§4). A frame depends only on the spec, the scene and the LineHistory passed in.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>

#include "sf/base/result.h"
#include "sf/frame/backend.h"
#include "sf/frame/frame_spec.h"
#include "sf/lines/feature_edges.h"
#include "sf/lines/silhouettes.h"
#include "sf/lines/temporal_visibility.h"
#include "sf/style/palette.h"

namespace sf::frame {

// The per-path visibility a sequence of frames remembers (the style's lines.hysteresis and
// lines.temporal_rate, beyond the paper), owned by the caller: a frame is a pure function of its
// inputs plus this state, and the state one of the last few frames' inputs
// (sf/lines/temporal_visibility.h). It restarts by itself when the paths it was kept for change
// (another scene, other line kinds).
struct LineHistory {
  lines::TemporalVisibility hysteresis;
  std::uint64_t pathsGeneration = 0;  // the renderer's path set it belongs to
  void reset() { hysteresis.reset(); }
};

// The work the renderer did, counted (not timed): tests check what a change redid.
struct WorkCounts {
  long featureLineExtractions = 0;  // the scene's feature lines (crease angle)
  long colourRecomputes = 0;        // per-component colours from the style
  long lineSamplings = 0;           // static + silhouette paths sampled for a view
  long lineVisibilityTests = 0;     // line samples depth-tested and filtered
  long priorityBuffers = 0;
  long strokePasses = 0;
  long frames = 0;
};

struct SceneOptions {
  std::vector<style::ColourRule> colourRules;  // the scene file's colour rules
  std::filesystem::path lineCacheDir;         // feature-line cache (none when empty)
};

// The 3D point and component under a pixel.
struct Pick {
  glm::vec3 position{0.f};
  int component = -1;
};

class Renderer {
 public:
  explicit Renderer(std::unique_ptr<Backend> backend);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The scene every later frame draws (copied; feature lines are extracted by the first frame
  // that draws lines, with its style's crease angle).
  void setScene(const scene::Scene& s, SceneOptions o = {});
  // Feature lines given instead of extracted (tests: synthetic paths over any occluders).
  void setFeatureLines(lines::FeatureLines fl);
  bool hasScene() const { return scene_ != nullptr; }
  const scene::Scene& scene() const { return *scene_; }
  const lines::FeatureLines& featureLines() const { return lines_; }

  // One frame. `history`: the hysteresis state to carry (none: each frame on its own).
  Result<Frame> render(const FrameSpec& spec, LineHistory* history = nullptr);

  // The point of the model under pixel (x, y) of this spec's view (px, top-left origin), or
  // nothing on the background.
  Result<std::optional<Pick>> pick(const FrameSpec& spec, int x, int y);
  // The model's pixel nearest to (x, y) in this spec's view — (x, y) itself when the model
  // covers it — with its pick; nothing when the model is nowhere in view.
  struct NearestPick {
    Pick pick;
    int x = 0, y = 0;
    float distancePx = 0.f;
  };
  Result<std::optional<NearestPick>> nearestPick(const FrameSpec& spec, int x, int y);

  Backend& backend() { return *backend_; }
  const WorkCounts& work() const { return work_; }

 private:
  struct Cache;
  Result<AuxLayers> auxFor(const FrameSpec& spec);  // the view drawn, its ids and positions
  std::unique_ptr<Backend> backend_;
  std::shared_ptr<const scene::Scene> scene_;
  SceneOptions sceneOptions_;
  lines::FeatureLines lines_;
  bool linesGiven_ = false;
  std::optional<lines::FeatureLineOptions> linesOptions_;  // what lines_ were extracted with
  std::unique_ptr<Cache> cache_;
  WorkCounts work_;
};

}  // namespace sf::frame
