#include "sf/base/atomic_file.h"

#include <cstdlib>

#include <gtest/gtest.h>

#include "sf/base/paths.h"
#include "test_support.h"

namespace fs = std::filesystem;

TEST(AtomicFile, FailedProducerLeavesOldFileAndNoTemp) {
  fs::path dir = sf::test::outputDir();
  fs::path target = dir / "keep.txt";
  ASSERT_TRUE(sf::writeFileAtomic(target, std::string("good")).ok());
  sf::Status st = sf::produceFileAtomic(target, [](const fs::path& tmp) -> sf::Status {
    sf::writeFileAtomic(tmp, std::string("half")).ok();
    return sf::Error{"boom"};
  });
  EXPECT_FALSE(st.ok());
  EXPECT_EQ(sf::readFileText(target).value(), "good");
  int files = 0;
  for (auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1) << "a temporary file was left behind";
}

TEST(AtomicFile, ReadMissingFileNamesIt) {
  auto r = sf::readFileText("/nonexistent/dir/x.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("/nonexistent/dir/x.json"), std::string::npos);
}

// A run's temporary files go to $TMPDIR where it names a folder, and to /tmp where it names
// nothing (std::filesystem::temp_directory_path would throw there).
TEST(TemporaryFolder, FollowsTmpdirAndFallsBackWhenItNamesNothing) {
  const char* old = std::getenv("TMPDIR");
  const std::string saved = old ? old : "";
  const fs::path dir = sf::test::outputDir();
  ::setenv("TMPDIR", dir.c_str(), 1);
  EXPECT_EQ(fs::weakly_canonical(sf::temporaryFolder()), fs::weakly_canonical(dir));
  ::setenv("TMPDIR", (dir / "no such folder").c_str(), 1);
  EXPECT_EQ(sf::temporaryFolder(), fs::path("/tmp"));
  if (old) ::setenv("TMPDIR", saved.c_str(), 1);
  else ::unsetenv("TMPDIR");
}
