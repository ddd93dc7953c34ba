// The CPU shading of a visibility buffer (sf/colour/shade_layers.h) in parts: the emphasis alone
// recomputed into the layers of another focus, or the colour alone, equals a full shade byte for
// byte, and leaves the other parts as they were (what a live renderer relies on when only the
// focus moves).
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "sf/colour/shade_layers.h"
#include "sf/colour/triangle_raster.h"
#include "sf/focus/focus.h"
#include "sf/scene/camera.h"
#include "sf/scene/primitives.h"

using namespace sf;

namespace {

// Boxes on a ground grid; the ground carries a texture (so shading needs each pixel's world
// point and uv for the colour).
scene::Scene texturedBoxes(bool textured = true) {
  scene::Scene s;
  scene::addGrid(s, {-1.f, 0.f, -1.5f}, {11.f, 0.f, 1.5f}, 4, 2, "ground");
  for (int i = 0; i < 5; ++i) {
    const float x = static_cast<float>(i) * 2.2f;
    scene::addBox(s, {x, 0.f, -0.8f}, {x + 1.6f, 1.2f + 0.3f * static_cast<float>(i % 2), 0.8f},
                  "box_" + std::string(1, static_cast<char>('a' + i)),
                  glm::vec3(0.2f + 0.15f * static_cast<float>(i), 0.6f, 0.9f - 0.1f * static_cast<float>(i)));
  }
  scene::finalizeScene(s);
  if (!textured) return s;
  scene::Texture t;
  t.width = t.height = 16;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      for (int c = 0; c < 4; ++c)
        t.rgba.push_back(static_cast<std::uint8_t>(c == 3 ? 255 : ((x / 4 + y / 4) % 2 ? 220 : 60) + 10 * c));
  s.textures.push_back(t);
  s.components[0].textureIndex = 0;
  s.mesh.uvs.resize(s.mesh.positions.size());
  for (std::size_t i = 0; i < s.mesh.positions.size(); ++i)
    s.mesh.uvs[i] = glm::vec2(s.mesh.positions[i].x, s.mesh.positions[i].z) * 0.4f;
  return s;
}

bool sameBytes(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  for (int y = 0; y < a.rows; ++y)
    if (std::memcmp(a.ptr(y), b.ptr(y), a.cols * a.elemSize()) != 0) return false;
  return true;
}

void expectSameLayers(const colour::ShadedLayers& a, const colour::ShadedLayers& b, bool aux,
                      const std::string& what) {
  EXPECT_TRUE(sameBytes(a.sharp, b.sharp)) << what << ": sharp";
  EXPECT_TRUE(sameBytes(a.emphasisTimesCoverage, b.emphasisTimesCoverage)) << what << ": E";
  if (!aux) return;
  EXPECT_TRUE(sameBytes(a.exactEmphasis, b.exactEmphasis)) << what << ": exact E";
  EXPECT_TRUE(sameBytes(a.positions, b.positions)) << what << ": positions";
  EXPECT_TRUE(sameBytes(a.ids, b.ids)) << what << ": ids";
}

colour::ShadedLayers copyOf(const colour::ShadedLayers& l) {
  return {l.sharp.clone(), l.emphasisTimesCoverage.clone(), l.exactEmphasis.clone(),
          l.positions.clone(), l.ids.clone(), l.points.clone(), l.pointsRays};
}

}  // namespace

TEST(SceneShading, EmphasisAloneOrColourAloneEqualsAFullShade) {
  const scene::Scene s = texturedBoxes();
  const int W = 320, H = 180;
  colour::ShadeSpec spec;
  spec.camera = scene::frameBounds(s.bounds, static_cast<float>(W) / H);
  colour::TriangleRasteriser r;
  colour::VisibilityBuffer vis;
  r.draw(s.mesh, spec.camera.projection(static_cast<float>(W) / H) * spec.camera.view(), W, H, vis);
  for (std::size_t i = 0; i < s.components.size(); ++i)
    spec.componentColours.push_back(s.components[i].materialColour);
  const colour::SceneShading shading(s);
  // Two foci of each model (the second one where the first was not).
  auto frame = [&](focus::FocusModel model, int which) {
    focus::Focus f;
    f.model = model;
    f.point = which ? glm::vec3(8.f, 0.5f, 0.f) : glm::vec3(1.f, 0.5f, 0.f);
    f.point2d = which ? glm::vec2(0.8f, 0.4f) : glm::vec2(0.2f, 0.6f);
    f.segments.push_back({which ? "box_d" : "box_a", 1.f});
    f.segmentDefault = which ? 0.2f : 0.5f;
    auto ff = focus::makeFocusFrame(f, s, spec.camera, W, H);
    EXPECT_TRUE(ff.ok());
    return *ff;
  };
  for (focus::FocusModel model : {focus::FocusModel::Segmentation, focus::FocusModel::FocalPlane,
                                  focus::FocusModel::Point2D, focus::FocusModel::Point3D})
    for (style::Shading normals : {style::Shading::Flat, style::Shading::Smooth, style::Shading::Auto})
      for (bool aux : {false, true}) {
        const char* names[] = {" auto", " flat", " smooth"};
        const std::string what = std::string(focus::focusModelName(model)) + names[static_cast<int>(normals)] + (aux ? " aux" : "");
        spec.style.shading = normals;
        spec.aux = aux;
        spec.focus = frame(model, 0);
        colour::ShadedLayers before;
        shading.shade(s, vis, spec, before);
        spec.focus = frame(model, 1);
        colour::ShadedLayers full;
        shading.shade(s, vis, spec, full);
        ASSERT_FALSE(sameBytes(before.emphasisTimesCoverage, full.emphasisTimesCoverage)) << what;
        // The new focus's emphasis into the old focus's layers.
        colour::ShadedLayers refocused = copyOf(before);
        shading.shade(s, vis, spec, refocused, colour::ShadeParts::Emphasis);
        expectSameLayers(refocused, full, aux, what + ", emphasis alone");
        // The colour alone into layers of other colours: the emphasis stays as it was.
        colour::ShadedLayers recoloured = copyOf(before);
        recoloured.sharp.setTo(cv::Scalar::all(7));
        if (aux) {
          recoloured.positions.setTo(cv::Scalar::all(-1));
          recoloured.ids.setTo(cv::Scalar::all(99));
        }
        shading.shade(s, vis, spec, recoloured, colour::ShadeParts::Colour);
        EXPECT_TRUE(sameBytes(recoloured.sharp, full.sharp)) << what << ", colour alone";
        EXPECT_TRUE(sameBytes(recoloured.emphasisTimesCoverage, before.emphasisTimesCoverage)) << what;
        if (aux) {
          EXPECT_TRUE(sameBytes(recoloured.positions, full.positions)) << what;
          EXPECT_TRUE(sameBytes(recoloured.ids, full.ids)) << what;
          EXPECT_TRUE(sameBytes(recoloured.exactEmphasis, before.exactEmphasis)) << what;
        }
      }
}

// A focus drag with the camera fixed: the Colour shade keeps each pixel's point, and the
// Emphasis-only shades after it read them instead of the triangles. The emphasis equals a full
// shade's byte for byte for every focus model — also for a model that the kept shade's focus did
// not measure in the world (its colour needing no point, untextured and flat) — and at a sample
// position; the points are only used for the rays they were found with.
TEST(SceneShading, EmphasisOnKeptPointsEqualsAFullShadeForEveryFocusModel) {
  const int W = 240, H = 136;
  for (bool textured : {false, true}) {
    const scene::Scene s = texturedBoxes(textured);
    const colour::SceneShading shading(s);
    colour::ShadeSpec spec;
    spec.camera = scene::frameBounds(s.bounds, static_cast<float>(W) / H);
    for (std::size_t i = 0; i < s.components.size(); ++i)
      spec.componentColours.push_back(s.components[i].materialColour);
    auto visFor = [&](const scene::Camera& cam, glm::vec2 sample) {
      colour::VisibilityBuffer vis;
      glm::mat4 shift(1.f);
      shift[3][0] = 2.f * (0.5f - sample.x) / static_cast<float>(W);
      shift[3][1] = -2.f * (0.5f - sample.y) / static_cast<float>(H);
      colour::TriangleRasteriser().draw(s.mesh, shift * cam.projection(static_cast<float>(W) / H) * cam.view(), W, H, vis);
      return vis;
    };
    auto focusOf = [&](focus::FocusModel model, const scene::Camera& cam) {
      focus::Focus f;
      f.model = model;
      f.point = glm::vec3(6.f, 0.6f, 0.2f);
      f.point2d = glm::vec2(0.7f, 0.45f);
      f.segments.push_back({"box_c", 1.f});
      f.segmentDefault = 0.3f;
      auto ff = focus::makeFocusFrame(f, s, cam, W, H);
      EXPECT_TRUE(ff.ok());
      return *ff;
    };
    for (glm::vec2 sample : {glm::vec2(0.5f), glm::vec2(0.375f, 0.875f)})
      for (style::Shading normals : {style::Shading::Flat, style::Shading::Smooth})
        for (bool aux : {false, true}) {
          const std::string what = std::string(textured ? "textured" : "plain") + (normals == style::Shading::Flat ? " flat" : " smooth") +
                                   (aux ? " aux" : "") + " at " + std::to_string(sample.x);
          spec.style.shading = normals;
          spec.aux = aux;
          spec.samplePosition = sample;
          const colour::VisibilityBuffer vis = visFor(spec.camera, sample);
          // Kept under a 2D focus, which measures in the image, not the world.
          spec.keepPoints = true;
          spec.focus = focusOf(focus::FocusModel::Point2D, spec.camera);
          colour::ShadedLayers kept;
          shading.shade(s, vis, spec, kept);
          ASSERT_EQ(kept.points.size(), cv::Size(W, H)) << what;
          for (focus::FocusModel model : {focus::FocusModel::Point3D, focus::FocusModel::FocalPlane,
                                          focus::FocusModel::Segmentation, focus::FocusModel::Point2D}) {
            const std::string at = what + ", " + focus::focusModelName(model);
            spec.focus = focusOf(model, spec.camera);
            spec.keepPoints = false;
            colour::ShadedLayers full;
            shading.shade(s, vis, spec, full);
            EXPECT_TRUE(full.points.empty()) << at;
            colour::ShadedLayers refocused = copyOf(kept);
            shading.shade(s, vis, spec, refocused, colour::ShadeParts::Emphasis);
            expectSameLayers(refocused, full, aux, at + ", emphasis on kept points");
          }
          // They are what it reads: points moved far away change a 3D focus's emphasis.
          spec.focus = focusOf(focus::FocusModel::Point3D, spec.camera);
          colour::ShadedLayers moved = copyOf(kept);
          moved.points.setTo(cv::Scalar::all(1e4));
          colour::ShadedLayers full;
          shading.shade(s, vis, spec, full);
          shading.shade(s, vis, spec, moved, colour::ShadeParts::Emphasis);
          EXPECT_FALSE(sameBytes(moved.emphasisTimesCoverage, full.emphasisTimesCoverage)) << what;
          // Another camera: the kept points are not its rays', the vertices are gathered again.
          colour::ShadeSpec other = spec;
          other.camera.eye += glm::vec3(0.7f, 0.4f, 0.f);
          other.focus = focusOf(focus::FocusModel::Point3D, other.camera);
          const colour::VisibilityBuffer vis2 = visFor(other.camera, sample);
          colour::ShadedLayers otherFull;
          shading.shade(s, vis2, other, otherFull);
          colour::ShadedLayers stale = copyOf(kept);
          shading.shade(s, vis2, other, stale, colour::ShadeParts::Emphasis);
          EXPECT_TRUE(sameBytes(stale.emphasisTimesCoverage, otherFull.emphasisTimesCoverage)) << what << ", another camera";
        }
  }
}
