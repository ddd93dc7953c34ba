// The isolated import turns what would kill or hang the caller (a crash, an endless loop, a
// runaway allocation inside the importer) into one Error, and otherwise returns the same scene
// as the in-process import.
#include "sf/scene/import_isolated.h"

#include <chrono>
#include <csignal>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "sf/base/input_file.h"
#include "sf/scene/load_model.h"
#include "test_support.h"

using namespace sf;

namespace {
scene::LoadOptions isolated() {
  scene::LoadOptions o;
  o.useCache = false;
  o.isolate = true;
  return o;
}
struct HookGuard {
  ~HookGuard() { scene::setIsolatedImportHookForTesting({}); }
};
}  // namespace

TEST(ImportIsolated, MatchesTheInProcessImport) {
  auto a = scene::loadModel(test::testData("coloured.obj"), isolated());
  scene::LoadOptions here = isolated();
  here.isolate = false;
  auto b = scene::loadModel(test::testData("coloured.obj"), here);
  ASSERT_TRUE(a.ok()) << a.error().message;
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(a->mesh.positions, b->mesh.positions);
  EXPECT_EQ(a->mesh.indices, b->mesh.indices);
  ASSERT_EQ(a->components.size(), b->components.size());
  EXPECT_EQ(a->components[0].name, b->components[0].name);
  EXPECT_EQ(a->sourcePath, b->sourcePath);
}

TEST(ImportIsolated, ACrashInTheChildBecomesAnError) {
  HookGuard g;
  scene::setIsolatedImportHookForTesting([] { std::raise(SIGSEGV); });
  auto s = scene::loadModel(test::testData("coloured.obj"), isolated());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("coloured.obj: the importer crashed (signal 11"), std::string::npos) << s.error().message;
}

TEST(ImportIsolated, AHangIsKilledAfterTheTimeLimit) {
  HookGuard g;
  scene::setIsolatedImportHookForTesting([] { std::this_thread::sleep_for(std::chrono::seconds(30)); });
  scene::LoadOptions o = isolated();
  o.importTimeoutSeconds = 1;
  const auto t0 = std::chrono::steady_clock::now();
  auto s = scene::loadModel(test::testData("coloured.obj"), o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("did not finish within 1 s"), std::string::npos) << s.error().message;
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
}

TEST(ImportIsolated, ARunawayAllocationBecomesAnOutOfMemoryError) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "under AddressSanitizer an allocation past the limit aborts the child (ASan's own "
                  "out-of-memory report) instead of throwing std::bad_alloc; the normal build tests this";
#endif
  HookGuard g;
  InputLimits saved = inputLimits();
  InputLimits small = saved;
  small.memoryLimitBytes = std::uint64_t{64} << 20;
  setInputLimits(small);
  scene::setIsolatedImportHookForTesting([] {
    std::vector<char> v(std::size_t{64} << 30, 1);  // over RLIMIT_AS
    (void)v;
  });
  auto s = scene::loadModel(test::testData("coloured.obj"), isolated());
  setInputLimits(saved);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("ran out of memory (limit 67 MB)"), std::string::npos) << s.error().message;
}
