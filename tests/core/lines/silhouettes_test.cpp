#include <cmath>

#include <gtest/gtest.h>

#include "sf/lines/silhouettes.h"
#include "sf/scene/primitives.h"

namespace sf::lines {
namespace {

// An open cylinder around the y axis: `segments` facets, `rings` rows of quads, height 2.
scene::Scene cylinder(int segments, int rings) {
  scene::Scene s;
  scene::Component c;
  c.name = "cylinder";
  s.components.push_back(c);
  for (int j = 0; j <= rings; ++j)
    for (int i = 0; i < segments; ++i) {
      const float a = 2.f * 3.14159265f * static_cast<float>(i) / static_cast<float>(segments);
      s.mesh.positions.emplace_back(std::cos(a), -1.f + 2.f * static_cast<float>(j) / static_cast<float>(rings), std::sin(a));
      s.mesh.componentOfVertex.push_back(0);
    }
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * segments + (i % segments)); };
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i)
      for (std::uint32_t v : {at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i + 1, j)})
        s.mesh.indices.push_back(v);
  s.components[0].indexCount = static_cast<std::uint32_t>(s.mesh.indices.size());
  scene::finalizeScene(s);
  return s;
}

TEST(Silhouettes, CylinderSeenFromTheSideHasTwoVerticalSilhouettePaths) {
  const FeatureLines f = extractFeatureLines(cylinder(48, 4));
  ASSERT_EQ(countPaths(f.paths, kCrease), 0u);  // facets are 7.5° apart
  const SilhouetteLines sil = findSilhouettes(f, glm::vec3(0.f, 0.f, 10.f));
  ASSERT_EQ(sil.paths.pathCount(), 2u);
  for (std::size_t p = 0; p < 2; ++p) {
    EXPECT_EQ(sil.paths.kinds[p], kSilhouette);
    EXPECT_NEAR(sil.paths.length3d[p], 2.f, 1e-4f);
    for (const glm::vec3& q : sil.paths.pathPoints(p)) EXPECT_GT(std::abs(q.x), 0.95f);
  }
}

TEST(Silhouettes, MoveWithTheEye) {
  const FeatureLines f = extractFeatureLines(cylinder(48, 4));
  const SilhouetteLines sil = findSilhouettes(f, glm::vec3(10.f, 0.f, 0.f));
  ASSERT_EQ(sil.paths.pathCount(), 2u);
  for (std::size_t p = 0; p < 2; ++p)
    for (const glm::vec3& q : sil.paths.pathPoints(p)) EXPECT_GT(std::abs(q.z), 0.95f);
}

TEST(Silhouettes, CubeOutlineMarksStaticPathsInsteadOfDuplicatingThem) {
  scene::Scene s;
  scene::addBox(s, glm::vec3(0.f), glm::vec3(1.f), "cube");
  scene::finalizeScene(s);
  const FeatureLines f = extractFeatureLines(s);
  const SilhouetteLines sil = findSilhouettes(f, glm::vec3(0.5f, 0.5f, 10.f));
  EXPECT_EQ(sil.paths.pathCount(), 0u);
  std::size_t marked = 0;
  for (std::size_t p = 0; p < f.paths.pathCount(); ++p) {
    if (!sil.staticOnSilhouette[p]) continue;
    ++marked;
    for (const glm::vec3& q : f.paths.pathPoints(p)) EXPECT_FLOAT_EQ(q.z, 1.f);  // the front face's rim
  }
  EXPECT_EQ(marked, 4u);
}

TEST(Silhouettes, InconsistentWindingIsNotASilhouette) {
  // A flat grid whose every other triangle is wound the other way: no silhouettes from above.
  scene::Scene s;
  scene::addGrid(s, glm::vec3(0.f), glm::vec3(2.f, 0.f, 2.f), 6, 6, "ground");
  for (std::size_t t = 0; t < s.mesh.triangleCount(); t += 2) std::swap(s.mesh.indices[3 * t + 1], s.mesh.indices[3 * t + 2]);
  scene::finalizeScene(s);
  const FeatureLines f = extractFeatureLines(s);
  EXPECT_EQ(countPaths(f.paths, kCrease), 0u);
  EXPECT_EQ(findSilhouettes(f, glm::vec3(1.f, 5.f, 1.f)).paths.pathCount(), 0u);
}

}  // namespace
}  // namespace sf::lines
