#include "sf/base/atomic_file.h"

#include <gtest/gtest.h>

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
