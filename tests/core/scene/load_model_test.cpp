#include "sf/scene/load_model.h"

#include <gtest/gtest.h>

#include "sf/scene/scene_cache.h"
#include "no_cache.h"
#include "test_support.h"

using namespace sf;
using sf::test::noCache;


TEST(LoadModel, KeepsGroupAndMaterialNamesAndColours) {
  auto s = scene::loadModel(test::testData("coloured.obj"), noCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->mesh.triangleCount(), 4u);
  ASSERT_EQ(s->components.size(), 2u);
  const scene::Component* wall = nullptr;
  const scene::Component* window = nullptr;
  for (const auto& c : s->components) {
    if (c.name == "wall_1") wall = &c;
    if (c.name == "window_1") window = &c;
  }
  ASSERT_TRUE(wall && window) << "group names must survive import";
  EXPECT_EQ(wall->materialName, "red_paint");
  EXPECT_TRUE(wall->hasMaterialColour);
  EXPECT_NEAR(wall->materialColour.r, 0.8f, 1e-5);
  EXPECT_NEAR(window->materialColour.b, 0.9f, 1e-5);
  // Every vertex carries its component, and every triangle's vertices agree.
  for (std::size_t t = 0; t < s->mesh.indices.size(); t += 3) {
    auto c = s->mesh.componentOfVertex[s->mesh.indices[t]];
    EXPECT_EQ(c, s->mesh.componentOfVertex[s->mesh.indices[t + 1]]);
    EXPECT_EQ(c, s->mesh.componentOfVertex[s->mesh.indices[t + 2]]);
  }
}

TEST(LoadModel, UpAxisOverrideRotatesZUpToYUp) {
  scene::LoadOptions o = noCache();
  o.upAxis = scene::UpAxis::Z;
  auto s = scene::loadModel(test::testData("coloured.obj"), o);
  ASSERT_TRUE(s.ok());
  // The file's z extent (0..1) becomes y; its y extent (0..1) becomes -z.
  EXPECT_NEAR(s->bounds.hi.y, 1.f, 1e-5);
  EXPECT_NEAR(s->bounds.lo.z, -1.f, 1e-5);
}

TEST(SceneCache, RoundTripsEveryArrayAndRejectsStaleKeys) {
  auto s = scene::loadModel(test::testData("coloured.obj"), noCache());
  ASSERT_TRUE(s.ok());
  auto file = test::outputDir() / "scene.sfscene";
  ASSERT_TRUE(scene::writeSceneCache(file, *s, 42).ok());
  auto back = scene::readSceneCache(file, 42);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->mesh.positions, s->mesh.positions);
  EXPECT_EQ(back->mesh.indices, s->mesh.indices);
  EXPECT_EQ(back->mesh.componentOfVertex, s->mesh.componentOfVertex);
  ASSERT_EQ(back->components.size(), s->components.size());
  for (std::size_t i = 0; i < s->components.size(); ++i) {
    EXPECT_EQ(back->components[i].name, s->components[i].name);
    EXPECT_EQ(back->components[i].materialColour, s->components[i].materialColour);
  }
  EXPECT_FALSE(scene::readSceneCache(file, 43).has_value()) << "a stale key must force a re-import";
}

TEST(LoadModel, ErrorsNameTheFile) {
  for (const char* bad : {"bad/missing_vertex.obj", "bad/no_geometry.obj", "bad/truncated.gltf", "nope.obj"}) {
    auto s = scene::loadModel(test::testData(bad), noCache());
    ASSERT_FALSE(s.ok()) << bad;
    EXPECT_NE(s.error().message.find(std::filesystem::path(bad).filename().string()), std::string::npos)
        << s.error().message;
  }
}

namespace {
class SharedFormats : public ::testing::TestWithParam<const char*> {};
}  // namespace

TEST_P(SharedFormats, ImportsTrianglesWithFiniteBounds) {
  SF_REQUIRE_SHARED_ASSET(path, GetParam());
  auto s = scene::loadModel(path, noCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_GT(s->mesh.triangleCount(), 100u);
  EXPECT_GT(s->diameter(), 0.f);
  EXPECT_FALSE(s->components.empty());
}

INSTANTIATE_TEST_SUITE_P(Formats, SharedFormats,
                         ::testing::Values("models/classic/cgal_armadillo.off",          // OFF
                                           "models/classic/stanford_dragon_vrip_res2.ply", // PLY
                                           "models/architecture/AC14-FZK-Haus.ifc",       // IFC
                                           "models/mechanical/dpix_clevis.dae",           // COLLADA
                                           "models/classic/npm_teapot.obj"),              // OBJ
                         [](const auto& param) {
                           std::string n = std::filesystem::path(param.param).extension().string().substr(1);
                           return n;
                         });

TEST(LoadModel, KeepsAuthoredLinePrimitives) {
  SF_REQUIRE_SHARED_ASSET(path, "models/architecture/dpix_fallingwater.dae");
  auto s = scene::loadModel(path, noCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_GT(s->lines.segmentCount(), 11000u) << "SketchUp's <lines> carry the model's authored edges";
  EXPECT_EQ(s->lines.componentOfSegment.size(), s->lines.segmentCount());
  EXPECT_EQ(s->sourceUp, scene::UpAxis::Z);
}
