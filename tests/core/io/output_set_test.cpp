// OutputSet: every output of a run is checked before the work and committed all or none.
#include <fstream>

#include <gtest/gtest.h>

#include "sf/io/output_set.h"
#include "test_support.h"

namespace fs = std::filesystem;
using sf::io::OutputSet;

namespace {

fs::path freshDir(const std::string& name) { return sf::test::freshDir(name); }

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeAll(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

std::vector<std::string> listing(const fs::path& d) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(d)) names.push_back(fs::relative(e.path(), d).string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST(OutputSet, RefusesTwoOutputsNamingOneFile) {
  const fs::path d = freshDir("clash");
  OutputSet out;
  ASSERT_TRUE(out.declare("-o", d / "a.png", {".png"}).ok());
  auto st = out.declare("--emphasis-out", d / "sub" / ".." / "a.png", {".png"});
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("names the same file as -o"), std::string::npos) << st.error().message;
}

TEST(OutputSet, ChecksExtensionsIgnoringCase) {
  const fs::path d = freshDir("ext");
  OutputSet out;
  EXPECT_TRUE(out.declare("-o", d / "A.PNG", {".png", ".jpg"}).ok());
  auto st = out.declare("--x", d / "b.gif", {".png", ".jpg"});
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("--x"), std::string::npos);
  EXPECT_NE(st.error().message.find(".png, .jpg"), std::string::npos);
}

TEST(OutputSet, RefusesAFolderAndAFileAsFolder) {
  const fs::path d = freshDir("folders");
  fs::create_directories(d / "dir.png");
  writeAll(d / "file", "x");
  OutputSet out;
  EXPECT_FALSE(out.declare("-o", d / "dir.png", {".png"}).ok());
  EXPECT_FALSE(out.declare("-o", d / "file" / "a.png", {".png"}).ok());
  EXPECT_TRUE(out.declare("-o", d / "new" / "deeper" / "a.png", {".png"}).ok()) << "missing folders are made";
}

TEST(OutputSet, CommitsAllTogether) {
  const fs::path d = freshDir("commit");
  writeAll(d / "a.txt", "old a");
  OutputSet out;
  ASSERT_TRUE(out.declare("-o", d / "a.txt", {}).ok());
  ASSERT_TRUE(out.declare("--b", d / "sub" / "b.txt", {}).ok());
  ASSERT_TRUE(out.stageText(d / "a.txt", "new a").ok());
  ASSERT_TRUE(out.stageText(d / "sub" / "b.txt", "new b").ok());
  EXPECT_EQ(readAll(d / "a.txt"), "old a") << "nothing is replaced before commit";
  EXPECT_FALSE(fs::exists(d / "sub" / "b.txt"));
  ASSERT_TRUE(out.commit().ok());
  EXPECT_EQ(readAll(d / "a.txt"), "new a");
  EXPECT_EQ(readAll(d / "sub" / "b.txt"), "new b");
  EXPECT_EQ(listing(d), (std::vector<std::string>{"a.txt", "sub", "sub/b.txt"})) << "no temporary or backup file stays";
  EXPECT_EQ(out.written().size(), 2u);
}

TEST(OutputSet, AFailedStageLeavesNothingAndKeepsWhatWasThere) {
  const fs::path d = freshDir("fail");
  writeAll(d / "a.txt", "old a");
  {
    OutputSet out;
    ASSERT_TRUE(out.declare("-o", d / "a.txt", {}).ok());
    ASSERT_TRUE(out.declare("--b", d / "new" / "b.txt", {}).ok());
    ASSERT_TRUE(out.stageText(d / "a.txt", "new a").ok());
    auto st = out.stage(d / "new" / "b.txt", [](const fs::path& tmp) -> sf::Status {
      writeAll(tmp, "half");
      return sf::Error{"the writer failed"};
    });
    ASSERT_FALSE(st.ok());
    // The run gives up here: the set is destroyed uncommitted.
  }
  EXPECT_EQ(readAll(d / "a.txt"), "old a");
  EXPECT_EQ(listing(d), (std::vector<std::string>{"a.txt"})) << "temporary files and the folder made are removed";
}

TEST(OutputSet, ACommitThatFailsHalfwayRestoresTheFilesItReplaced) {
  const fs::path d = freshDir("halfway");
  writeAll(d / "a.txt", "old a");
  OutputSet out;
  ASSERT_TRUE(out.declare("-o", d / "a.txt", {}).ok());
  ASSERT_TRUE(out.declare("--b", d / "b.txt", {}).ok());
  ASSERT_TRUE(out.stageText(d / "a.txt", "new a").ok());
  ASSERT_TRUE(out.stageText(d / "b.txt", "new b").ok());
  // A folder now sits where b.txt must go: its rename fails after a.txt was replaced.
  fs::create_directories(d / "b.txt" / "occupied");
  auto st = out.commit();
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("b.txt"), std::string::npos) << st.error().message;
  EXPECT_EQ(readAll(d / "a.txt"), "old a") << "a.txt gets its previous contents back";
}

TEST(OutputSet, StagingAnUndeclaredOutputIsRefused) {
  const fs::path d = freshDir("undeclared");
  OutputSet out;
  EXPECT_FALSE(out.stageText(d / "x.txt", "x").ok());
  EXPECT_TRUE(listing(d).empty());
}

TEST(OutputSet, AFailedWritersMessageNamesTheTargetNotItsTemporaryFile) {
  const fs::path d = freshDir("named");
  OutputSet out;
  ASSERT_TRUE(out.declare("-o", d / "clip.mp4", {}).ok());
  auto st = out.stage(d / "clip.mp4", [](const fs::path& tmp) -> sf::Status {
    return sf::Error{tmp.string() + ": cannot open the muxer (" + tmp.filename().string() + " aside, " + tmp.string() + ")"};
  });
  ASSERT_FALSE(st.ok());
  const std::string target = (d / "clip.mp4").string();
  EXPECT_EQ(st.error().message.rfind(target + ": cannot open the muxer (", 0), 0u) << st.error().message;
  EXPECT_NE(st.error().message.find(", " + target + ")"), std::string::npos) << "every mention: " << st.error().message;
  EXPECT_TRUE(listing(d).empty());
}
