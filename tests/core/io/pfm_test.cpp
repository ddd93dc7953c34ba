// readPfm validates the whole header before allocating, and checks the data's length.
#include <gtest/gtest.h>

#include <fstream>

#include "sf/base/input_file.h"
#include "sf/io/image_io.h"
#include "test_support.h"

using namespace sf;
namespace fs = std::filesystem;

namespace {
fs::path writeFile(const std::string& name, const std::string& bytes) {
  fs::path p = test::outputDir() / name;
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}
std::string errorOf(const std::string& name, const std::string& bytes) {
  auto m = io::readPfm(writeFile(name, bytes));
  return m.ok() ? std::string("(accepted)") : m.error().message;
}
}  // namespace

TEST(ReadPfm, ReadsWhatWriteFloatImageWrites) {
  cv::Mat m(3, 5, CV_32F);
  for (int i = 0; i < 15; ++i) m.at<float>(i / 5, i % 5) = static_cast<float>(i) / 15.f;
  fs::path p = test::outputDir() / "round.pfm";
  fs::create_directories(p.parent_path());
  ASSERT_TRUE(io::writeFloatImage(p, m).ok());
  auto back = io::readPfm(p);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(cv::norm(*back, m, cv::NORM_INF), 0.0);
}

TEST(ReadPfm, RefusesBadHeaders) {
  const std::string px(16, '\0');
  EXPECT_NE(errorOf("neg.pfm", "Pf\n-4 4\n-1.0\n" + px).find("[1, 1000000]"), std::string::npos);
  EXPECT_NE(errorOf("zero.pfm", "Pf\n0 4\n-1.0\n" + px).find("[1, 1000000]"), std::string::npos);
  EXPECT_NE(errorOf("absurd.pfm", "Pf\n99999999999999999999 4\n-1.0\n" + px).find("malformed"), std::string::npos);
  EXPECT_NE(errorOf("huge.pfm", "Pf\n1000000 1000000\n-1.0\n" + px).find("megapixels"), std::string::npos);
  EXPECT_NE(errorOf("trunc.pfm", "Pf\n100 100\n-1.0\n" + px).find("cut short"), std::string::npos);
  EXPECT_NE(errorOf("nanscale.pfm", "Pf\n2 2\nnan\n" + px).find("scale"), std::string::npos);
  EXPECT_NE(errorOf("infscale.pfm", "Pf\n2 2\n1e999\n" + px).find("scale"), std::string::npos);
  EXPECT_NE(errorOf("zeroscale.pfm", "Pf\n2 2\n0\n" + px).find("scale"), std::string::npos);
  EXPECT_NE(errorOf("magic.pfm", "P5\n2 2\n255\n" + px).find("not a PFM"), std::string::npos);
  EXPECT_NE(errorOf("short.pfm", "Pf\n2").find("malformed"), std::string::npos);
  EXPECT_NE(errorOf("junk.pfm", "Pf\nab cd\n-1\n" + px).find("malformed"), std::string::npos);
}

TEST(ReadPfm, RefusesWhatIsNotARegularFile) {
  auto m = io::readPfm(test::outputDir());
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("not a regular file"), std::string::npos) << m.error().message;
  EXPECT_FALSE(io::readPfm(test::outputDir() / "does_not_exist.pfm").ok());
}
