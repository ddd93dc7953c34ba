#include <fstream>

#include <gtest/gtest.h>

#include "sf/lines/line_cache.h"
#include "sf/lines/silhouettes.h"
#include "sf/scene/primitives.h"
#include "test_support.h"

namespace sf::lines {
namespace {

scene::Scene houseLike() {
  scene::Scene s;
  scene::addBox(s, glm::vec3(0.f), glm::vec3(2.f, 1.f, 1.f), "body");
  scene::addBox(s, glm::vec3(0.5f, 1.f, 0.2f), glm::vec3(1.f, 1.6f, 0.6f), "chimney");
  scene::addGrid(s, glm::vec3(-2.f, 0.f, -2.f), glm::vec3(4.f, 0.f, 3.f), 6, 5, "ground");
  scene::finalizeScene(s);
  return s;
}

TEST(LineCache, RoundTripKeepsEveryArray) {
  const scene::Scene s = houseLike();
  const FeatureLines f = extractFeatureLines(s);
  const auto key = lineCacheKey(s, {});
  const auto file = lineCachePath(sf::test::outputDir() / "line_cache", key);
  ASSERT_TRUE(saveLineCache(file, f, key).ok());
  auto back = loadLineCache(file, key);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->paths.points, f.paths.points);
  EXPECT_EQ(back->paths.pointStart, f.paths.pointStart);
  EXPECT_EQ(back->paths.kinds, f.paths.kinds);
  EXPECT_EQ(back->paths.length3d, f.paths.length3d);
  EXPECT_EQ(back->silhouette.facePlanes, f.silhouette.facePlanes);
  ASSERT_EQ(back->silhouette.edges.size(), f.silhouette.edges.size());
  const glm::vec3 eye(5.f, 3.f, 7.f);
  EXPECT_EQ(findSilhouettes(*back, eye).staticOnSilhouette, findSilhouettes(f, eye).staticOnSilhouette);
}

TEST(LineCache, KeyChangesWithMeshAndOptions) {
  scene::Scene s = houseLike();
  const auto key = lineCacheKey(s, {});
  FeatureLineOptions opt;
  opt.creaseAngleDeg = 20.f;
  EXPECT_NE(lineCacheKey(s, opt), key);
  s.mesh.positions[3].x += 1e-3f;
  EXPECT_NE(lineCacheKey(s, {}), key);
}

TEST(LineCache, RefusesAnotherKeyAndTruncatedFiles) {
  const scene::Scene s = houseLike();
  const FeatureLines f = extractFeatureLines(s);
  const auto key = lineCacheKey(s, {});
  const auto file = sf::test::outputDir() / "line_cache" / "refuse.sflc";
  ASSERT_TRUE(saveLineCache(file, f, key).ok());
  EXPECT_FALSE(loadLineCache(file, key + 1).ok());
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  auto r = loadLineCache(file, key);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("truncated"), std::string::npos) << r.error().message;
}

TEST(LineCache, CachedExtractionLoadsTheSecondTime) {
  const scene::Scene s = houseLike();
  const auto dir = sf::test::outputDir() / "line_cache_dir";
  std::filesystem::remove_all(dir);
  bool fromCache = true;
  const FeatureLines a = extractFeatureLinesCached(s, {}, dir, &fromCache);
  EXPECT_FALSE(fromCache);
  const FeatureLines b = extractFeatureLinesCached(s, {}, dir, &fromCache);
  EXPECT_TRUE(fromCache);
  EXPECT_EQ(a.paths.points, b.paths.points);
}

}  // namespace
}  // namespace sf::lines

namespace sf::lines {
namespace {

TEST(LineCache, ATamperedEntryIsRefusedAndRebuilt) {
  const scene::Scene s = houseLike();
  const FeatureLines f = extractFeatureLines(s);
  const auto key = lineCacheKey(s, {});
  const auto dir = sf::test::outputDir() / "line_cache_tamper";
  const auto file = lineCachePath(dir, key);
  ASSERT_TRUE(saveLineCache(file, f, key).ok());
  {
    std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
    io.seekp(static_cast<std::streamoff>(std::filesystem::file_size(file) / 2));
    io.put('\x5a');
  }
  auto r = loadLineCache(file, key);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("checksum"), std::string::npos) << r.error().message;
  bool fromCache = true;
  const FeatureLines again = extractFeatureLinesCached(s, {}, dir, &fromCache);
  EXPECT_FALSE(fromCache);
  EXPECT_EQ(again.paths.points.size(), f.paths.points.size());
  EXPECT_TRUE(loadLineCache(file, key).ok()) << "the bad entry is replaced by a rebuilt one";
}

}  // namespace
}  // namespace sf::lines
