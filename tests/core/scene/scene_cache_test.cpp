// The scene cache is keyed on content (an edit in place that keeps size and modification time
// is re-imported) and validates what it reads (a damaged or tampered entry is discarded and
// rebuilt, never handed to the renderer).
#include "sf/scene/scene_cache.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "sf/base/paths.h"
#include "sf/scene/load_model.h"
#include "test_support.h"

using namespace sf;

namespace {

std::filesystem::path writeFile(const std::string& name, const std::string& content) {
  return test::writeFile("scene_cache", name, content);
}

std::string readAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

scene::LoadOptions cached() {
  scene::LoadOptions o;
  o.isolate = false;
  return o;
}

}  // namespace

TEST(SceneCache, ATamperedEntryIsDiscardedAndRebuilt) {
  if (cacheDir().empty()) GTEST_SKIP() << "the cache is off (STYLEFOCUS_CACHE=off)";
  // A unique model so that no other test shares its cache entry.
  auto model = writeFile("tamper.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 7\ng a\nf 1 2 3\ng b\nf 1 2 4\n");
  auto entry = scene::sceneCachePath(model, cached());
  ASSERT_TRUE(entry.ok()) << entry.error().message;
  std::filesystem::remove(*entry);
  auto first = scene::loadModel(model, cached());
  ASSERT_TRUE(first.ok()) << first.error().message;
  ASSERT_TRUE(std::filesystem::exists(*entry));
  // Overwrite the last component's index count (the payload's tail: ... firstIndex, indexCount,
  // texture count (8), bounds (24), up (4), scale (4)).
  std::string bytes = readAll(*entry);
  const std::size_t at = bytes.size() - 8 - 24 - 4 - 4 - 4;
  bytes[at] = '\x7f';
  std::ofstream(*entry, std::ios::binary | std::ios::trunc) << bytes;
  EXPECT_FALSE(scene::readSceneCache(*entry, 0).has_value());
  std::ofstream(*entry, std::ios::binary | std::ios::trunc) << bytes;
  auto again = scene::loadModel(model, cached());
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->components.back().indexCount, 3u);
  EXPECT_EQ(again->mesh.indices, first->mesh.indices);
  EXPECT_NE(readAll(*entry), bytes) << "the bad entry is replaced by a rebuilt one";
}

TEST(SceneCache, RangesAreValidatedEvenWithAMatchingChecksum) {
  auto s = scene::loadModel(test::testData("coloured.obj"), [] { auto o = cached(); o.useCache = false; return o; }());
  ASSERT_TRUE(s.ok());
  scene::Scene bad = *s;
  bad.components[0].firstIndex = 1u << 30;
  auto r = scene::deserializeScene(scene::serializeScene(bad, 5), 5);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("index range"), std::string::npos) << r.error().message;
  bad = *s;
  bad.mesh.indices[1] = 1000;
  EXPECT_FALSE(scene::deserializeScene(scene::serializeScene(bad, 5), 5).ok());
  bad = *s;
  bad.mesh.normals.pop_back();
  EXPECT_FALSE(scene::deserializeScene(scene::serializeScene(bad, 5), 5).ok());
  EXPECT_TRUE(scene::deserializeScene(scene::serializeScene(*s, 5), 5).ok());
}

TEST(SceneCache, AFileEditedInPlaceWithItsTimeKeptIsReimported) {
  if (cacheDir().empty()) GTEST_SKIP() << "the cache is off (STYLEFOCUS_CACHE=off)";
  auto model = writeFile("edited.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  auto a = scene::loadModel(model, cached());
  ASSERT_TRUE(a.ok()) << a.error().message;
  const auto when = std::filesystem::last_write_time(model);
  const auto size = std::filesystem::file_size(model);
  writeFile("edited.obj", "v 0 0 0\nv 5 0 0\nv 0 1 0\nf 1 2 3\n");  // same size
  std::filesystem::last_write_time(model, when);
  ASSERT_EQ(std::filesystem::file_size(model), size);
  auto b = scene::loadModel(model, cached());
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_FLOAT_EQ(b->bounds.hi.x, 5.f) << "a stale cached scene was returned";
}

TEST(SceneCache, AnEditedTextureOrMtlChangesTheKey) {
  if (cacheDir().empty()) GTEST_SKIP() << "the cache is off (STYLEFOCUS_CACHE=off)";
  writeFile("keyed.mtl", "newmtl m\nKd 1 0 0\n");
  auto model = writeFile("keyed.obj", "mtllib keyed.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n");
  auto k1 = scene::sceneCachePath(model, cached());
  writeFile("keyed.mtl", "newmtl m\nKd 0 1 0\n");
  auto k2 = scene::sceneCachePath(model, cached());
  ASSERT_TRUE(k1.ok() && k2.ok());
  EXPECT_NE(*k1, *k2);
}
