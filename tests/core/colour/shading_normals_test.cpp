// Shading normals per component (sf/colour/shading_normals.h, issue 11): a tessellated cylinder's
// side is shaded smooth — no facet steps in the luminance across it — with its rims kept sharp,
// while a box stays flat, each face one uniform colour, whatever shading.normals = auto decides.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "sf/colour/shade_layers.h"
#include "sf/colour/shading_normals.h"
#include "sf/colour/triangle_raster.h"
#include "sf/focus/focus.h"
#include "sf/scene/camera.h"
#include "sf/scene/primitives.h"
#include "test_support.h"

using namespace sf;

namespace {

// A cylinder (component 0) and a box (component 1) side by side.
scene::Scene cylinderAndBox() {
  scene::Scene s;
  scene::addCylinder(s, {0.f, 0.f, 0.f}, 1.f, 2.5f, 24, "boss");
  scene::addBox(s, {1.8f, 0.f, -0.9f}, {3.6f, 1.8f, 0.9f}, "block");
  scene::finalizeScene(s);
  return s;
}

struct Shaded {
  cv::Mat rgba, ids;
};

Shaded shade(const scene::Scene& s, style::Shading mode, int W, int H) {
  colour::ShadeSpec spec;
  spec.camera = scene::frameBounds(s.bounds, static_cast<float>(W) / H);
  spec.style.shading = mode;
  spec.aux = true;
  spec.componentColours.assign(s.components.size(), glm::vec3(0.85f));
  focus::Focus f;
  f.model = focus::FocusModel::Point2D;
  auto ff = focus::makeFocusFrame(f, s, spec.camera, W, H);
  EXPECT_TRUE(ff.ok());
  if (ff.ok()) spec.focus = *ff;
  colour::TriangleRasteriser r;
  colour::VisibilityBuffer vis;
  r.draw(s.mesh, spec.camera.projection(static_cast<float>(W) / H) * spec.camera.view(), W, H, vis);
  colour::ShadedLayers out;
  colour::SceneShading(s).shade(s, vis, spec, out);
  return {out.sharp, out.ids};
}

// Luminance along row y over the pixels of component id (ids = id + 1), a few pixels in from
// its silhouettes.
std::vector<float> rowLuminance(const Shaded& sh, int y, int id) {
  std::vector<float> v;
  for (int x = 0; x < sh.rgba.cols; ++x) {
    if (sh.ids.at<std::int32_t>(y, x) != id + 1) continue;
    const cv::Vec4b p = sh.rgba.at<cv::Vec4b>(y, x);
    v.push_back(0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]);
  }
  const std::size_t margin = 4;
  if (v.size() <= 2 * margin) return {};
  return std::vector<float>(v.begin() + margin, v.end() - margin);
}

float maxAbs(const std::vector<float>& v, int order) {
  float m = 0.f;
  for (std::size_t i = static_cast<std::size_t>(order); i < v.size(); ++i) {
    const float d = order == 1 ? v[i] - v[i - 1] : v[i] - 2.f * v[i - 1] + v[i - 2];
    m = std::max(m, std::abs(d));
  }
  return m;
}

}  // namespace

TEST(ShadingNormals, CurvedComponentsAreSmoothAndSplitAtCreases) {
  const scene::Scene s = cylinderAndBox();
  const colour::ShadingNormals n = colour::shadingNormals(s, 35.f);
  ASSERT_EQ(n.smooth.size(), 2u);
  EXPECT_EQ(n.smooth[0], 1) << "the cylinder is curved";
  EXPECT_EQ(n.smooth[1], 0) << "the box is planar";
  const auto& cyl = s.components[0];
  for (std::uint32_t q = cyl.firstIndex; q < cyl.firstIndex + cyl.indexCount; ++q) {
    const glm::vec3 p = s.mesh.positions[s.mesh.indices[q]], nq = n.corner[q];
    EXPECT_NEAR(glm::length(nq), 1.f, 1e-5f);
    const bool cap = std::abs(n.corner[q - q % 3].y) > 0.5f;  // the face's first corner tells
    if (cap) {
      EXPECT_NEAR(std::abs(nq.y), 1.f, 1e-5f) << "a cap corner leans into the side: the rim is not split";
    } else {
      EXPECT_NEAR(nq.y, 0.f, 1e-5f) << "a side corner leans into a cap";
      EXPECT_GT(glm::dot(nq, glm::normalize(glm::vec3(p.x, 0.f, p.z))), 0.999f) << "not the radial normal";
    }
  }
  // The box's corners carry their face normals.
  const auto& box = s.components[1];
  for (std::uint32_t q = box.firstIndex; q < box.firstIndex + box.indexCount; ++q) {
    const std::size_t t = q / 3;
    const glm::vec3 a = s.mesh.positions[s.mesh.indices[3 * t]], b = s.mesh.positions[s.mesh.indices[3 * t + 1]],
                    c = s.mesh.positions[s.mesh.indices[3 * t + 2]];
    EXPECT_GT(glm::dot(n.corner[q], glm::normalize(glm::cross(b - a, c - a))), 0.99999f);
  }
  // A crease angle below the cylinder's 15 degree steps makes its side creases: flat.
  EXPECT_EQ(colour::shadingNormals(s, 10.f).smooth[0], 0);
}

TEST(ShadingNormals, AutoShowsNoFacetStepsOnACylinderAndKeepsABoxFlat) {
  const scene::Scene s = cylinderAndBox();
  const int W = 480, H = 270;
  const Shaded autoShaded = shade(s, style::Shading::Auto, W, H);
  const Shaded flat = shade(s, style::Shading::Flat, W, H);
  test::dumpImages("auto", autoShaded.rgba, flat.rgba);
  int rows = 0;
  for (int y = H / 3; y < 2 * H / 3; y += 9) {
    const std::vector<float> a = rowLuminance(autoShaded, y, 0), f = rowLuminance(flat, y, 0);
    if (a.size() < 40) continue;
    ++rows;
    // Flat: a step at every facet edge; smooth: a curve, its second difference within rounding.
    EXPECT_GE(maxAbs(f, 1), 4.f) << "row " << y << ": the flat cylinder shows no facets (the test sees nothing)";
    EXPECT_LE(maxAbs(a, 2), 2.5f) << "row " << y << ": facet steps on the smooth side";
  }
  EXPECT_GE(rows, 5);
  // The box: exactly the flat shading, one colour per face.
  int boxPixels = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (flat.ids.at<std::int32_t>(y, x) == 2 && autoShaded.ids.at<std::int32_t>(y, x) == 2) {
        ++boxPixels;
        ASSERT_EQ(autoShaded.rgba.at<cv::Vec4b>(y, x), flat.rgba.at<cv::Vec4b>(y, x)) << "box pixel " << x << ", " << y;
      }
  EXPECT_GT(boxPixels, 5000);
}
