// Cole et al. 2006, §3.2: the colour pass's per-pixel layers — the model's lit colour and the
// emphasis E (§3.1) — shaded once per pixel from a visibility buffer (render/triangle_raster.h).
// The CPU twin of gl/shaders/scene.vert + scene_colour.frag: flat faces lit from their face normal
// at the provoking (last) vertex, smooth ones from the interpolated normal; E from the focus
// model at the pixel's world point (the view ray met with the triangle's plane, which is what
// GL's perspective-correct interpolation gives at the pixel centre); diffuse textures sampled as
// GL does (render/texture_pyramid.h), the level of detail from the uv one pixel right and down.
#pragma once

#include <vector>

#include <glm/glm.hpp>
#include <opencv2/core.hpp>

#include "sf/focus/focus.h"
#include "sf/colour/texture_pyramid.h"
#include "sf/colour/triangle_raster.h"
#include "sf/scene/camera.h"
#include "sf/scene/scene.h"
#include "sf/style/style.h"

namespace sf::colour {

struct ShadeSpec {
  scene::Camera camera;
  focus::FocusFrame focus;
  style::Style style;
  std::vector<glm::vec3> componentColours;  // one per component
  bool aux = false;  // also fill positions, ids and exactEmphasis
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
};

// What shading needs of a scene besides the scene itself, prepared once.
class SceneShading {
 public:
  explicit SceneShading(const scene::Scene& s);
  // vis must come from rasterising s's mesh with spec.camera at the image size of vis.
  void shade(const scene::Scene& s, const VisibilityBuffer& vis, const ShadeSpec& spec, ShadedLayers& out) const;

 private:
  std::vector<glm::vec3> faceNormal_;  // per triangle: unit normal (the vertex normal if degenerate)
  std::vector<TexturePyramid> textures_;  // one per scene texture
  bool textured_ = false;
};

}  // namespace sf::colour
