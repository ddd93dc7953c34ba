// Calm colours for models without their own (issue 11): with the illustrator palette (the
// default) and the uniform style — one emphasis everywhere, so no effect desaturates anything —
// the rendered object's CIE Lab chroma stays low (p95 <= 15) and its largest component (terrain,
// ground plate, base) near-neutral (mean chroma <= 8). On a synthetic scene, and over the
// uncoloured models of ../shared. CPU backend: no GL needed.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sf/focus/focus.h"
#include "sf/frame/renderer.h"
#include "sf/scene/camera.h"
#include "sf/scene/load_model.h"
#include "sf/scene/primitives.h"
#include "sf/style/palette.h"
#include "sf/style/style.h"
#include "test_support.h"

using namespace sf;

namespace {

struct Chroma {
  double p95 = 0;           // over the object's pixels
  double largestMean = 0;   // over the largest component's pixels
  int objectPixels = 0;
};

double percentile(std::vector<float> v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

std::size_t largestComponent(const scene::Scene& s) {
  std::vector<double> area(s.components.size(), 0.0);
  const auto& m = s.mesh;
  for (std::size_t ci = 0; ci < s.components.size(); ++ci)
    for (std::uint32_t t = s.components[ci].firstIndex; t + 2 < s.components[ci].firstIndex + s.components[ci].indexCount; t += 3)
      area[ci] += 0.5 * glm::length(glm::cross(m.positions[m.indices[t + 1]] - m.positions[m.indices[t]],
                                               m.positions[m.indices[t + 2]] - m.positions[m.indices[t]]));
  return static_cast<std::size_t>(std::max_element(area.begin(), area.end()) - area.begin());
}

// Renders s with the style (its own palette colours) on the CPU backend, lines off, and measures
// the chroma of the pixels the model covers.
Chroma renderedChroma(const scene::Scene& s, const style::Style& st, const std::string& dumpName) {
  const int W = 480, H = 270;
  frame::FrameSpec spec;
  spec.width = W;
  spec.height = H;
  spec.msaa = 1;
  spec.lines = false;
  spec.style = st;
  spec.camera = scene::frameScene(s, static_cast<float>(W) / H);
  focus::Focus f;
  f.model = focus::FocusModel::Point2D;
  f.point2d = {0.5f, 0.5f};
  auto ff = focus::makeFocusFrame(f, s, spec.camera, W, H);
  EXPECT_TRUE(ff.ok());
  if (!ff.ok()) return {};
  spec.focus = *ff;
  frame::Renderer r(frame::makeCpuBackend());
  r.setScene(s);
  auto frame = r.render(spec);
  EXPECT_TRUE(frame.ok()) << frame.error().message;
  if (!frame.ok()) return {};
  const auto colours = style::componentColours(s, st, {});
  auto aux = r.backend().readAux({&spec.focus, &spec.style, colours});
  EXPECT_TRUE(aux.ok());
  if (!aux.ok()) return {};
  test::dumpImages(dumpName, frame->image);
  cv::Mat lab;
  frame->image.convertTo(lab, CV_32FC3, 1.0 / 255.0);
  cv::cvtColor(lab, lab, cv::COLOR_BGR2Lab);
  const auto largest = static_cast<std::int32_t>(largestComponent(s)) + 1;
  std::vector<float> all;
  double sumLargest = 0;
  int nLargest = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::int32_t id = aux->ids.at<std::int32_t>(y, x);
      if (id == 0) continue;
      const cv::Vec3f p = lab.at<cv::Vec3f>(y, x);
      const float c = std::hypot(p[1], p[2]);
      all.push_back(c);
      if (id == largest) {
        sumLargest += c;
        ++nLargest;
      }
    }
  Chroma out;
  out.objectPixels = static_cast<int>(all.size());
  out.p95 = percentile(all, 0.95);
  out.largestMean = nLargest ? sumLargest / nLargest : 0.0;
  return out;
}

style::Style uniformStyle() {
  auto st = style::resolveStyle("uniform");
  EXPECT_TRUE(st.ok());
  return st.ok() ? *st : style::Style{};
}

// A ground plate (the largest part) with walls, posts and a roof of related names, no colours.
scene::Scene uncolouredYard() {
  scene::Scene s;
  scene::addGrid(s, {-6.f, 0.f, -4.f}, {6.f, 0.f, 4.f}, 6, 4, "terrain");
  for (int i = 0; i < 4; ++i) {
    const float x = -4.5f + 2.6f * static_cast<float>(i);
    scene::addBox(s, {x, 0.f, -1.f}, {x + 1.8f, 1.5f + 0.4f * static_cast<float>(i % 2), 1.f}, "IfcWall_" + std::to_string(i));
  }
  scene::addBox(s, {-4.8f, 1.9f, -1.3f}, {4.8f, 2.2f, 1.3f}, "IfcRoof_main");
  for (int i = 0; i < 3; ++i)
    scene::addCylinder(s, {-3.f + 3.f * static_cast<float>(i), 0.f, 2.5f}, 0.3f, 1.2f, 20, "post_" + std::to_string(i));
  for (auto& c : s.components) c.hasMaterialColour = false;
  scene::finalizeScene(s);
  return s;
}

}  // namespace

TEST(Palette, IllustratorIsTheDefaultAndNamesGroupIntoHueFamilies) {
  EXPECT_EQ(style::Style{}.palette, style::Palette::Illustrator);
  EXPECT_EQ(uniformStyle().palette, style::Palette::Illustrator);
  EXPECT_EQ(style::paletteName("IfcWallStandardCase_Wand-Ext-ERDG-1_3rPX_Juz59peXXY6wDJl18").group, "ifcwallstandardcase");
  EXPECT_EQ(style::paletteName("e1453_structures_fence_stone").family, "structures fence stone");
  EXPECT_EQ(style::paletteName("AXIS_04_OBJ-0001/AOBJ_0001_003").family, style::paletteName("AXIS_04_OBJ-0001/AOBJ_0001_004").family);
  EXPECT_NE(style::paletteName("AXIS_04_OBJ-0001/AOBJ_0001_003").family, style::paletteName("AXIS_08_OBJ-0001/AOBJ_0001_007").family);
  EXPECT_EQ(style::paletteName("props_parth_roof.dae").group, "props");
}

TEST(Palette, IllustratorColoursAreLowChromaAndTheLargestPartNearNeutral) {
  const scene::Scene s = uncolouredYard();
  style::Style st;
  const auto colours = style::componentColours(s, st, {});
  ASSERT_EQ(colours.size(), s.components.size());
  auto chroma = [](const glm::vec3& rgb) {
    cv::Mat lab(1, 1, CV_32FC3, cv::Scalar(rgb.b, rgb.g, rgb.r));
    cv::cvtColor(lab, lab, cv::COLOR_BGR2Lab);
    const cv::Vec3f p = lab.at<cv::Vec3f>(0, 0);
    return std::hypot(p[1], p[2]);
  };
  for (std::size_t i = 0; i < colours.size(); ++i) {
    EXPECT_LE(chroma(colours[i]), 12.5f) << s.components[i].name;
    EXPECT_GE(chroma(colours[i]), i == 0 ? 0.f : 2.f) << s.components[i].name << ": colourless";
  }
  EXPECT_LE(chroma(colours[0]), 5.f) << "the terrain, the largest part";
  // One hue family per group: the walls' colours lie closer to each other than to the posts'.
  auto dist = [](const glm::vec3& a, const glm::vec3& b) { return glm::length(a - b); };
  EXPECT_LT(dist(colours[1], colours[2]), dist(colours[1], colours[6]));
  EXPECT_EQ(colours[6], colours[7]) << "post_0 and post_1 are one family";
}

TEST(Palette, TheUniformStyleRendersASyntheticYardCalm) {
  const scene::Scene s = uncolouredYard();
  const Chroma c = renderedChroma(s, uniformStyle(), "yard_illustrator");
  ASSERT_GT(c.objectPixels, 10000);
  EXPECT_LE(c.p95, 15.0);
  EXPECT_LE(c.largestMean, 8.0);
  std::printf("yard, illustrator: chroma p95 %.1f, largest component mean %.1f\n", c.p95, c.largestMean);
  // The measure tells the palettes apart: workbench, the old default, is louder.
  style::Style wb = uniformStyle();
  wb.palette = style::Palette::Workbench;
  const Chroma w = renderedChroma(s, wb, "yard_workbench");
  std::printf("yard, workbench: chroma p95 %.1f, largest component mean %.1f\n", w.p95, w.largestMean);
  EXPECT_GT(w.p95, c.p95);
}

namespace {
class UncolouredSharedModels : public ::testing::TestWithParam<const char*> {};
}  // namespace

TEST_P(UncolouredSharedModels, RenderCalmWithTheUniformStyle) {
  SF_REQUIRE_SHARED_ASSET(path, GetParam());
  auto s = scene::loadModel(path);
  ASSERT_TRUE(s.ok()) << s.error().message;
  for (const auto& c : s->components) ASSERT_FALSE(c.hasMaterialColour) << c.name << ": the model has colours of its own";
  std::string name = path.stem().string();
  const Chroma c = renderedChroma(*s, uniformStyle(), name);
  ASSERT_GT(c.objectPixels, 1000);
  std::printf("%s: %zu components, chroma p95 %.1f, largest component mean %.1f\n", name.c_str(), s->components.size(),
              c.p95, c.largestMean);
  EXPECT_LE(c.p95, 15.0);
  EXPECT_LE(c.largestMean, 8.0);
  style::Style wb = uniformStyle();
  wb.palette = style::Palette::Workbench;
  const Chroma w = renderedChroma(*s, wb, name + "_workbench");
  std::printf("%s with workbench (the old default): chroma p95 %.1f, largest component mean %.1f\n", name.c_str(), w.p95,
              w.largestMean);
}

INSTANTIATE_TEST_SUITE_P(Assets, UncolouredSharedModels,
                         ::testing::Values("models/architecture/0ad_napata_city_247k.obj",
                                           "models/architecture/0ad_seleucids_wonder.obj",
                                           "models/architecture/0ad_romans_temple_mars.obj",
                                           "models/architecture/0ad_hellenes_temple_epic.obj",
                                           "models/architecture/AC14-FZK-Haus_named.obj",
                                           "models/architecture/sh3d_spiralStaircase.obj",
                                           "models/mechanical/fg_CG-57_cruiser_named.obj",
                                           "models/mechanical/kuka_kr16_links.obj",
                                           "models/classic/npm_teapot.obj", "models/classic/npm_bunny.obj"),
                         [](const auto& p) {
                           std::string n = std::filesystem::path(p.param).stem().string();
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });
