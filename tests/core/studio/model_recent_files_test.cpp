// The studio's recent files across launches: newest first, no duplicates, at most kMax, written
// so that the next launch reads them; a damaged file is a clear error, never a crash.
#include "sf/studio/recent_files.h"

#include <fstream>

#include <gtest/gtest.h>

#include "test_support.h"

namespace sf::studio {
namespace {

namespace fs = std::filesystem;

fs::path touch(const fs::path& p) {
  std::ofstream(p) << "x";
  return p;
}

}  // namespace

TEST(RecentFiles, TheNextLaunchReadsThemNewestFirstWithoutDuplicates) {
  const fs::path d = test::freshDir("recent_files_order");
  const fs::path a = touch(d / "a.obj"), b = touch(d / "b.json"), c = touch(d / "c.jpg");
  {
    RecentFiles r(d / "state" / "recent.json");  // the folder is made by the first add
    ASSERT_TRUE(r.load().ok());
    EXPECT_TRUE(r.entries().empty());
    for (const auto& p : {a, b, c, a}) ASSERT_TRUE(r.add(p).ok());
  }
  RecentFiles next(d / "state" / "recent.json");
  ASSERT_TRUE(next.load().ok());
  EXPECT_EQ(next.entries(), (std::vector<fs::path>{a, c, b}));
}

TEST(RecentFiles, PathsAreKeptAbsoluteAndAtMostTheLimit) {
  const fs::path d = test::freshDir("recent_files_limit");
  RecentFiles r(d / "recent.json");
  for (std::size_t i = 0; i < RecentFiles::kMax + 3; ++i) ASSERT_TRUE(r.add(d / ("m" + std::to_string(i) + ".obj")).ok());
  ASSERT_EQ(r.entries().size(), RecentFiles::kMax);
  EXPECT_EQ(r.entries().front(), d / ("m" + std::to_string(RecentFiles::kMax + 2) + ".obj"));
  // A relative path is stored as the file it names, and found again when added by its full path.
  const fs::path cwd = fs::current_path();
  fs::current_path(d);
  ASSERT_TRUE(r.add("m5.obj").ok());
  fs::current_path(cwd);
  EXPECT_EQ(r.entries().front(), d / "m5.obj");
  ASSERT_TRUE(r.add(d / "sub" / ".." / "m5.obj").ok());
  EXPECT_EQ(std::count(r.entries().begin(), r.entries().end(), d / "m5.obj"), 1);
  RecentFiles again(d / "recent.json");
  ASSERT_TRUE(again.load().ok());
  EXPECT_EQ(again.entries(), r.entries());
}

TEST(RecentFiles, TheMenuOffersOnlyFilesThatStillExist) {
  const fs::path d = test::freshDir("recent_files_existing");
  const fs::path a = touch(d / "a.obj"), b = touch(d / "b.obj");
  RecentFiles r(d / "recent.json");
  ASSERT_TRUE(r.add(a).ok());
  ASSERT_TRUE(r.add(b).ok());
  fs::remove(a);
  EXPECT_EQ(r.existing(), std::vector<fs::path>{b});
  EXPECT_EQ(r.entries().size(), 2u);  // kept: it may come back (a drive mounted again)
}

TEST(RecentFiles, ADamagedFileIsAnErrorNamingItAndTheListStartsEmpty) {
  const fs::path d = test::freshDir("recent_files_damaged");
  const fs::path f = d / "recent.json";
  for (const std::string text : {"{\"recent\": [\"/a.obj\",\n", "[1, 2]", "{\"recent\": [3]}", "{\"recent\": [\"rel.obj\"]}"}) {
    RecentFiles r(f);
    ASSERT_TRUE(r.add(d / "x.obj").ok());  // a list held, then the file damaged under it
    std::ofstream(f, std::ios::trunc) << text;
    const Status st = r.load();
    ASSERT_FALSE(st.ok()) << text;
    EXPECT_NE(st.error().message.find(f.string()), std::string::npos) << st.error().message;
    EXPECT_TRUE(r.entries().empty()) << text;
  }
  // The next add replaces it with a good list.
  RecentFiles r(f);
  EXPECT_FALSE(r.load().ok());
  ASSERT_TRUE(r.add(touch(d / "y.obj")).ok());
  RecentFiles again(f);
  ASSERT_TRUE(again.load().ok());
  EXPECT_EQ(again.entries(), std::vector<fs::path>{d / "y.obj"});
}

}  // namespace sf::studio
