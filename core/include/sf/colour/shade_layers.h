// Cole et al. 2006, §3.2: the colour pass's per-pixel layers — the model's lit colour and the
// emphasis E (§3.1) — shaded once per pixel from a visibility buffer (colour/triangle_raster.h).
// The CPU twin of gl/shaders/scene.vert + scene_colour.frag: flat faces lit from their face normal
// at the provoking (last) vertex, smooth ones from the interpolated normal (the file's vertex
// normals, or with shading.normals = auto colour/shading_normals.h's per corner); E from the focus
// model at the pixel's world point (the view ray met with the triangle's plane, which is what
// GL's perspective-correct interpolation gives at the pixel centre); diffuse textures sampled as
// GL does (colour/texture_pyramid.h), the level of detail from the uv one pixel right and down.
#pragma once

#include <mutex>
#include <optional>
#include <vector>

#include <glm/glm.hpp>
#include <opencv2/core.hpp>

#include "sf/focus/focus.h"
#include "sf/colour/shading_normals.h"
#include "sf/colour/texture_pyramid.h"
#include "sf/colour/triangle_raster.h"
#include "sf/scene/camera.h"
#include "sf/scene/scene.h"
#include "sf/style/style.h"

namespace sf::colour {

// The most memory the CPU backend keeps points in (12 bytes a pixel and sample: 1280x720 with 4
// samples is 44 MB); a larger frame gathers the vertices in each focus-only shade.
constexpr double kKeptPointsBytes = 64e6;

struct ShadeSpec {
  scene::Camera camera;
  focus::FocusFrame focus;
  style::Style style;
  std::vector<glm::vec3> componentColours;  // one per component
  bool aux = false;  // also fill positions, ids and exactEmphasis
  // A Colour shade also keeps each pixel's point in ShadedLayers::points, for the Emphasis-only
  // shades of the same view that may follow (a focus drag or pull with the camera fixed): they
  // then read 12 bytes a pixel instead of gathering the triangle's vertices. The caller weighs
  // the memory (sf/frame's CPU backend keeps them up to kKeptPointsBytes).
  bool keepPoints = false;
  // Where in each pixel (from its top-left corner, in pixels) the view rays pass: the centre, or
  // a sample position for a multisampled frame (whose visibility buffer was rasterised with the
  // projection shifted to match).
  glm::vec2 samplePosition{0.5f, 0.5f};
};

struct ShadedLayers {
  cv::Mat sharp;                  // CV_8UC4 RGBA, premultiplied by coverage (0 or 255), top row first
  cv::Mat emphasisTimesCoverage;  // CV_32F: E where the model covers the pixel, 0 elsewhere
  cv::Mat exactEmphasis;          // aux, CV_32F: E, NaN on the background
  cv::Mat positions;              // aux, CV_32FC3: world position, 0 on the background
  cv::Mat ids;                    // aux, CV_32S: component + 1, 0 on the background
  // ShadeSpec::keepPoints: CV_32FC3, where each covered pixel's view ray meets its triangle's
  // plane (what the focus models measure), and the view rays they were found with. An
  // Emphasis-only shade uses them when its rays are these, and gathers the vertices otherwise.
  cv::Mat points;
  struct Rays {
    glm::vec3 eye{0.f}, d00{0.f}, dx{0.f}, dy{0.f};
    glm::vec2 sample{-1.f};
    int width = 0, height = 0;
    bool operator==(const Rays&) const = default;
  } pointsRays;
};

// The parts of ShadedLayers that SceneShading::shade computes. Colour: sharp (the lit colour and
// coverage) and the aux positions and ids, which depend on the camera, the lighting and the
// colours; Emphasis: emphasisTimesCoverage and the aux exactEmphasis, which depend on the focus
// and the emphasis parameters too. A focus change with the camera fixed recomputes Emphasis
// alone into the layers of the last full shade, from the same visibility buffer.
enum class ShadeParts : unsigned { Colour = 1, Emphasis = 2, All = 3 };
constexpr ShadeParts operator|(ShadeParts a, ShadeParts b) {
  return static_cast<ShadeParts>(static_cast<unsigned>(a) | static_cast<unsigned>(b));
}
constexpr bool hasPart(ShadeParts set, ShadeParts part) {
  return (static_cast<unsigned>(set) & static_cast<unsigned>(part)) != 0;
}

// What shading needs of a scene besides the scene itself, prepared once.
class SceneShading {
 public:
  explicit SceneShading(const scene::Scene& s);
  // vis must come from rasterising s's mesh with spec.camera at the image size of vis. Computes
  // `parts` of out (allocating them for the size of vis) and leaves the others as they are: what
  // a shade of the same vis and spec with ShadeParts::All would give, when they come from one.
  void shade(const scene::Scene& s, const VisibilityBuffer& vis, const ShadeSpec& spec, ShadedLayers& out,
             ShadeParts parts = ShadeParts::All) const;

 private:
  // shading.normals = auto: the per-corner normals for the crease angle they were made for, made
  // on first use (shade() is called from one thread at a time; the lock makes that safe anyway).
  const ShadingNormals& autoNormals(const scene::Scene& s, float creaseAngleDeg) const;
  void emphasisFromPoints(const scene::Scene& s, const VisibilityBuffer& vis, const ShadeSpec& spec,
                          ShadedLayers& out) const;

  std::vector<glm::vec3> faceNormal_;  // per triangle: unit normal (the vertex normal if degenerate)
  mutable std::mutex autoMutex_;
  mutable std::optional<float> autoAngle_;
  mutable ShadingNormals auto_;
  std::vector<TexturePyramid> textures_;  // one per scene texture
  bool textured_ = false;
};

}  // namespace sf::colour
