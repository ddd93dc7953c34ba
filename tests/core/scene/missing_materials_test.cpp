// An OBJ whose material library is missing (issue 11): Assimp invents a grey material for every
// `usemtl` it cannot find, which rendered the model all grey with no word. The loader now warns
// (one line naming the missing file) and leaves those components to the palette; the materials a
// present library defines keep their colours. On a cache hit as on an import.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "sf/base/paths.h"
#include "sf/scene/load_model.h"
#include "sf/style/palette.h"
#include "test_support.h"

using namespace sf;

namespace {

const char* kObj =
    "mtllib present.mtl\n"
    "mtllib missing.mtl\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nv 3 0 0\nv 3 1 0\n"
    "g wall\nusemtl red\nf 1 2 3\nf 1 3 4\n"
    "g door\nusemtl oak\nf 2 5 6\nf 2 6 3\n"
    "g window\nusemtl glass\nf 5 7 8\nf 5 8 6\n";

float chromaOf(const glm::vec3& rgb) {
  cv::Mat lab(1, 1, CV_32FC3, cv::Scalar(rgb.b, rgb.g, rgb.r));
  cv::cvtColor(lab, lab, cv::COLOR_BGR2Lab);
  const cv::Vec3f p = lab.at<cv::Vec3f>(0, 0);
  return std::hypot(p[1], p[2]);
}

void expectWarnedAndPaletteColoured(const scene::Scene& s) {
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("missing.mtl not found; using the palette"), std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("house.obj"), std::string::npos) << "the warning names the model: " << s.warnings[0];
  ASSERT_EQ(s.components.size(), 3u);
  const auto colours = style::componentColours(s, style::Style{}, {});
  for (std::size_t i = 0; i < s.components.size(); ++i) {
    const auto& c = s.components[i];
    if (c.materialName == "red") {
      EXPECT_TRUE(c.hasMaterialColour) << "present.mtl defines red";
      EXPECT_NEAR(colours[i].r, 0.9f, 1e-5);
    } else {
      EXPECT_FALSE(c.hasMaterialColour) << c.name << ": Assimp's invented grey is not the file's colour";
      EXPECT_GT(chromaOf(colours[i]), 2.f) << c.name << ": grey, not a palette colour";
    }
  }
  EXPECT_NE(colours[1], colours[2]) << "two families, two colours";
}

}  // namespace

TEST(MissingMaterials, OneWarningNamingTheLibraryAndPaletteColours) {
  const auto dir = test::freshDir("missing_mtl");
  test::writeFile("missing_mtl", "house.obj", kObj);
  test::writeFile("missing_mtl", "present.mtl", "newmtl red\nKd 0.9 0.1 0.1\n");
  scene::LoadOptions opt;
  opt.useCache = false;
  auto s = scene::loadModel(dir / "house.obj", opt);
  ASSERT_TRUE(s.ok()) << s.error().message;
  expectWarnedAndPaletteColoured(*s);

  // Through the scene cache: written by the first load, read by the second.
  if (cacheDir().empty()) GTEST_SKIP() << "the cache is off (STYLEFOCUS_CACHE=off)";
  opt.useCache = true;
  for (int k = 0; k < 2; ++k) {
    auto c = scene::loadModel(dir / "house.obj", opt);
    ASSERT_TRUE(c.ok()) << c.error().message;
    expectWarnedAndPaletteColoured(*c);
  }
}

TEST(MissingMaterials, APresentLibraryGivesNoWarning) {
  auto s = scene::loadModel(test::testData("coloured.obj"));
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_TRUE(s->warnings.empty());
}
