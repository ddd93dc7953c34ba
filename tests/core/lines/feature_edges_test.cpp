#include <cmath>

#include <gtest/gtest.h>

#include "sf/lines/feature_edges.h"
#include "sf/scene/primitives.h"

namespace sf::lines {
namespace {

scene::Scene unitCube() {
  scene::Scene s;
  scene::addBox(s, glm::vec3(0.f), glm::vec3(1.f), "cube");
  scene::finalizeScene(s);
  return s;
}

TEST(FeatureEdges, UnitCubeYieldsExactlyTwelveCreasePaths) {
  const FeatureLines f = extractFeatureLines(unitCube());
  ASSERT_EQ(f.paths.pathCount(), 12u);
  for (std::size_t i = 0; i < 12; ++i) {
    EXPECT_EQ(f.paths.kinds[i], kCrease) << "path " << i;
    EXPECT_NEAR(f.paths.length3d[i], 1.f, 1e-5f);
  }
}

TEST(FeatureEdges, CubeWithSeamsSplitByNormalsStillHasNoBoundaries) {
  // 24 vertices, 4 per face (as flat-shaded exports give): welding must join the seams.
  scene::Scene s;
  scene::Component c;
  c.name = "cube";
  s.components.push_back(c);
  const glm::vec3 dirs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& n : dirs) {
    const glm::vec3 u = std::abs(n.x) > 0.5f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 w = glm::cross(n, u);
    const auto base = static_cast<std::uint32_t>(s.mesh.positions.size());
    for (glm::vec2 q : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
      s.mesh.positions.push_back(0.5f * (n + q.x * u + q.y * w) + glm::vec3(0.5f));
      s.mesh.normals.push_back(n);
      s.mesh.componentOfVertex.push_back(0);
    }
    for (std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) s.mesh.indices.push_back(base + k);
  }
  s.components[0].indexCount = static_cast<std::uint32_t>(s.mesh.indices.size());
  scene::finalizeScene(s);
  const FeatureLines f = extractFeatureLines(s);
  EXPECT_EQ(countPaths(f.paths, kBoundary), 0u);
  EXPECT_EQ(f.paths.pathCount(), 12u);
  EXPECT_EQ(f.stats.weldedVertices, 8u);
}

TEST(FeatureEdges, SubdividedFlatPlaneYieldsBoundaryPathsOnly) {
  scene::Scene s;
  scene::addGrid(s, glm::vec3(0.f), glm::vec3(4.f, 0.f, 3.f), 40, 30, "ground");
  scene::finalizeScene(s);
  const FeatureLines f = extractFeatureLines(s);
  // The four sides: the 90° corners end paths (maxTurnDeg < 90°); each side is one path of
  // 40 or 30 segments.
  ASSERT_EQ(f.paths.pathCount(), 4u);
  float total = 0.f;
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(f.paths.kinds[i], kBoundary);
    total += f.paths.length3d[i];
  }
  EXPECT_NEAR(total, 14.f, 1e-3f);
}

TEST(FeatureEdges, PlaneBoundaryIsOneClosedLoopWhenCornersMayBeTurned) {
  scene::Scene s;
  scene::addGrid(s, glm::vec3(0.f), glm::vec3(4.f, 0.f, 3.f), 8, 6, "ground");
  scene::finalizeScene(s);
  FeatureLineOptions opt;
  opt.chain.maxTurnDeg = 91.f;
  const FeatureLines f = extractFeatureLines(s, opt);
  ASSERT_EQ(f.paths.pathCount(), 1u);
  EXPECT_TRUE(f.paths.closed[0]);
}

TEST(FeatureEdges, CoincidentDuplicateGeometryCollapses) {
  scene::Scene s;
  scene::addBox(s, glm::vec3(0.f), glm::vec3(1.f), "a");
  scene::addBox(s, glm::vec3(0.f), glm::vec3(1.f), "a_copy");
  scene::finalizeScene(s);
  FeatureLineOptions opt;
  opt.componentBorders = false;
  opt.materialBorders = false;
  const FeatureLines f = extractFeatureLines(s, opt);
  EXPECT_EQ(f.stats.duplicateFaces, 12u);
  EXPECT_EQ(f.paths.pathCount(), 12u);
}

TEST(FeatureEdges, AuthoredEdgeOnACreaseCollapsesIntoIt) {
  scene::Scene s = unitCube();
  // Authored lines along the cube's four vertical edges (as SketchUp exports them).
  for (float x : {0.f, 1.f})
    for (float z : {0.f, 1.f}) {
      const auto base = static_cast<std::uint32_t>(s.lines.points.size());
      s.lines.points.push_back({x, 0.f, z});
      s.lines.points.push_back({x, 1.f, z});
      s.lines.segments.push_back(base);
      s.lines.segments.push_back(base + 1);
      s.lines.componentOfSegment.push_back(0);
    }
  // And one free-standing authored line (a guide in the file).
  s.lines.points.push_back({2.f, 0.f, 0.f});
  s.lines.points.push_back({3.f, 0.f, 0.f});
  s.lines.segments.push_back(8);
  s.lines.segments.push_back(9);
  s.lines.componentOfSegment.push_back(0);
  scene::finalizeScene(s);
  const FeatureLines f = extractFeatureLines(s);
  EXPECT_EQ(f.paths.pathCount(), 13u);
  EXPECT_EQ(countPaths(f.paths, kAuthored), 5u);
  EXPECT_EQ(countPaths(f.paths, kAuthored | kCrease) - countPaths(f.paths, kAuthored), 8u);
  std::size_t both = 0;
  for (std::uint8_t k : f.paths.kinds) both += (k == (kAuthored | kCrease)) ? 1 : 0;
  EXPECT_EQ(both, 4u);
}

TEST(FeatureEdges, CreaseAngleThresholdDecides) {
  // Two quads meeting at a 30° fold.
  scene::Scene s;
  scene::Component c;
  c.name = "fold";
  s.components.push_back(c);
  const float a = glm::radians(30.f);
  s.mesh.positions = {{0, 0, 0}, {0, 0, 1}, {-1, 0, 0}, {-1, 0, 1},
                      {std::cos(a), std::sin(a), 0}, {std::cos(a), std::sin(a), 1}};
  s.mesh.indices = {0, 1, 3, 0, 3, 2, 0, 4, 5, 0, 5, 1};
  s.mesh.componentOfVertex.assign(6, 0);
  s.components[0].indexCount = 12;
  scene::finalizeScene(s);
  FeatureLineOptions opt;
  opt.creaseAngleDeg = 25.f;
  EXPECT_EQ(countPaths(extractFeatureLines(s, opt).paths, kCrease), 1u);
  opt.creaseAngleDeg = 35.f;
  EXPECT_EQ(countPaths(extractFeatureLines(s, opt).paths, kCrease), 0u);
}

TEST(FeatureEdges, ComponentBordersOfACheckerboard) {
  scene::Scene s;
  scene::addGrid(s, glm::vec3(0.f), glm::vec3(2.f, 0.f, 2.f), 2, 2, "tile", /*componentPerCell=*/true);
  scene::finalizeScene(s);
  const FeatureLines f = extractFeatureLines(s);
  // The inner cross: two lines through the centre, broken where the components change.
  std::size_t borders = countPaths(f.paths, kComponentBorder);
  EXPECT_EQ(borders, 4u);
  EXPECT_EQ(countPaths(f.paths, kCrease), 0u);
}

// Mesh defects (FeatureLineOptions::dropMeshDefects): a one-vertex bump of a scan is not a
// feature; a ridge and a large pyramid are.
scene::Scene groundWithRaised(int cells, float size, float height, bool (*raised)(int i, int j, int cells)) {
  scene::Scene s;
  scene::addGrid(s, glm::vec3(0.f), glm::vec3(size, 0.f, size), cells, cells, "ground");
  const float cell = size / static_cast<float>(cells);
  for (glm::vec3& p : s.mesh.positions) {
    const int i = static_cast<int>(std::lround(p.x / cell)), j = static_cast<int>(std::lround(p.z / cell));
    if (raised(i, j, cells)) p.y = height * cell;
  }
  scene::finalizeScene(s);
  return s;
}
bool centre(int i, int j, int cells) { return i == cells / 2 && j == cells / 2; }
bool middleRow(int, int j, int cells) { return j == cells / 2; }

float lengthOf(const FeatureLines& f, std::uint8_t kind) {
  float total = 0.f;
  for (std::size_t p = 0; p < f.paths.pathCount(); ++p)
    if (f.paths.kinds[p] & kind) total += f.paths.length3d[p];
  return total;
}

TEST(FeatureEdges, AOneVertexBumpAtTheMeshResolutionIsNoCrease) {
  // 200 x 200 cells, the centre raised half a cell: the faces around it meet each other at more
  // than the default 35 degrees, creases; its link meets the flat ground at less. A cell is
  // 0.35 % of the diameter, its diagonal 0.5 %.
  const scene::Scene s = groundWithRaised(200, 100.f, 0.5f, centre);
  FeatureLineOptions keep;
  keep.dropMeshDefects = false;
  const FeatureLines raw = extractFeatureLines(s, keep);
  ASSERT_GT(countPaths(raw.paths, kCrease), 0u);  // what the bump looked like before
  const FeatureLines f = extractFeatureLines(s);
  EXPECT_EQ(countPaths(f.paths, kCrease), 0u);
  EXPECT_GT(f.stats.defectEdges, 0u);
  EXPECT_EQ(countPaths(f.paths, kBoundary), countPaths(raw.paths, kBoundary));
}

TEST(FeatureEdges, ARidgeAndALargePyramidKeepTheirCreases) {
  // The same height along a whole row: a crease of both sides at every vertex, kept.
  const scene::Scene ridge = groundWithRaised(200, 100.f, 0.5f, middleRow);
  FeatureLineOptions keep;
  keep.dropMeshDefects = false;
  const float ridgeRaw = lengthOf(extractFeatureLines(ridge, keep), kCrease);
  ASSERT_GT(ridgeRaw, 90.f);
  EXPECT_FLOAT_EQ(lengthOf(extractFeatureLines(ridge), kCrease), ridgeRaw);
  // The bump's shape at 4 x 4 cells: a pyramid a quarter of the model across, not a defect.
  const scene::Scene pyramid = groundWithRaised(4, 100.f, 0.5f, centre);
  const FeatureLines raw = extractFeatureLines(pyramid, keep);
  ASSERT_GT(countPaths(raw.paths, kCrease), 0u);
  EXPECT_EQ(countPaths(extractFeatureLines(pyramid).paths, kCrease), countPaths(raw.paths, kCrease));
}

// Two pieces of one wall meeting at a T-junction: the lower a 2 x 1 quad, the upper two 1 x 1
// quads on the lower's top edge, whose middle vertex the lower does not have. upright: the upper
// piece stands at 90 degrees on the lower's edge instead.
scene::Scene tJunction(bool twoComponents, bool upright) {
  scene::Scene s;
  for (const char* name : {"lower", "upper"}) {
    scene::Component c;
    c.name = name;
    s.components.push_back(c);
  }
  auto up = [&](float x, float h) { return upright ? glm::vec3(x, 1.f, h) : glm::vec3(x, 1.f + h, 0.f); };
  s.mesh.positions = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, up(1, 0), up(0, 1), up(1, 1), up(2, 1)};
  s.mesh.indices = {0, 1, 2, 0, 2, 3, 3, 4, 6, 3, 6, 5, 4, 2, 7, 4, 7, 6};
  s.mesh.componentOfVertex = {0, 0, 0, 0, 1, 1, 1, 1};
  s.components[0].indexCount = 6;
  s.components[1].firstIndex = 6;
  s.components[1].indexCount = twoComponents ? 12 : 0;
  if (!twoComponents) s.components[0].indexCount = 18;
  scene::finalizeScene(s);
  return s;
}

TEST(FeatureEdges, ACoplanarTJunctionIsACrackNotABoundary) {
  FeatureLineOptions keep;
  keep.dropMeshDefects = false;
  // Raw: the outline (8) and both sides of the junction (2 + 2).
  EXPECT_FLOAT_EQ(lengthOf(extractFeatureLines(tJunction(false, false), keep), kBoundary), 12.f);
  const FeatureLines f = extractFeatureLines(tJunction(false, false));
  EXPECT_FLOAT_EQ(lengthOf(f, kBoundary), 8.f);  // the outline only
  EXPECT_EQ(f.stats.defectEdges, 3u);
  // Between two components it is where one part meets another: kept.
  EXPECT_FLOAT_EQ(lengthOf(extractFeatureLines(tJunction(true, false)), kBoundary), 12.f);
  // Standing at 90 degrees, the surface does end there: kept.
  EXPECT_FLOAT_EQ(lengthOf(extractFeatureLines(tJunction(false, true)), kBoundary),
                  lengthOf(extractFeatureLines(tJunction(false, true), keep), kBoundary));
  EXPECT_EQ(extractFeatureLines(tJunction(false, true)).stats.defectEdges, 0u);
}

}  // namespace
}  // namespace sf::lines
