// The up axis and units of formats that state neither (OBJ, PLY, OFF, STL): synthetic models
// with a known answer written Z-up and Y-up in each format, and every shared model against the
// truth seen in its renders.
#include "sf/scene/up_axis_inference.h"

#include <fstream>
#include <functional>
#include <optional>

#include <gtest/gtest.h>

#include "sf/scene/load_model.h"
#include "sf/scene/scene_cache.h"
#include "no_cache.h"
#include "test_support.h"

using namespace sf;
using sf::test::noCache;

namespace {

// A closed triangle soup of axis-aligned boxes, outward-wound, in Y-up coordinates.
struct Soup {
  std::vector<glm::vec3> v;
  std::vector<std::uint32_t> f;

  void box(glm::vec3 lo, glm::vec3 hi) {
    const auto b = static_cast<std::uint32_t>(v.size());
    for (int i = 0; i < 8; ++i) v.emplace_back(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    // Each face as a quad (a, b, c, d) counter-clockwise seen from outside.
    const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (const auto& q : quads)
      for (int t : {0, 1, 2, 0, 2, 3}) f.push_back(b + static_cast<std::uint32_t>(q[t]));
  }
};

// A house: a wide thin ground slab with a walled box (no floor) on it.
Soup house() {
  Soup s;
  s.box({-5, 0, -4}, {5, 0.2f, 4});
  s.box({-3, 0.2f, -2.5f}, {3, 4.2f, 2.5f});
  return s;
}

// A robot arm: a base plate, a column, and an arm reaching out sideways at the top (an L).
Soup robotArm() {
  Soup s;
  s.box({-0.5f, 0, -0.5f}, {0.5f, 0.1f, 0.5f});
  s.box({-0.15f, 0.1f, -0.15f}, {0.15f, 1.6f, 0.15f});
  s.box({-0.15f, 1.6f, -0.125f}, {1.3f, 1.85f, 0.125f});
  return s;
}

// Y-up coordinates -> a file whose up axis is `up` (the inverse of the loader's rotation to Y-up).
glm::vec3 toFile(glm::vec3 p, scene::UpAxis up) {
  switch (up) {
    case scene::UpAxis::Y: return p;
    case scene::UpAxis::Z: return {p.x, -p.z, p.y};
    case scene::UpAxis::X: return {p.y, -p.x, p.z};
    case scene::UpAxis::NegY: return {p.x, -p.y, -p.z};
    case scene::UpAxis::NegZ: return {p.x, p.z, -p.y};
    case scene::UpAxis::NegX: return {-p.y, p.x, p.z};
  }
  return p;
}

std::filesystem::path writeModel(const Soup& s, scene::UpAxis up, const std::string& name) {
  const auto path = test::outputDir() / "up" / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream o(path, std::ios::binary);
  std::vector<glm::vec3> v;
  for (const auto& p : s.v) v.push_back(toFile(p, up));
  const std::string ext = path.extension().string();
  if (ext == ".obj") {
    o << "# a test model\n";
    for (const auto& p : v) o << "v " << p.x << " " << p.y << " " << p.z << "\n";
    for (std::size_t t = 0; t < s.f.size(); t += 3) o << "f " << s.f[t] + 1 << " " << s.f[t + 1] + 1 << " " << s.f[t + 2] + 1 << "\n";
  } else if (ext == ".ply") {
    o << "ply\nformat ascii 1.0\nelement vertex " << v.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << s.f.size() / 3
      << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& p : v) o << p.x << " " << p.y << " " << p.z << "\n";
    for (std::size_t t = 0; t < s.f.size(); t += 3) o << "3 " << s.f[t] << " " << s.f[t + 1] << " " << s.f[t + 2] << "\n";
  } else {  // binary STL, as CAD and slicers write it
    char header[80] = "binary STL test model";
    o.write(header, sizeof header);
    const auto n = static_cast<std::uint32_t>(s.f.size() / 3);
    o.write(reinterpret_cast<const char*>(&n), 4);
    for (std::size_t t = 0; t < s.f.size(); t += 3) {
      const glm::vec3 a = v[s.f[t]], b = v[s.f[t + 1]], c = v[s.f[t + 2]];
      const glm::vec3 nrm = glm::normalize(glm::cross(b - a, c - a));
      for (const glm::vec3& p : {nrm, a, b, c}) o.write(reinterpret_cast<const char*>(&p), 12);
      const std::uint16_t attr = 0;
      o.write(reinterpret_cast<const char*>(&attr), 2);
    }
  }
  return path;
}

struct Case {
  const char* name;
  std::function<Soup()> model;
  const char* ext;
  scene::UpAxis up;
};

class SyntheticUp : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(SyntheticUp, InfersTheAxisItWasWrittenWith) {
  const Case& c = GetParam();
  const auto path = writeModel(c.model(), c.up, std::string(c.name) + c.ext);
  auto s = scene::loadModel(path, noCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(scene::upAxisName(s->sourceUp), std::string(scene::upAxisName(c.up))) << s->upReason;
  // Whatever the file's axis, the loaded model stands on +Y: its base plate at the bottom.
  const auto want = c.model();
  scene::Bounds wb;
  for (const auto& p : want.v) wb.extend(p);
  EXPECT_NEAR(s->bounds.lo.y, wb.lo.y, 1e-4f);
  EXPECT_NEAR(s->bounds.hi.y, wb.hi.y, 1e-4f);
  // The note on stderr appears exactly when the inference departed from the format's convention.
  const bool convention = c.up == scene::upConvention(c.ext, "").up;
  EXPECT_EQ(scene::upAxisNote(*s).empty(), convention) << scene::upAxisNote(*s);
  EXPECT_EQ(s->upSource, convention ? scene::UpSource::Convention : scene::UpSource::Inferred);
}

INSTANTIATE_TEST_SUITE_P(
    Formats, SyntheticUp,
    ::testing::Values(Case{"house_z", house, ".obj", scene::UpAxis::Z}, Case{"house_y", house, ".obj", scene::UpAxis::Y},
                      Case{"house_z", house, ".ply", scene::UpAxis::Z}, Case{"house_y", house, ".ply", scene::UpAxis::Y},
                      Case{"house_z", house, ".stl", scene::UpAxis::Z}, Case{"house_y", house, ".stl", scene::UpAxis::Y},
                      Case{"arm_z", robotArm, ".obj", scene::UpAxis::Z}, Case{"arm_y", robotArm, ".obj", scene::UpAxis::Y},
                      Case{"arm_z", robotArm, ".ply", scene::UpAxis::Z}, Case{"arm_y", robotArm, ".ply", scene::UpAxis::Y},
                      Case{"arm_z", robotArm, ".stl", scene::UpAxis::Z}, Case{"arm_y", robotArm, ".stl", scene::UpAxis::Y},
                      Case{"house_x", house, ".obj", scene::UpAxis::X},
                      Case{"house_upside_down", house, ".obj", scene::UpAxis::NegY},
                      Case{"arm_upside_down_z", robotArm, ".stl", scene::UpAxis::NegZ}),
    [](const auto& p) {
      return std::string(p.param.name) + "_" + std::string(p.param.ext).substr(1);
    });

TEST(UpAxisInference, AnOverrideIsKeptAndTheStatedAxisIsNotInferred) {
  const auto path = writeModel(house(), scene::UpAxis::Z, "override.obj");
  scene::LoadOptions o = noCache();
  o.upAxis = scene::UpAxis::Y;
  auto s = scene::loadModel(path, o);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->sourceUp, scene::UpAxis::Y);
  EXPECT_EQ(s->upSource, scene::UpSource::Override);
  EXPECT_TRUE(scene::upAxisNote(*s).empty());
}

TEST(UpAxisInference, UnclearGeometryKeepsTheConvention) {
  // A cube says nothing: every axis looks the same.
  Soup cube;
  cube.box({0, 0, 0}, {1, 1, 1});
  scene::Mesh m;
  m.positions = cube.v;
  m.indices = cube.f;
  for (const auto& conv : {scene::UpConvention{scene::UpAxis::Y, "OBJ's"}, scene::UpConvention{scene::UpAxis::Z, "STL's"}}) {
    const auto r = scene::inferUpAxis(m, conv);
    EXPECT_EQ(r.up, conv.up);
    EXPECT_FALSE(r.fromGeometry);
    EXPECT_NE(r.reason.find("unclear"), std::string::npos) << r.reason;
  }
}

TEST(UpAxisInference, ExporterCommentsSetTheConvention) {
  EXPECT_EQ(scene::upConvention(".obj", "# Blender v2.79 (sub 0) OBJ File").up, scene::UpAxis::Y);
  EXPECT_EQ(scene::upConvention(".obj", "# FreeCAD v0.20 OBJ export").up, scene::UpAxis::Z);
  EXPECT_EQ(scene::upConvention(".OBJ", "").up, scene::UpAxis::Y);
  EXPECT_EQ(scene::upConvention(".stl", "solid part").up, scene::UpAxis::Z);
  EXPECT_EQ(scene::upConvention(".ply", "ply").up, scene::UpAxis::Y);
}

TEST(UnitsGuess, FromTheSizeOrTheFormat) {
  auto bounds = [](float size) {
    scene::Bounds b;
    b.extend(glm::vec3(0.f));
    b.extend(glm::vec3(size, size / 2, size / 3));
    return b;
  };
  auto mm = scene::guessUnits(bounds(2170), ".obj");  // the KUKA KR16, 2.17 m in millimetres
  EXPECT_EQ(mm.source, scene::UnitsSource::Guessed);
  EXPECT_EQ(scene::unitName(mm.metresPerUnit), "millimetres");
  EXPECT_NE(mm.reason.find("guess"), std::string::npos) << "a guess says it is one: " << mm.reason;
  EXPECT_EQ(scene::unitName(scene::guessUnits(bounds(12), ".obj").metresPerUnit), "metres");
  EXPECT_EQ(scene::guessUnits(bounds(300), ".ply").source, scene::UnitsSource::Unknown);
  EXPECT_EQ(scene::unitName(scene::guessUnits(bounds(40), ".stl").metresPerUnit), "millimetres")
      << "STL is millimetres by convention";
}

TEST(UpAxisInference, InfoSaysWhatWasInferredAndHowToOverride) {
  const auto path = writeModel(robotArm(), scene::UpAxis::Z, "info_arm.obj");
  auto s = scene::loadModel(path, noCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  const std::string info = scene::describeScene(*s, false);
  EXPECT_NE(info.find("up axis:     +Z (inferred: "), std::string::npos) << info;
  EXPECT_NE(info.find("override with --up y"), std::string::npos) << info;
  EXPECT_NE(info.find("units:       metres (inferred, a guess"), std::string::npos) << info;
}

// Every shared model against the truth. How the truth was found: each model was rendered with
// `stylefocus render MODEL -o x.png --size 400x300` (and with `--up` set otherwise where in
// doubt) and looked at: the temples, the city, the house and the stair stand on their floors and
// platforms, the ship floats on its keel, the KUKA robot stands on its base plate with the arm
// out level, the bunny, dragon and armadillo stand on their feet and the teapot on its foot.
// The fandisk, a CAD part with no authored up, rests on its one large flat face at -Y (59 % of
// the footprint; with OFF's +Y it stands on the fan's edges). COLLADA and IFC state their axis
// and keep it (nullopt below): they are not inferred.
TEST(UpAxisInference, EverySharedModelStandsUpright) {
  struct Truth {
    const char* model;
    std::optional<scene::UpAxis> up;
  };
  const Truth truth[] = {
      {"models/architecture/0ad_hellenes_temple_epic.obj", scene::UpAxis::Y},
      {"models/architecture/0ad_napata_city_247k.obj", scene::UpAxis::Y},
      {"models/architecture/0ad_romans_temple_mars.obj", scene::UpAxis::Y},
      {"models/architecture/0ad_seleucids_wonder.obj", scene::UpAxis::Y},
      {"models/architecture/AC14-FZK-Haus_named.obj", scene::UpAxis::Y},
      {"models/architecture/sh3d_spiralStaircase.obj", scene::UpAxis::Y},
      {"models/architecture/AC14-FZK-Haus.ifc", std::nullopt},
      {"models/architecture/dpix_fallingwater.dae", std::nullopt},
      {"models/architecture/dpix_stepbox.dae", std::nullopt},
      {"models/mechanical/kuka_kr16_links.obj", scene::UpAxis::Z},
      {"models/mechanical/fg_CG-57_cruiser_named.obj", scene::UpAxis::Y},
      {"models/mechanical/cgal_fandisk.off", scene::UpAxis::NegY},
      {"models/mechanical/dpix_clevis.dae", std::nullopt},
      {"models/classic/npm_teapot.obj", scene::UpAxis::Y},
      {"models/classic/npm_bunny.obj", scene::UpAxis::Y},
      {"models/classic/cgal_armadillo.off", scene::UpAxis::Y},
      {"models/classic/stanford_dragon_vrip_res2.ply", scene::UpAxis::Y},
  };
  SF_REQUIRE_SHARED_ASSET(dir, "models");
  std::size_t listed = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) ++listed;
  EXPECT_EQ(listed, std::size(truth)) << "a shared model without a row in the truth table";
  for (const Truth& t : truth) {
    SCOPED_TRACE(t.model);
    const auto path = test::sharedAsset(t.model);
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    auto s = scene::loadModel(path);
    ASSERT_TRUE(s.ok()) << s.error().message;
    if (!t.up) {
      EXPECT_EQ(s->upSource, scene::UpSource::File) << "a stated axis is kept, not inferred";
      continue;
    }
    EXPECT_NE(s->upSource, scene::UpSource::File);
    EXPECT_EQ(std::string(scene::upAxisName(s->sourceUp)), scene::upAxisName(*t.up)) << s->upReason;
  }
}

TEST(UpAxisInference, TheDecisionSurvivesTheCache) {
  const auto path = writeModel(robotArm(), scene::UpAxis::Z, "cached_arm.stl");
  auto s = scene::loadModel(path, noCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  const std::string record = scene::serializeScene(*s, 7);
  auto back = scene::deserializeScene(record, 7);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->sourceUp, s->sourceUp);
  EXPECT_EQ(back->upSource, s->upSource);
  EXPECT_EQ(back->upReason, s->upReason);
  EXPECT_EQ(back->unitsSource, s->unitsSource);
  EXPECT_EQ(back->unitsReason, s->unitsReason);
  EXPECT_EQ(back->unitScale, s->unitScale);
}
