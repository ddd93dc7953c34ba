// Cole et al. 2006, §3.1: focus models and the emphasis transfer function — the CPU reference.
// The GLSL twin is gl/shaders/emphasis.glsl; tests/gl/emphasis_test.cpp proves they agree.
//
// f(p) per model:
//   segmentation    1 − f_i, where f_i ∈ [0, 1] is the focus value the user gave p's component
//                   (1 = in focus), so that every model measures "distance from the focus"
//   focal plane     |(p − p_f) · view direction| / model diameter
//   2D focal point  ‖proj(p) − p_f‖ / image diameter (pixels)
//   3D focal point  ‖p − p_f‖ / model diameter
// T(p) = clamp((f(p) − d0) / (d1 − d0)), and E(p) = (1 − T) e0 + T e1.
//
// The paper prints E = T e0 + (1 − T) e1 while calling e0 the strongest emphasis; with T = 0 at
// the focus that formula would give the focus the *weakest* emphasis. We implement the intent:
// E = e0 at the focus (f ≤ d0) and E = e1 beyond d1.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "sf/base/result.h"
#include "sf/scene/camera.h"
#include "sf/scene/scene.h"

namespace sf::focus {

enum class FocusModel { Segmentation, FocalPlane, Point2D, Point3D };
const char* focusModelName(FocusModel m);

struct SegmentRule {
  std::string pattern;  // glob over component, mesh and material names
  float value = 1.f;    // f_i: 1 = fully in focus, 0 = out of focus
  bool operator==(const SegmentRule&) const = default;
};

struct Focus {
  FocusModel model = FocusModel::Point3D;
  glm::vec3 point{0.f};      // p_f for 3D point and focal plane (world space)
  glm::vec2 point2d{0.5f};   // p_f for the 2D model, fractions of the image from the top left
  std::vector<SegmentRule> segments;
  float segmentDefault = 0.f;  // f_i of components no rule matches
  bool operator==(const Focus&) const = default;
};

struct EmphasisParams {
  float d0 = 0.05f, d1 = 0.45f, e0 = 1.f, e1 = 0.f;
};

// Everything f(p) needs besides p itself.
struct FocusFrame {
  FocusModel model = FocusModel::Point3D;
  glm::vec3 point{0.f};
  glm::vec2 pointPx{0.f};        // 2D focus in pixels
  glm::vec3 viewDir{0, 0, -1};
  float modelDiameter = 1.f;
  float imageDiameterPx = 1.f;
  std::vector<float> componentFocus;  // f_i per component (segmentation)
};

// The focus a scene renders with: the one given, else a 3D point at the middle of the model's
// bounds (a model opened alone, a scene file without "focus").
Focus focusOrCentre(const std::optional<Focus>& given, const scene::Scene& s);

// Resolves the focus against a scene and view. Fails when a segment pattern matches no component.
Result<FocusFrame> makeFocusFrame(const Focus& f, const scene::Scene& s, const scene::Camera& cam,
                                  int width, int height);

// f(p): worldPos for the 3D models, pixel (x, y) for the 2D one, component for segmentation.
float focusValue(const FocusFrame& ff, const glm::vec3& worldPos, const glm::vec2& pixel,
                 std::uint32_t component);
float transferT(float f, const EmphasisParams& e);
float emphasis(float f, const EmphasisParams& e);

// The segmentation focus values f_i a fraction u of the way from `from` to `to` (beyond the paper:
// a focus pull between parts): each component's emphasis E moves linearly from the one's to the
// other's, the value being the one whose E is that blend, through T's inverse. (Lerping f_i
// itself would leave both parts out of focus for a while in the middle, where 1 − f_i > d1 for
// both.) Where the transfer is a step (d1 <= d0) or flat (e0 = e1), f_i linearly.
std::vector<float> crossFadeFocusValues(const std::vector<float>& from, const std::vector<float>& to, float u,
                                        const EmphasisParams& e);

// Parses the CLI form: "3d:X,Y,Z", "2d:U,V", "plane:X,Y,Z", "segment:PATTERN=F,PATTERN=F[,*=F]".
Result<Focus> parseFocus(const std::string& text);
std::string focusToString(const Focus& f);

}  // namespace sf::focus
